#include "envs/worker_protocol.h"

#include <cstdio>
#include <cstring>
#include <type_traits>

namespace gin::envs::protocol {
namespace {

constexpr std::size_t kAgentStateBytes = 8 + 10 * 8;  // id and ten doubles
constexpr std::size_t kMinStringBytes = 4;            // the length field
constexpr std::size_t kVec2Bytes = 16;

std::string hex32(std::uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x", v);
  return buf;
}

// ---- EnvOptions through its visit() list: every key, in order, bit-exact -------------------

struct OptionsWriter {
  Writer& w;
  void put(double v) { w.f64(v); }
  void put(int v) { w.i32(v); }
  void put(bool v) { w.boolean(v); }
  void put(const std::string& v) { w.str(v); }
  template <class E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
  void put(E v) {
    w.i32(static_cast<int>(v));
  }
  template <class T, class... Rest>
  void operator()(const char*, T& value, Rest&&...) {
    put(value);
  }
  template <class G>
  void group(const char*, G& g) {
    g.visit(*this);
  }
};

struct OptionsReader {
  Reader& r;
  void get(const char* name, double& v) { v = r.f64(name); }
  void get(const char* name, int& v) { v = r.i32(name); }
  void get(const char* name, bool& v) { v = r.boolean(name); }
  void get(const char* name, std::string& v) { v = r.str(name); }
  template <class E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
  void get(const char* name, E& v) {
    v = static_cast<E>(r.i32(name));
  }
  template <class T, class... Rest>
  void operator()(const char* name, T& value, Rest&&...) {
    get(name, value);
  }
  template <class G>
  void group(const char*, G& g) {
    g.visit(*this);
  }
};

void write_polyline(Writer& w, const Polyline& line) {
  w.u32(static_cast<std::uint32_t>(line.size()));
  for (const Vec2& p : line) {
    w.f64(p.x);
    w.f64(p.y);
  }
}
Polyline read_polyline(Reader& r, const char* field) {
  Polyline line(r.count(field, kVec2Bytes));
  for (Vec2& p : line) {
    p.x = r.f64(field);
    p.y = r.f64(field);
  }
  return line;
}

void write_strings(Writer& w, const std::vector<std::string>& v) {
  w.u32(static_cast<std::uint32_t>(v.size()));
  for (const auto& s : v) w.str(s);
}
std::vector<std::string> read_strings(Reader& r, const char* field) {
  std::vector<std::string> v(r.count(field, kMinStringBytes));
  for (auto& s : v) s = r.str(field);
  return v;
}

void write_agent(Writer& w, const AgentState& a) {
  w.i64(a.id);
  for (double v : {a.x, a.y, a.yaw, a.vx, a.vy, a.ax, a.ay, a.yaw_rate, a.length, a.width})
    w.f64(v);
}
AgentState read_agent(Reader& r) {
  AgentState a;
  a.id = r.i64("agent.id");
  for (double* v :
       {&a.x, &a.y, &a.yaw, &a.vx, &a.vy, &a.ax, &a.ay, &a.yaw_rate, &a.length, &a.width})
    *v = r.f64("agent state");
  return a;
}
void write_agents(Writer& w, const std::vector<AgentState>& v) {
  w.u32(static_cast<std::uint32_t>(v.size()));
  for (const auto& a : v) write_agent(w, a);
}
std::vector<AgentState> read_agents(Reader& r, const char* field) {
  std::vector<AgentState> v(r.count(field, kAgentStateBytes));
  for (auto& a : v) a = read_agent(r);
  return v;
}

void write_observation(Writer& w, const Observation& o) {
  w.f64(o.frame.time);
  write_agent(w, o.frame.ego);
  write_agents(w, o.frame.agents);
  for (double v : o.path_features) w.f64(v);
  w.f64(o.route_progress);
  w.i64(o.leader_id);
}
Observation read_observation(Reader& r) {
  Observation o;
  o.frame.time = r.f64("frame.time");
  o.frame.ego = read_agent(r);
  o.frame.agents = read_agents(r, "frame.agents");
  for (double& v : o.path_features) v = r.f64("path_features");
  o.route_progress = r.f64("route_progress");
  o.leader_id = r.i64("leader_id");
  return o;
}

}  // namespace

std::string message_name(std::uint16_t type) {
  switch (static_cast<MessageType>(type)) {
    case MessageType::kInit:
      return "Init";
    case MessageType::kReset:
      return "Reset";
    case MessageType::kStep:
      return "Step";
    case MessageType::kInjectFault:
      return "InjectFault";
    case MessageType::kNpcStates:
      return "NpcStates";
    case MessageType::kReady:
      return "Ready";
    case MessageType::kResetDone:
      return "ResetDone";
    case MessageType::kStepDone:
      return "StepDone";
    case MessageType::kAck:
      return "Ack";
    case MessageType::kNpcList:
      return "NpcList";
    case MessageType::kError:
      return "Error";
  }
  return "unknown type " + std::to_string(type);
}

Header parse_header(const char* bytes) {
  std::uint32_t magic = 0, length = 0;
  std::uint16_t version = 0, type = 0;
  std::memcpy(&magic, bytes, 4);
  std::memcpy(&version, bytes + 4, 2);
  std::memcpy(&type, bytes + 6, 2);
  std::memcpy(&length, bytes + 8, 4);
  if (magic != kMagic)
    throw ProtocolError("not a gin worker message: magic " + hex32(magic) + ", expected " +
                        hex32(kMagic));
  if (version != kVersion)
    throw ProtocolError("worker protocol version " + std::to_string(version) + ", expected " +
                        std::to_string(kVersion) + " (gin-env-worker from another build?)");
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

// ---- Writer / Reader ---------------------------------------------------------------------

Writer::Writer(MessageType type) {
  bytes_.reserve(256);
  u32(kMagic);
  const std::uint16_t version = kVersion, t = static_cast<std::uint16_t>(type);
  raw(&version, sizeof version);
  raw(&t, sizeof t);
  u32(0);  // length, set by finish()
}

void Writer::raw(const void* p, std::size_t n) { bytes_.append(static_cast<const char*>(p), n); }

void Writer::str(const std::string& s) {
  u32(static_cast<std::uint32_t>(s.size()));
  bytes_.append(s);
}

std::string Writer::finish() && {
  const std::uint32_t length = static_cast<std::uint32_t>(bytes_.size() - kHeaderBytes);
  std::memcpy(bytes_.data() + 8, &length, sizeof length);
  return std::move(bytes_);
}

Reader::Reader(const Message& m)
    : name_(message_name(static_cast<std::uint16_t>(m.type))), data_(m.payload) {}

void Reader::fail(const std::string& what) const {
  throw ProtocolError("malformed " + name_ + " message: " + what);
}

void Reader::raw(void* out, std::size_t n, const char* field, const char* kind) {
  if (data_.size() - pos_ < n)
    fail(std::string("truncated at byte ") + std::to_string(pos_) + ": expected " + field + " (" +
         kind + ", " + std::to_string(n) + " bytes), " + std::to_string(data_.size() - pos_) +
         " left");
  std::memcpy(out, data_.data() + pos_, n);
  pos_ += n;
}

std::uint8_t Reader::u8(const char* f) {
  std::uint8_t v;
  raw(&v, 1, f, "u8");
  return v;
}
std::uint32_t Reader::u32(const char* f) {
  std::uint32_t v;
  raw(&v, 4, f, "u32");
  return v;
}
std::int32_t Reader::i32(const char* f) {
  std::int32_t v;
  raw(&v, 4, f, "i32");
  return v;
}
std::uint64_t Reader::u64(const char* f) {
  std::uint64_t v;
  raw(&v, 8, f, "u64");
  return v;
}
std::int64_t Reader::i64(const char* f) {
  std::int64_t v;
  raw(&v, 8, f, "i64");
  return v;
}
double Reader::f64(const char* f) {
  double v;
  raw(&v, 8, f, "f64");
  return v;
}

bool Reader::boolean(const char* f) {
  const std::uint8_t v = u8(f);
  if (v > 1) fail(std::string(f) + ": expected a bool (0 or 1), got " + std::to_string(v));
  return v == 1;
}

std::string Reader::str(const char* f) {
  const std::uint32_t n = u32(f);
  if (data_.size() - pos_ < n)
    fail(std::string("truncated at byte ") + std::to_string(pos_) + ": expected " + f +
         " (a string of " + std::to_string(n) + " bytes), " + std::to_string(data_.size() - pos_) +
         " left");
  std::string s = data_.substr(pos_, n);
  pos_ += n;
  return s;
}

std::uint32_t Reader::count(const char* f, std::size_t min_element_bytes) {
  const std::uint32_t n = u32(f);
  if (static_cast<std::uint64_t>(n) * min_element_bytes > data_.size() - pos_)
    fail(std::string(f) + ": a list of " + std::to_string(n) + " elements does not fit in the " +
         std::to_string(data_.size() - pos_) + " bytes left");
  return n;
}

void Reader::finish() const {
  if (pos_ != data_.size())
    fail(std::to_string(data_.size() - pos_) + " unexpected bytes after the last field");
}

// ---- messages ----------------------------------------------------------------------------

void write(Writer& w, const InitRequest& m) {
  EnvOptions copy = m.options;  // visit() takes the fields by reference
  OptionsWriter ow{w};
  copy.visit(ow);
  w.u64(m.root_seed);
}
void read(Reader& r, InitRequest& m) {
  OptionsReader orr{r};
  m.options.visit(orr);
  m.root_seed = r.u64("root_seed");
}

void write(Writer& w, const ReadyReply& m) {
  w.u32(static_cast<std::uint32_t>(m.lanes.size()));
  for (const LaneInfo& l : m.lanes) {
    w.str(l.id);
    w.i32(l.edge);
    w.i32(l.index);
    write_polyline(w, l.shape);
    w.f64(l.width);
    w.f64(l.length);
    w.boolean(l.internal);
    w.boolean(l.drivable);
    w.u32(static_cast<std::uint32_t>(l.links.size()));
    for (const LaneLink& k : l.links) {
      w.i32(k.to_lane);
      w.u32(static_cast<std::uint32_t>(k.via.size()));
      for (int v : k.via) w.i32(v);
    }
  }
  w.u32(static_cast<std::uint32_t>(m.edges.size()));
  for (const EdgeInfo& e : m.edges) {
    w.str(e.id);
    w.u32(static_cast<std::uint32_t>(e.lanes.size()));
    for (int l : e.lanes) w.i32(l);
    w.boolean(e.internal);
    w.boolean(e.drivable);
  }
}
void read(Reader& r, ReadyReply& m) {
  constexpr std::size_t kMinLane = 4 + 4 + 4 + 4 + 8 + 8 + 1 + 1 + 4;
  m.lanes.resize(r.count("lanes", kMinLane));
  for (LaneInfo& l : m.lanes) {
    l.id = r.str("lane.id");
    l.edge = r.i32("lane.edge");
    l.index = r.i32("lane.index");
    l.shape = read_polyline(r, "lane.shape");
    l.width = r.f64("lane.width");
    l.length = r.f64("lane.length");
    l.internal = r.boolean("lane.internal");
    l.drivable = r.boolean("lane.drivable");
    l.links.resize(r.count("lane.links", 8));
    for (LaneLink& k : l.links) {
      k.to_lane = r.i32("link.to_lane");
      k.via.resize(r.count("link.via", 4));
      for (int& v : k.via) v = r.i32("link.via");
    }
  }
  m.edges.resize(r.count("edges", 4 + 4 + 2));
  for (EdgeInfo& e : m.edges) {
    e.id = r.str("edge.id");
    e.lanes.resize(r.count("edge.lanes", 4));
    for (int& l : e.lanes) l = r.i32("edge.lanes");
    e.internal = r.boolean("edge.internal");
    e.drivable = r.boolean("edge.drivable");
  }
  // Indices must point into the lists: a garbage reply must not become an out-of-range access.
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

void write(Writer& w, const ResetRequest& m) {
  w.u64(m.seed);
  w.boolean(m.staged);
  if (!m.staged) return;
  const ScenarioSpec& s = m.scenario;
  write_strings(w, s.route_edges);
  w.i32(s.start_lane);
  for (double v :
       {s.start_pos, s.route_length, s.ego_speed, s.ego_lateral_offset, s.ego_yaw_offset})
    w.f64(v);
  w.u32(static_cast<std::uint32_t>(s.npcs.size()));
  for (const NpcSpec& n : s.npcs) {
    w.str(n.lane);
    w.f64(n.pos);
    w.f64(n.speed);
    w.boolean(n.lane_changes);
    w.boolean(n.hold);
    w.f64(n.hold_until);
    w.f64(n.max_speed);
    write_strings(w, n.route);
  }
  w.boolean(s.random_npcs);
}
void read(Reader& r, ResetRequest& m) {
  m.seed = r.u64("seed");
  m.staged = r.boolean("staged");
  if (!m.staged) return;
  ScenarioSpec& s = m.scenario;
  s.route_edges = read_strings(r, "scenario.route_edges");
  s.start_lane = r.i32("scenario.start_lane");
  for (double* v :
       {&s.start_pos, &s.route_length, &s.ego_speed, &s.ego_lateral_offset, &s.ego_yaw_offset})
    *v = r.f64("scenario start");
  s.npcs.resize(r.count("scenario.npcs", 4 + 8 + 8 + 1 + 1 + 8 + 8 + 4));
  for (NpcSpec& n : s.npcs) {
    n.lane = r.str("npc.lane");
    n.pos = r.f64("npc.pos");
    n.speed = r.f64("npc.speed");
    n.lane_changes = r.boolean("npc.lane_changes");
    n.hold = r.boolean("npc.hold");
    n.hold_until = r.f64("npc.hold_until");
    n.max_speed = r.f64("npc.max_speed");
    n.route = read_strings(r, "npc.route");
  }
  s.random_npcs = r.boolean("scenario.random_npcs");
}

void write(Writer& w, const ResetReply& m) {
  write_observation(w, m.observation);
  write_polyline(w, m.route);
  write_strings(w, m.route_edges);
  w.i32(m.live_npcs);
}
void read(Reader& r, ResetReply& m) {
  m.observation = read_observation(r);
  m.route = read_polyline(r, "route");
  m.route_edges = read_strings(r, "route_edges");
  m.live_npcs = r.i32("live_npcs");
}

void write(Writer& w, const StepRequest& m) {
  w.f64(m.action[0]);
  w.f64(m.action[1]);
}
void read(Reader& r, StepRequest& m) {
  m.action[0] = r.f64("action[0]");
  m.action[1] = r.f64("action[1]");
}

void write(Writer& w, const StepReply& m) {
  const StepResult& s = m.result;
  write_observation(w, s.observation);
  w.f64(s.reward);
  w.f64(s.cost);
  w.boolean(s.terminated);
  w.boolean(s.truncated);
  w.str(s.info.reason);
  w.f64(s.info.route_progress);
  w.f64(s.info.route_length);
  w.i32(s.info.step);
  w.f64(s.info.time);
  w.f64(s.info.collision_speed);
  w.i64(s.info.collision_with);
  w.boolean(s.info.sumo_only_contact);
  w.boolean(s.info.in_junction);
  w.i32(s.info.npc_collisions);
  w.str(s.info.error);
  w.i32(m.live_npcs);
}
void read(Reader& r, StepReply& m) {
  StepResult& s = m.result;
  s.observation = read_observation(r);
  s.reward = r.f64("reward");
  s.cost = r.f64("cost");
  s.terminated = r.boolean("terminated");
  s.truncated = r.boolean("truncated");
  s.info.reason = r.str("info.reason");
  s.info.route_progress = r.f64("info.route_progress");
  s.info.route_length = r.f64("info.route_length");
  s.info.step = r.i32("info.step");
  s.info.time = r.f64("info.time");
  s.info.collision_speed = r.f64("info.collision_speed");
  s.info.collision_with = r.i64("info.collision_with");
  s.info.sumo_only_contact = r.boolean("info.sumo_only_contact");
  s.info.in_junction = r.boolean("info.in_junction");
  s.info.npc_collisions = r.i32("info.npc_collisions");
  s.info.error = r.str("info.error");
  m.live_npcs = r.i32("live_npcs");
}

void write(Writer& w, const InjectFaultRequest& m) {
  w.i32(m.at_step);
  w.u8(static_cast<std::uint8_t>(m.kind));
}
void read(Reader& r, InjectFaultRequest& m) {
  m.at_step = r.i32("at_step");
  const std::uint8_t k = r.u8("kind");
  if (k > static_cast<std::uint8_t>(FaultKind::kThrow))
    r.fail("kind: expected a fault kind (0 or 1), got " + std::to_string(k));
  m.kind = static_cast<FaultKind>(k);
}

void write(Writer&, const NpcStatesRequest&) {}
void read(Reader&, NpcStatesRequest&) {}
void write(Writer& w, const NpcStatesReply& m) { write_agents(w, m.npcs); }
void read(Reader& r, NpcStatesReply& m) { m.npcs = read_agents(r, "npcs"); }
void write(Writer&, const AckReply&) {}
void read(Reader&, AckReply&) {}

void write(Writer& w, const ErrorReply& m) {
  w.u8(static_cast<std::uint8_t>(m.kind));
  w.str(m.message);
}
void read(Reader& r, ErrorReply& m) {
  const std::uint8_t k = r.u8("kind");
  if (k > static_cast<std::uint8_t>(ErrorReply::Kind::kConfig))
    r.fail("kind: expected an error kind (0..3), got " + std::to_string(k));
  m.kind = static_cast<ErrorReply::Kind>(k);
  m.message = r.str("message");
}

}  // namespace gin::envs::protocol
