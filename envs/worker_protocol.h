#pragma once
/// The binary messages between the learner (gin::envs::NavigationEnv) and its simulator worker
/// process (gin-env-worker, envs/worker/gin_env_worker.cpp), which owns libsumo.
///
/// Every message is a 12-byte header and a payload:
///
///   offset 0  u32  magic  kMagic ("GINW" in memory order)
///   offset 4  u16  version  kVersion (both ends come from the same build; a mismatch is refused)
///   offset 6  u16  type  MessageType
///   offset 8  u32  payload length in bytes (at most kMaxPayloadBytes)
///
/// Payload fields are written in declaration order in the machine's byte order (both processes
/// run on one machine): integers as fixed-width values, doubles as their 8 bytes (bit-exact, so
/// an episode through the worker equals one in-process), bools as one byte 0/1, strings as a u32
/// length and the bytes, lists as a u32 count and the elements. Readers check every length
/// against the bytes left and throw ProtocolError naming the message, the field and what was
/// expected; trailing bytes are an error too.
///
/// Conversation: the learner sends a request and waits for exactly one reply; the worker never
/// speaks first. Init -> Ready | Error; Reset -> ResetDone | Error; Step -> StepDone | Error;
/// InjectFault -> Ack; NpcStates -> NpcList. The worker exits when its request pipe reaches EOF.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "envs/env_types.h"
#include "envs/road_network.h"
#include "gin/error.h"
#include "gin/options/env.h"

namespace gin::envs::protocol {

inline constexpr std::uint32_t kMagic = 0x574E4947u;  // bytes 'G' 'I' 'N' 'W' little-endian
/// 5: observations carry F_k with the leader block and the leader's id (4 had F_k only).
inline constexpr std::uint16_t kVersion = 5;
inline constexpr std::size_t kHeaderBytes = 12;
/// Largest payload accepted (the Ready message carries the whole road network: about 0.2 MB
/// for the default map).
inline constexpr std::uint32_t kMaxPayloadBytes = 64u << 20;

enum class MessageType : std::uint16_t {
  // learner -> worker
  kInit = 1,
  kReset = 2,
  kStep = 3,
  kInjectFault = 4,
  kNpcStates = 5,
  // worker -> learner
  kReady = 101,
  kResetDone = 102,
  kStepDone = 103,
  kAck = 104,
  kNpcList = 105,
  kError = 106,
};

/// "Init", "StepDone", ...; "unknown type N" for others.
std::string message_name(std::uint16_t type);

/// A message that does not follow this format (truncated, garbage, wrong type, wrong version).
class ProtocolError : public SimulationError {
 public:
  using SimulationError::SimulationError;
};

struct Header {
  MessageType type = MessageType::kAck;
  std::uint32_t length = 0;  ///< payload bytes
};

/// Checks magic, version, type and length of the first kHeaderBytes bytes of `bytes`; throws
/// ProtocolError saying what was expected.
Header parse_header(const char* bytes);

/// One received message: its type and payload bytes.
struct Message {
  MessageType type = MessageType::kAck;
  std::string payload;
};

// ---- message contents ------------------------------------------------------------------

/// Learner -> worker, first message: the env section and the root seed.
struct InitRequest {
  static constexpr MessageType kType = MessageType::kInit;
  EnvOptions options;
  std::uint64_t root_seed = 0;
};
/// Worker -> learner: the simulation runs; the road network as the worker read it from SUMO.
struct ReadyReply {
  static constexpr MessageType kType = MessageType::kReady;
  std::vector<LaneInfo> lanes;
  std::vector<EdgeInfo> edges;
};
struct ResetRequest {
  static constexpr MessageType kType = MessageType::kReset;
  std::uint64_t seed = 0;
  bool staged = false;  ///< false: a random episode (scenario ignored)
  ScenarioSpec scenario;
};
struct ResetReply {
  static constexpr MessageType kType = MessageType::kResetDone;
  Observation observation;
  Polyline route;  ///< the global path's points
  std::vector<std::string> route_edges;
  std::int32_t live_npcs = 0;
};
struct StepRequest {
  static constexpr MessageType kType = MessageType::kStep;
  std::array<double, 2> action{};
};
struct StepReply {
  static constexpr MessageType kType = MessageType::kStepDone;
  StepResult result;
  std::int32_t live_npcs = 0;
};
struct InjectFaultRequest {
  static constexpr MessageType kType = MessageType::kInjectFault;
  std::int32_t at_step = -1;
  FaultKind kind = FaultKind::kSumoError;
};
struct NpcStatesRequest {
  static constexpr MessageType kType = MessageType::kNpcStates;
};
struct NpcStatesReply {
  static constexpr MessageType kType = MessageType::kNpcList;
  std::vector<AgentState> npcs;
};
struct AckReply {
  static constexpr MessageType kType = MessageType::kAck;
};
/// Worker -> learner: the request failed with an exception the learner rethrows as the same
/// class; the worker stays usable.
struct ErrorReply {
  static constexpr MessageType kType = MessageType::kError;
  enum class Kind : std::uint8_t { kError = 0, kSimulation = 1, kData = 2, kConfig = 3 };
  Kind kind = Kind::kError;
  std::string message;
};

// ---- encoding --------------------------------------------------------------------------

/// Appends fields to a message under construction.
class Writer {
 public:
  explicit Writer(MessageType type);
  void u8(std::uint8_t v) { raw(&v, sizeof v); }
  void u32(std::uint32_t v) { raw(&v, sizeof v); }
  void i32(std::int32_t v) { raw(&v, sizeof v); }
  void u64(std::uint64_t v) { raw(&v, sizeof v); }
  void i64(std::int64_t v) { raw(&v, sizeof v); }
  void f64(double v) { raw(&v, sizeof v); }
  void boolean(bool v) { u8(v ? 1 : 0); }
  void str(const std::string& s);
  /// The whole message, header included (sets the length).
  std::string finish() &&;

 private:
  void raw(const void* p, std::size_t n);
  std::string bytes_;
};

/// Reads fields of one message's payload; every read names the field it expects.
class Reader {
 public:
  Reader(const Message& m);
  std::uint8_t u8(const char* field);
  std::uint32_t u32(const char* field);
  std::int32_t i32(const char* field);
  std::uint64_t u64(const char* field);
  std::int64_t i64(const char* field);
  double f64(const char* field);
  bool boolean(const char* field);
  std::string str(const char* field);
  /// A list's element count, checked against the bytes left (each element takes at least
  /// `min_element_bytes`).
  std::uint32_t count(const char* field, std::size_t min_element_bytes);
  /// Throws when bytes are left over.
  void finish() const;
  [[noreturn]] void fail(const std::string& what) const;

 private:
  void raw(void* out, std::size_t n, const char* field, const char* kind);
  std::string name_;
  const std::string& data_;
  std::size_t pos_ = 0;
};

void write(Writer& w, const InitRequest& m);
void write(Writer& w, const ReadyReply& m);
void write(Writer& w, const ResetRequest& m);
void write(Writer& w, const ResetReply& m);
void write(Writer& w, const StepRequest& m);
void write(Writer& w, const StepReply& m);
void write(Writer& w, const InjectFaultRequest& m);
void write(Writer& w, const NpcStatesRequest& m);
void write(Writer& w, const NpcStatesReply& m);
void write(Writer& w, const AckReply& m);
void write(Writer& w, const ErrorReply& m);
void read(Reader& r, InitRequest& m);
void read(Reader& r, ReadyReply& m);
void read(Reader& r, ResetRequest& m);
void read(Reader& r, ResetReply& m);
void read(Reader& r, StepRequest& m);
void read(Reader& r, StepReply& m);
void read(Reader& r, InjectFaultRequest& m);
void read(Reader& r, NpcStatesRequest& m);
void read(Reader& r, NpcStatesReply& m);
void read(Reader& r, AckReply& m);
void read(Reader& r, ErrorReply& m);

/// The complete message (header and payload) for `m`.
template <class T>
std::string encode(const T& m) {
  Writer w(T::kType);
  write(w, m);
  return std::move(w).finish();
}

/// Decodes `m` as a T; throws ProtocolError when it is another type ("expected StepDone, got
/// Ack") or its payload does not fit.
template <class T>
T decode(const Message& m) {
  if (m.type != T::kType)
    throw ProtocolError("expected a " + message_name(static_cast<std::uint16_t>(T::kType)) +
                        " message, got " + message_name(static_cast<std::uint16_t>(m.type)));
  Reader r(m);
  T out;
  read(r, out);
  r.finish();
  return out;
}

/// Splits a complete message (as encode() makes it) into a Message; for tests and the worker.
Message parse_message(const std::string& bytes);

}  // namespace gin::envs::protocol
