#include "envs/worker_protocol.h"

#include <cstdio>
#include <cstring>

namespace gin::envs::protocol {
namespace {

constexpr std::size_t kMagicOffset = 0;
constexpr std::size_t kVersionOffset = 4;
constexpr std::size_t kTypeOffset = 6;
constexpr std::size_t kLengthOffset = 8;
constexpr std::size_t kSchemaOffset = 12;

std::string hex32(std::uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x", v);
  return buf;
}

template <class... T>
std::string schema_of(std::tuple<T...>*) {
  std::string text;
  ((text += std::to_string(static_cast<int>(T::kType)) + " " +
            message_name(static_cast<std::uint16_t>(T::kType)) + "{" + schema_text<T>() + "}\n"),
   ...);
  return text;
}

}  // namespace

std::string protocol_schema_text() { return schema_of(static_cast<Messages*>(nullptr)); }

std::uint64_t schema_fingerprint() {
  static const std::uint64_t value = fingerprint(protocol_schema_text());
  return value;
}

std::uint32_t schema_id() {
  const std::uint64_t f = schema_fingerprint();
  return static_cast<std::uint32_t>(f ^ (f >> 32));
}

std::string message_name(std::uint16_t type) {
  for (const auto& entry : config::Names<MessageType>::entries)
    if (static_cast<std::uint16_t>(entry.first) == type) return entry.second;
  return "unknown type " + std::to_string(type);
}

Header parse_header(const char* bytes) {
  std::uint32_t magic = 0, length = 0, schema = 0;
  std::uint16_t version = 0, type = 0;
  std::memcpy(&magic, bytes + kMagicOffset, sizeof magic);
  std::memcpy(&version, bytes + kVersionOffset, sizeof version);
  std::memcpy(&type, bytes + kTypeOffset, sizeof type);
  std::memcpy(&length, bytes + kLengthOffset, sizeof length);
  std::memcpy(&schema, bytes + kSchemaOffset, sizeof schema);
  if (magic != kMagic)
    throw ProtocolError("not a gin worker message: magic " + hex32(magic) + ", expected " +
                        hex32(kMagic));
  if (version != kVersion)
    throw ProtocolError("worker protocol version " + std::to_string(version) + ", expected " +
                        std::to_string(kVersion) + " (gin-env-worker from another build?)");
  if (schema != schema_id())
    throw ProtocolError("worker protocol schema " + hex32(schema) + ", expected " +
                        hex32(schema_id()) +
                        ": the two ends' messages have different fields (gin-env-worker from "
                        "another build?)");
  if (message_name(type).rfind("unknown", 0) == 0)
    throw ProtocolError("unknown message type " + std::to_string(type));
  if (length > kMaxPayloadBytes)
    throw ProtocolError(message_name(type) + " message of " + std::to_string(length) +
                        " bytes, at most " + std::to_string(kMaxPayloadBytes) + " expected");
  return {static_cast<MessageType>(type), length};
}

Message parse_message(const std::string& bytes) {
  if (bytes.size() < kHeaderBytes)
    throw ProtocolError("truncated message: " + std::to_string(bytes.size()) +
                        " bytes, expected a header of " + std::to_string(kHeaderBytes));
  const Header h = parse_header(bytes.data());
  if (bytes.size() - kHeaderBytes != h.length)
    throw ProtocolError(message_name(static_cast<std::uint16_t>(h.type)) + " message with " +
                        std::to_string(bytes.size() - kHeaderBytes) +
                        " payload bytes, the header says " + std::to_string(h.length));
  return {h.type, bytes.substr(kHeaderBytes)};
}

// ---- messages ----------------------------------------------------------------------------

void begin_message(Writer& w, MessageType type) {
  w.bytes().reserve(256);
  w.value(kMagic);
  w.value(kVersion);
  w.value(static_cast<std::uint16_t>(type));
  w.value(std::uint32_t{0});  // the length, set by finish_message()
  w.value(schema_id());
}

std::string finish_message(Writer&& w) {
  std::string bytes = std::move(w.bytes());
  const auto length = static_cast<std::uint32_t>(bytes.size() - kHeaderBytes);
  std::memcpy(bytes.data() + kLengthOffset, &length, sizeof length);
  return bytes;
}

void validate(Reader& r, const ReadyReply& m) {
  const auto lanes = static_cast<int>(m.lanes.size()), edges = static_cast<int>(m.edges.size());
  for (const LaneInfo& l : m.lanes) {
    if (l.edge < 0 || l.edge >= edges) r.fail("lane '" + l.id + "': edge index out of range");
    for (const LaneLink& k : l.links) {
      if (k.to_lane < 0 || k.to_lane >= lanes) r.fail("lane '" + l.id + "': link out of range");
      for (int v : k.via)
        if (v < 0 || v >= lanes) r.fail("lane '" + l.id + "': via lane out of range");
    }
  }
  for (const EdgeInfo& e : m.edges)
    for (int l : e.lanes)
      if (l < 0 || l >= lanes) r.fail("edge '" + e.id + "': lane index out of range");
}

static_assert(kSchemaOffset + sizeof(std::uint32_t) == kHeaderBytes);

}  // namespace gin::envs::protocol
