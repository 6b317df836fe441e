// The rule driver's junction behaviour on a synthetic network (no SUMO): it yields before a
// junction, never inside one.
#include <gtest/gtest.h>

#include <cmath>

#include "envs/road_network.h"
#include "envs/rule_driver.h"

namespace {

using gin::AgentState;
using gin::EnvOptions;
using gin::Polyline;
using gin::envs::EdgeInfo;
using gin::envs::LaneInfo;
using gin::envs::LaneLink;
using gin::envs::Observation;
using gin::envs::RoadNetwork;
using gin::envs::RuleDriver;

constexpr double kPi = 3.14159265358979323846;

/// Eastbound: lane "a_0" (x 0..50), the junction's internal lane ":j_0_0" (x 50..60), "b_0"
/// (x 60..110), all at y = 0.
RoadNetwork straight_junction() {
  auto lane = [](const char* id, int edge, double x0, double x1, bool internal) {
    LaneInfo l;
    l.id = id;
    l.edge = edge;
    l.index = 0;
    l.shape = {{x0, 0.0}, {x1, 0.0}};
    l.width = 3.2;
    l.length = x1 - x0;
    l.internal = internal;
    l.drivable = true;
    return l;
  };
  std::vector<LaneInfo> lanes = {lane("a_0", 0, 0, 50, false), lane(":j_0_0", 1, 50, 60, true),
                                 lane("b_0", 2, 60, 110, false)};
  lanes[0].links.push_back(LaneLink{2, {1}});
  std::vector<EdgeInfo> edges(3);
  edges[0] = {"a", {0}, false, true};
  edges[1] = {":j_0", {1}, true, false};
  edges[2] = {"b", {2}, false, true};
  return RoadNetwork::from_parts(std::move(lanes), std::move(edges));
}

const Polyline kRoute = {{0.0, 0.0}, {50.0, 0.0}, {60.0, 0.0}, {110.0, 0.0}};

Observation ego_at(double x, double speed) {
  Observation obs;
  obs.frame.ego.id = 0;
  obs.frame.ego.x = x;
  obs.frame.ego.vx = speed;
  obs.route_progress = x;
  return obs;
}

/// A northbound vehicle crossing the route at x, now at y, driving at `speed`.
AgentState crossing(double x, double y, double speed) {
  AgentState a;
  a.id = 1;
  a.x = x;
  a.y = y;
  a.yaw = kPi / 2.0;
  a.vy = speed;
  return a;
}

/// The rule driver of the default options on straight_junction().
class RuleDriverJunction : public ::testing::Test {
 protected:
  /// The driver's throttle with the ego at x (`speed` m/s) and `other` beside it.
  double throttle_with(double x, double speed, const AgentState& other) {
    Observation obs = ego_at(x, speed);
    obs.frame.agents.push_back(other);
    return driver.act(obs, kRoute)[0];
  }

  const RoadNetwork net = straight_junction();
  const EnvOptions env{};
  RuleDriver driver{env, net};
};

TEST_F(RuleDriverJunction, SpansAreTheInternalLanesOnThePath) {
  const auto spans = gin::envs::junction_spans(gin::features::Path(kRoute), net);
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_NEAR(spans[0].first, 50.0, 1e-9);
  EXPECT_NEAR(spans[0].second, 60.0, 1e-9);
  // A path beside the internal lane (2 m to the left) crosses no junction.
  const Polyline beside = {{0.0, 2.0}, {110.0, 2.0}};
  EXPECT_TRUE(gin::envs::junction_spans(gin::features::Path(beside), net).empty());
}

TEST_F(RuleDriverJunction, WaitsBeforeTheJunctionForTrafficThatWouldMeetItInside) {
  // Ego front at 42.25 m, 5 m/s; a vehicle 20 m south of the junction at 8 m/s reaches the
  // route in about 2.5 s, when the ego would be in the junction: beyond the 1 s horizon of the
  // short-range crossing check, so only the junction check makes the ego slow down.
  EXPECT_LT(throttle_with(40.0, 5.0, crossing(55.0, -20.0, 8.0)), 0.0);
  // Without that vehicle it keeps accelerating towards its cruise speed.
  EXPECT_GT(driver.act(ego_at(40.0, 5.0), kRoute)[0], 0.0);
  // Standing at the waiting point it holds.
  EXPECT_DOUBLE_EQ(throttle_with(47.0, 0.0, crossing(55.0, -12.0, 8.0)), -1.0);
  // Traffic that has passed the junction's conflict point does not hold it.
  EXPECT_GT(throttle_with(47.0, 0.0, crossing(55.0, 12.0, 8.0)), 0.0);
}

TEST_F(RuleDriverJunction, ClearsTheJunctionOnceInside) {
  // Ego front at 54.25 m, inside the junction; a vehicle predicted to cross 3 m ahead within
  // half a second: the ego goes on (stopping there would leave it in the crossing traffic).
  EXPECT_GT(throttle_with(52.0, 5.0, crossing(57.5, -6.0, 8.0)), 0.0);
  // A vehicle standing in its corridor now still stops it.
  EXPECT_LT(throttle_with(52.0, 5.0, crossing(58.0, 0.0, 0.0)), 0.0);
}

}  // namespace
