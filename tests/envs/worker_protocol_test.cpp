// The learner <-> simulator worker messages (envs/worker_protocol.h): every message survives a
// round trip bit for bit, truncated, garbage or mistyped messages are errors that say what was
// expected, and the schema fingerprint follows the field lists (unit: no SUMO).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "envs/worker_protocol.h"

namespace {

namespace protocol = gin::envs::protocol;
using gin::AgentState;
using gin::envs::Observation;

AgentState agent(std::int64_t id, double base) {
  AgentState a;
  a.id = id;
  a.x = base + 0.1;
  a.y = -base;
  a.yaw = 1.0 / 3.0;
  a.vx = base * 1e-300;  // subnormal-range values must survive too
  a.vy = -0.0;
  a.ax = std::numeric_limits<double>::max();
  a.ay = std::nextafter(1.0, 2.0);
  a.yaw_rate = -base / 7.0;
  a.length = 4.75;
  a.width = 1.85;
  return a;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_same(const AgentState& a, const AgentState& b) {
  EXPECT_EQ(a.id, b.id);
  for (auto [x, y] : {std::pair{a.x, b.x},
                      {a.y, b.y},
                      {a.yaw, b.yaw},
                      {a.vx, b.vx},
                      {a.vy, b.vy},
                      {a.ax, b.ax},
                      {a.ay, b.ay},
                      {a.yaw_rate, b.yaw_rate},
                      {a.length, b.length},
                      {a.width, b.width}})
    EXPECT_TRUE(same_bits(x, y)) << x << " vs " << y;
}

Observation observation() {
  Observation o;
  o.frame.time = 12.3;
  o.frame.ego = agent(0, 1.5);
  o.frame.agents = {agent(7, 2.5), agent(12, 3.5)};
  o.path_features = {1.0, -0.25, 0.125, 3.0, -1e-9, 17.5, 2.25, 0.125, 1.0, 33.0};
  o.route_progress = 42.42;
  o.leader_id = 12;
  return o;
}

template <class T>
T round_trip(const T& m) {
  return protocol::decode<T>(protocol::parse_message(protocol::encode(m)));
}

/// The error message decoding `bytes` as T gives ("" when it decodes).
template <class T>
std::string decode_error(const std::string& bytes) {
  try {
    protocol::decode<T>(protocol::parse_message(bytes));
  } catch (const protocol::ProtocolError& e) {
    return e.what();
  }
  return "";
}

TEST(WorkerProtocol, InitCarriesEveryEnvOptionAndTheSeed) {
  protocol::InitRequest m;
  m.options.net_file = "/some/where/map.net.xml";
  m.options.dt = 0.05;
  m.options.npc_count = 17;
  m.options.sim_timeout_s = 2.5;
  m.options.reward.heading = 0.123;
  m.options.collision_cost_per_speed = 1.0 / 3.0;
  m.root_seed = 0xfedcba9876543210ULL;
  const auto back = round_trip(m);
  EXPECT_EQ(back.options.net_file, m.options.net_file);
  EXPECT_TRUE(same_bits(back.options.dt, 0.05));
  EXPECT_EQ(back.options.npc_count, 17);
  EXPECT_TRUE(same_bits(back.options.sim_timeout_s, 2.5));
  EXPECT_TRUE(same_bits(back.options.reward.heading, 0.123));
  EXPECT_TRUE(same_bits(back.options.collision_cost_per_speed, 1.0 / 3.0));
  EXPECT_EQ(back.root_seed, m.root_seed);
}

TEST(WorkerProtocol, StepReplyRoundTripsBitForBit) {
  protocol::StepReply m;
  m.result.observation = observation();
  m.result.reward = -0.75;
  m.result.cost = 12.5;
  m.result.terminated = true;
  m.result.info.reason = gin::EndReason::collision;
  m.result.info.route_progress = 33.0;
  m.result.info.route_length = 180.5;
  m.result.info.step = 57;
  m.result.info.time = 5.7;
  m.result.info.collision_speed = 4.25;
  m.result.info.collision_with = 12;
  m.result.info.sumo_only_contact = true;
  m.result.info.in_junction = true;
  m.result.info.error = "";
  m.live_npcs = 38;
  const auto back = round_trip(m);
  expect_same(back.result.observation.frame.ego, m.result.observation.frame.ego);
  ASSERT_EQ(back.result.observation.frame.agents.size(), 2u);
  expect_same(back.result.observation.frame.agents[1], m.result.observation.frame.agents[1]);
  for (std::size_t k = 0; k < m.result.observation.path_features.size(); ++k)
    EXPECT_TRUE(
        same_bits(back.result.observation.path_features[k], m.result.observation.path_features[k]));
  EXPECT_EQ(back.result.observation.leader_id, 12);
  EXPECT_EQ(back.result.observation.frame.time, 12.3);
  EXPECT_EQ(back.result.observation.route_progress, 42.42);
  EXPECT_EQ(back.result.reward, -0.75);
  EXPECT_EQ(back.result.cost, 12.5);
  EXPECT_TRUE(back.result.terminated);
  EXPECT_FALSE(back.result.truncated);
  EXPECT_EQ(back.result.info.reason, gin::EndReason::collision);
  EXPECT_EQ(back.result.info.step, 57);
  EXPECT_EQ(back.result.info.collision_with, 12);
  EXPECT_TRUE(back.result.info.sumo_only_contact);
  EXPECT_TRUE(back.result.info.in_junction);
  EXPECT_EQ(back.live_npcs, 38);
}

TEST(WorkerProtocol, ResetRequestAndReplyRoundTrip) {
  protocol::ResetRequest req;
  req.seed = 99;
  req.staged = true;
  req.scenario.route_edges = {"B0B1", "B1B2"};
  req.scenario.start_lane = 1;
  req.scenario.start_pos = 5.5;
  req.scenario.ego_speed = 3.0;
  gin::envs::NpcSpec npc;
  npc.lane = "B1B2_0";
  npc.pos = 30.0;
  npc.hold = true;
  npc.lane_changes = false;
  npc.route = {"B1B2", "B2B3"};
  req.scenario.npcs = {npc};
  req.scenario.random_npcs = true;
  const auto r = round_trip(req);
  EXPECT_EQ(r.seed, 99u);
  ASSERT_TRUE(r.staged);
  EXPECT_EQ(r.scenario.route_edges, req.scenario.route_edges);
  EXPECT_EQ(r.scenario.start_lane, 1);
  EXPECT_EQ(r.scenario.start_pos, 5.5);
  ASSERT_EQ(r.scenario.npcs.size(), 1u);
  EXPECT_EQ(r.scenario.npcs[0].lane, "B1B2_0");
  EXPECT_TRUE(r.scenario.npcs[0].hold);
  EXPECT_FALSE(r.scenario.npcs[0].lane_changes);
  EXPECT_EQ(r.scenario.npcs[0].route, npc.route);
  EXPECT_TRUE(r.scenario.random_npcs);

  protocol::ResetReply rep;
  rep.observation = observation();
  rep.route = {{0.0, 0.0}, {10.0, 0.5}, {20.0, 1.0}};
  rep.route_edges = {"A", "B"};
  rep.live_npcs = 3;
  const auto b = round_trip(rep);
  ASSERT_EQ(b.route.size(), 3u);
  EXPECT_EQ(b.route[1].y, 0.5);
  EXPECT_EQ(b.route_edges, rep.route_edges);
  EXPECT_EQ(b.live_npcs, 3);
  expect_same(b.observation.frame.agents[0], rep.observation.frame.agents[0]);
}

TEST(WorkerProtocol, ReadyCarriesTheRoadNetwork) {
  protocol::ReadyReply m;
  gin::envs::LaneInfo l0, l1;
  l0.id = "e_0";
  l0.edge = 0;
  l0.shape = {{0, 0}, {50, 0}};
  l0.width = 3.2;
  l0.length = 50.0;
  l0.drivable = true;
  l0.links = {{1, {}}};
  l1.id = ":j_0";
  l1.edge = 1;
  l1.internal = true;
  l1.shape = {{50, 0}, {55, 2}};
  m.lanes = {l0, l1};
  gin::envs::EdgeInfo e0, e1;
  e0.id = "e";
  e0.lanes = {0};
  e0.drivable = true;
  e1.id = ":j";
  e1.lanes = {1};
  e1.internal = true;
  m.edges = {e0, e1};
  auto back = round_trip(m);
  const auto net = gin::envs::RoadNetwork::from_parts(std::move(back.lanes), std::move(back.edges));
  EXPECT_EQ(net.lane_index(":j_0"), 1);
  EXPECT_EQ(net.edge_index("e"), 0);
  ASSERT_EQ(net.lanes()[0].links.size(), 1u);
  EXPECT_EQ(net.lanes()[0].links[0].to_lane, 1);
  EXPECT_EQ(net.bounds().max_x, 55.0);
  EXPECT_EQ(net.lane_shapes().size(), 2u);

  // An index that points outside the lists is refused, not used.
  m.lanes[0].links[0].to_lane = 7;
  EXPECT_NE(decode_error<protocol::ReadyReply>(protocol::encode(m)).find("link out of range"),
            std::string::npos);
}

TEST(WorkerProtocol, SmallMessagesRoundTrip) {
  protocol::InjectFaultRequest f;
  f.at_step = 3;
  f.kind = gin::envs::FaultKind::kThrow;
  const auto fb = round_trip(f);
  EXPECT_EQ(fb.at_step, 3);
  EXPECT_EQ(fb.kind, gin::envs::FaultKind::kThrow);
  protocol::StepRequest s;
  s.action = {0.25, -1.0};
  EXPECT_EQ(round_trip(s).action, s.action);
  protocol::NpcStatesReply n;
  n.npcs = {agent(3, 1.0)};
  expect_same(round_trip(n).npcs.at(0), n.npcs[0]);
  protocol::ErrorReply e;
  e.kind = protocol::ErrorReply::Kind::kData;
  e.message = "env.net_file 'x': no lanes";
  const auto eb = round_trip(e);
  EXPECT_EQ(eb.kind, protocol::ErrorReply::Kind::kData);
  EXPECT_EQ(eb.message, e.message);
  round_trip(protocol::AckReply{});
  round_trip(protocol::NpcStatesRequest{});
}

TEST(WorkerProtocol, TruncatedPayloadNamesTheMissingField) {
  protocol::StepReply m;
  m.result.observation = observation();
  m.result.info.reason = gin::EndReason::goal;
  std::string bytes = protocol::encode(m);
  // Cut the last 4 bytes (live_npcs) and fix the header's length: a well-formed header over a
  // short payload.
  bytes.resize(bytes.size() - 4);
  const std::uint32_t length = static_cast<std::uint32_t>(bytes.size() - protocol::kHeaderBytes);
  std::memcpy(bytes.data() + 8, &length, 4);
  const std::string err = decode_error<protocol::StepReply>(bytes);
  EXPECT_NE(err.find("malformed StepDone message"), std::string::npos) << err;
  EXPECT_NE(err.find("expected live_npcs (i32, 4 bytes), 0 left"), std::string::npos) << err;

  // A payload shorter than its header says.
  const std::string whole = protocol::encode(m);
  const std::string cut = whole.substr(0, whole.size() - 10);
  try {
    protocol::parse_message(cut);
    FAIL() << "a short payload was accepted";
  } catch (const protocol::ProtocolError& e) {
    EXPECT_NE(std::string(e.what()).find("the header says"), std::string::npos) << e.what();
  }
  // Shorter than a header.
  EXPECT_THROW(protocol::parse_message(whole.substr(0, 5)), protocol::ProtocolError);
}

TEST(WorkerProtocol, GarbageAndMismatchesAreRefusedSayingWhatWasExpected) {
  const std::string step = protocol::encode(protocol::StepRequest{});
  auto error_of = [](const std::string& bytes) -> std::string {
    try {
      protocol::parse_message(bytes);
    } catch (const protocol::ProtocolError& e) {
      return e.what();
    }
    return "";
  };
  std::string garbage = step;
  std::memcpy(garbage.data(), "junk", 4);
  EXPECT_NE(
      error_of(garbage).find("not a gin worker message: magic 0x6b6e756a, expected 0x574e4947"),
      std::string::npos)
      << error_of(garbage);
  std::string version = step;
  version[4] = 9;
  EXPECT_NE(error_of(version).find("protocol version 9, expected " +
                                   std::to_string(gin::envs::protocol::kVersion)),
            std::string::npos)
      << error_of(version);
  std::string type = step;
  type[6] = 77;
  EXPECT_NE(error_of(type).find("unknown message type 77"), std::string::npos) << error_of(type);
  std::string huge = step;
  const std::uint32_t big = protocol::kMaxPayloadBytes + 1;
  std::memcpy(huge.data() + 8, &big, 4);
  EXPECT_NE(error_of(huge).find("at most"), std::string::npos) << error_of(huge);

  // The right format, the wrong message.
  const std::string ack = protocol::encode(protocol::AckReply{});
  EXPECT_NE(decode_error<protocol::StepReply>(ack).find("expected a StepDone message, got Ack"),
            std::string::npos);
  // Extra bytes after the last field.
  std::string longer = protocol::encode(protocol::AckReply{}) + "xy";
  const std::uint32_t two = 2;
  std::memcpy(longer.data() + 8, &two, 4);
  EXPECT_NE(decode_error<protocol::AckReply>(longer).find("2 unexpected bytes"), std::string::npos);
  // A list count that cannot fit in the bytes left (no huge allocation from garbage).
  protocol::NpcStatesReply n;
  std::string counted = protocol::encode(n);
  const std::uint32_t many = 0x7fffffff;
  std::memcpy(counted.data() + protocol::kHeaderBytes, &many, 4);
  EXPECT_NE(decode_error<protocol::NpcStatesReply>(counted).find("does not fit"),
            std::string::npos);
  // A bool that is neither 0 nor 1.
  protocol::ResetRequest r;
  std::string flag = protocol::encode(r);
  flag[protocol::kHeaderBytes + 8] = 5;
  EXPECT_NE(decode_error<protocol::ResetRequest>(flag).find("staged: expected a bool"),
            std::string::npos);
}

// Test-only structs: the same fields, one more, one renamed, moved or retyped.

/// Fields a (of type A) and b, in that order.
template <class A>
struct PairOf {
  A a{};
  double b = 0.0;
  template <class V>
  void visit(V& v) {
    v("a", a);
    v("b", b);
  }
};
using Pair = PairOf<int>;
struct PairPlusOne : Pair {
  bool c = false;
  template <class V>
  void visit(V& v) {
    Pair::visit(v);
    v("c", c);
  }
};
struct PairRenamed : Pair {
  template <class V>
  void visit(V& v) {
    v("a", a);
    v("bee", b);
  }
};
struct PairSwapped : Pair {
  template <class V>
  void visit(V& v) {
    v("b", b);
    v("a", a);
  }
};
using PairRetyped = PairOf<std::int64_t>;
/// One field, the list `items` of T.
template <class T>
struct ListOf {
  std::vector<T> items;
  template <class V>
  void visit(V& v) {
    v("items", items);
  }
};
using Nest = ListOf<Pair>;
using NestPlusOne = ListOf<PairPlusOne>;

TEST(WorkerProtocol, SchemaFingerprintChangesWithAnyFieldChange) {
  const std::uint64_t base = protocol::fingerprint_of<Pair>();
  EXPECT_EQ(protocol::fingerprint_of<Pair>(), base);
  EXPECT_EQ(protocol::schema_text<Pair>(), "a:i32;b:f64;");
  EXPECT_NE(protocol::fingerprint_of<PairPlusOne>(), base);
  EXPECT_NE(protocol::fingerprint_of<PairRenamed>(), base);
  EXPECT_NE(protocol::fingerprint_of<PairSwapped>(), base);
  EXPECT_NE(protocol::fingerprint_of<PairRetyped>(), base);
  // A field added inside a list's element changes the outer struct's fingerprint too.
  EXPECT_NE(protocol::fingerprint_of<NestPlusOne>(), protocol::fingerprint_of<Nest>());
  EXPECT_EQ(protocol::schema_text<Nest>(), "items:list[{a:i32;b:f64;}];");

  // The protocol's schema covers nested structs and enum names of the real messages.
  const std::string text = protocol::protocol_schema_text();
  EXPECT_NE(text.find("103 StepDone{result{observation{frame{time:f64;ego{id:i64;"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("kind:enum sumo_error=0 throw=1;"), std::string::npos) << text;
  EXPECT_NE(text.find("ego_placement:enum sumo=0 route=1 nearest=2;"), std::string::npos) << text;
  EXPECT_EQ(protocol::schema_fingerprint(), protocol::fingerprint(text));
}

TEST(WorkerProtocol, AnotherSchemaIsRefusedInOneLine) {
  std::string other = protocol::encode(protocol::StepRequest{});
  const std::uint32_t theirs = protocol::schema_id() ^ 0x5a5a5a5au;
  std::memcpy(other.data() + 12, &theirs, 4);
  try {
    protocol::parse_message(other);
    FAIL() << "a message of another schema was accepted";
  } catch (const protocol::ProtocolError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("worker protocol schema 0x"), std::string::npos) << what;
    EXPECT_NE(what.find("have different fields"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

using NamedList = ListOf<PairOf<std::string>>;

TEST(WorkerProtocol, ErrorsNameTheFieldsPathAndEnumValues) {
  NamedList n;
  n.items = {{"first", 1.0}, {"second", 2.0}};
  protocol::Writer w;
  protocol::FieldWriter fw(w);
  protocol::visit_struct(fw, n);
  // Cut inside the second element's double.
  const std::string payload = w.bytes().substr(0, w.bytes().size() - 3);
  protocol::Reader r("NamedList", payload);
  protocol::FieldReader fr(r);
  NamedList back;
  try {
    protocol::visit_struct(fr, back);
    FAIL() << "a truncated payload was read";
  } catch (const protocol::ProtocolError& e) {
    EXPECT_NE(std::string(e.what()).find("malformed NamedList message: truncated at byte 31: "
                                         "expected items[1].b (f64, 8 bytes), 5 left"),
              std::string::npos)
        << e.what();
  }

  protocol::InjectFaultRequest f;
  std::string bytes = protocol::encode(f);
  const std::int32_t bad = 7;
  std::memcpy(bytes.data() + protocol::kHeaderBytes + 4, &bad, 4);
  EXPECT_NE(decode_error<protocol::InjectFaultRequest>(bytes).find(
                "kind: expected one of sumo_error (0), throw (1), got 7"),
            std::string::npos)
      << decode_error<protocol::InjectFaultRequest>(bytes);
}

TEST(WorkerProtocol, ResetRequestWithoutScenarioRoundTrips) {
  protocol::ResetRequest req;
  req.seed = 7;
  const auto back = round_trip(req);
  EXPECT_EQ(back.seed, 7u);
  EXPECT_FALSE(back.staged);
  EXPECT_TRUE(back.scenario.route_edges.empty());
  EXPECT_TRUE(back.scenario.npcs.empty());
}

}  // namespace
