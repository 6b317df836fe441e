#pragma once
/// The binary messages between the learner (gin::envs::NavigationEnv) and its simulator worker
/// process (gin-env-worker, envs/worker/gin_env_worker.cpp), which owns libsumo.
///
/// Every message is a 16-byte header and a payload:
///
///   offset 0   u32  magic  kMagic ("GINW" in memory order)
///   offset 4   u16  version  kVersion: this header's layout and the field encoding
///   offset 6   u16  type  MessageType
///   offset 8   u32  payload length in bytes (at most kMaxPayloadBytes)
///   offset 12  u32  schema  schema_id(): the fingerprint of every message's fields
///
/// The payload is the message's fields as its visit() lists them, encoded as envs/worker_codec.h
/// says (doubles as their 8 bytes, bit-exact, so an episode through the worker equals one
/// in-process; every length checked; errors name the message and the field's path; trailing
/// bytes are an error too).
///
/// The rule for changing a message: edit its fields and its visit() (or the visit() of the
/// struct it carries, envs/env_types.h, envs/road_network.h, EnvOptions) and nothing else. The
/// schema fingerprint is computed from those lists (names, types, order, enum names and values,
/// message types), so two ends built from different field lists refuse each other's first
/// message in one line ("worker protocol schema ..., expected ..."). kVersion changes only when
/// this header or the encoding of a field type (envs/worker_codec.h) changes.
///
/// Conversation: the learner sends a request and waits for exactly one reply; the worker never
/// speaks first. Init -> Ready | Error; Reset -> ResetDone | Error; Step -> StepDone | Error;
/// InjectFault -> Ack; NpcStates -> NpcList. The worker exits when its request pipe reaches EOF.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <tuple>
#include <vector>

#include "envs/env_types.h"
#include "envs/road_network.h"
#include "envs/worker_codec.h"
#include "gin/options/env.h"

namespace gin::envs::protocol {

inline constexpr std::uint32_t kMagic = 0x574E4947u;  // bytes 'G' 'I' 'N' 'W' little-endian
/// The byte format (header layout and field encoding); message contents are the schema's.
inline constexpr std::uint16_t kVersion = 7;
inline constexpr std::size_t kHeaderBytes = 16;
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

}  // namespace gin::envs::protocol

namespace gin::config {
template <>
struct Names<envs::protocol::MessageType> {
  using T = envs::protocol::MessageType;
  static constexpr std::array<std::pair<T, const char*>, 11> entries{
      {{T::kInit, "Init"},
       {T::kReset, "Reset"},
       {T::kStep, "Step"},
       {T::kInjectFault, "InjectFault"},
       {T::kNpcStates, "NpcStates"},
       {T::kReady, "Ready"},
       {T::kResetDone, "ResetDone"},
       {T::kStepDone, "StepDone"},
       {T::kAck, "Ack"},
       {T::kNpcList, "NpcList"},
       {T::kError, "Error"}}};
};
}  // namespace gin::config

namespace gin::envs::protocol {

/// "Init", "StepDone", ... (config::Names<MessageType>); "unknown type N" for others.
std::string message_name(std::uint16_t type);

struct Header {
  MessageType type = MessageType::kAck;
  std::uint32_t length = 0;  ///< payload bytes
};

/// Checks magic, version, schema, type and length of the first kHeaderBytes bytes of `bytes`;
/// throws ProtocolError saying what was expected.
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

  template <class V>
  void visit(V& v) {
    v("options", options);
    v("root_seed", root_seed);
  }
};
/// Worker -> learner: the simulation runs; the road network as the worker read it from SUMO.
struct ReadyReply {
  static constexpr MessageType kType = MessageType::kReady;
  std::vector<LaneInfo> lanes;
  std::vector<EdgeInfo> edges;

  template <class V>
  void visit(V& v) {
    v("lanes", lanes);
    v("edges", edges);
  }
};
struct ResetRequest {
  static constexpr MessageType kType = MessageType::kReset;
  std::uint64_t seed = 0;
  bool staged = false;  ///< false: a random episode (scenario ignored)
  ScenarioSpec scenario;

  template <class V>
  void visit(V& v) {
    v("seed", seed);
    v("staged", staged);
    v("scenario", scenario);
  }
};
struct ResetReply {
  static constexpr MessageType kType = MessageType::kResetDone;
  Observation observation;
  Polyline route;  ///< the global path's points
  std::vector<std::string> route_edges;
  std::int32_t live_npcs = 0;

  template <class V>
  void visit(V& v) {
    v("observation", observation);
    v("route", route);
    v("route_edges", route_edges);
    v("live_npcs", live_npcs);
  }
};
struct StepRequest {
  static constexpr MessageType kType = MessageType::kStep;
  std::array<double, 2> action{};

  template <class V>
  void visit(V& v) {
    v("action", action);
  }
};
struct StepReply {
  static constexpr MessageType kType = MessageType::kStepDone;
  StepResult result;
  std::int32_t live_npcs = 0;

  template <class V>
  void visit(V& v) {
    v("result", result);
    v("live_npcs", live_npcs);
  }
};
struct InjectFaultRequest {
  static constexpr MessageType kType = MessageType::kInjectFault;
  std::int32_t at_step = -1;
  FaultKind kind = FaultKind::kSumoError;

  template <class V>
  void visit(V& v) {
    v("at_step", at_step);
    v("kind", kind);
  }
};
struct NpcStatesRequest {
  static constexpr MessageType kType = MessageType::kNpcStates;

  template <class V>
  void visit(V&) {}
};
struct NpcStatesReply {
  static constexpr MessageType kType = MessageType::kNpcList;
  std::vector<AgentState> npcs;

  template <class V>
  void visit(V& v) {
    v("npcs", npcs);
  }
};
struct AckReply {
  static constexpr MessageType kType = MessageType::kAck;

  template <class V>
  void visit(V&) {}
};
/// Worker -> learner: the request failed with an exception the learner rethrows as the same
/// class; the worker stays usable.
struct ErrorReply {
  static constexpr MessageType kType = MessageType::kError;
  enum class Kind : std::uint8_t { kError = 0, kSimulation = 1, kData = 2, kConfig = 3 };
  Kind kind = Kind::kError;
  std::string message;

  template <class V>
  void visit(V& v) {
    v("kind", kind);
    v("message", message);
  }
};

}  // namespace gin::envs::protocol

namespace gin::config {
template <>
struct Names<envs::protocol::ErrorReply::Kind> {
  using Kind = envs::protocol::ErrorReply::Kind;
  static constexpr std::array<std::pair<Kind, const char*>, 4> entries{
      {{Kind::kError, "error"},
       {Kind::kSimulation, "simulation"},
       {Kind::kData, "data"},
       {Kind::kConfig, "config"}}};
};
}  // namespace gin::config

namespace gin::envs::protocol {

/// Every message, in the order the schema lists them.
using Messages =
    std::tuple<InitRequest, ReadyReply, ResetRequest, ResetReply, StepRequest, StepReply,
               InjectFaultRequest, NpcStatesRequest, NpcStatesReply, AckReply, ErrorReply>;

/// The schema of every message in Messages: its type number, name and schema_text().
std::string protocol_schema_text();
/// fingerprint(protocol_schema_text()): equal at both ends exactly when their messages have the
/// same fields.
std::uint64_t schema_fingerprint();
/// schema_fingerprint() folded to the header's 32 bits.
std::uint32_t schema_id();

// ---- encoding --------------------------------------------------------------------------

/// The header of a `type` message with its length still 0 (finish_message sets it).
void begin_message(Writer& w, MessageType type);
/// The whole message, header included, with the header's length set.
std::string finish_message(Writer&& w);

/// Checks what the fields alone cannot: a ReadyReply's indices point into its lists (a garbage
/// reply must not become an out-of-range access).
void validate(Reader& r, const ReadyReply& m);
template <class T>
void validate(Reader&, const T&) {}

/// The complete message (header and payload) for `m`.
template <class T>
std::string encode(const T& m) {
  Writer w;
  begin_message(w, T::kType);
  FieldWriter fields(w);
  visit_struct(fields, const_cast<T&>(m));  // visit() takes the fields by reference; only read
  return finish_message(std::move(w));
}

/// Decodes `m` as a T; throws ProtocolError when it is another type ("expected StepDone, got
/// Ack") or its payload does not fit.
template <class T>
T decode(const Message& m) {
  if (m.type != T::kType)
    throw ProtocolError("expected a " + message_name(static_cast<std::uint16_t>(T::kType)) +
                        " message, got " + message_name(static_cast<std::uint16_t>(m.type)));
  Reader r(message_name(static_cast<std::uint16_t>(m.type)), m.payload);
  T out;
  FieldReader fields(r);
  visit_struct(fields, out);
  validate(r, out);
  r.finish();
  return out;
}

/// Splits a complete message (as encode() makes it) into a Message; for tests and the worker.
Message parse_message(const std::string& bytes);

}  // namespace gin::envs::protocol
