// The probe scenarios (env.probe, envs/probes.h), the leader block of the observation and the
// paper traffic's look-out for the ego, in SUMO on the probe map.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "envs/navigation_env.h"
#include "envs/rule_driver.h"
#include "gin/features/path_tracking.h"
#include "gin/seed.h"

namespace {

using gin::envs::NavigationEnv;
using gin::envs::Observation;
using gin::envs::ScenarioSpec;
using gin::envs::StepResult;
namespace gf = gin::features;

double leader(const Observation& o, int k) { return o.path_features[gf::kLeaderOffset + k]; }

TEST(SumoProbes, StandingVehicleIsTheLeaderThenDrivesOff) {
  gin::EnvOptions o;
  o.probe = gin::ProbeKind::standing;
  NavigationEnv env(o, 7);
  gin::envs::RuleDriver driver(o, env.network());
  int successes = 0;
  for (int k = 0; k < 4; ++k) {
    Observation obs = env.reset(static_cast<std::uint64_t>(k));
    const double v0 = obs.path_features[0];
    EXPECT_GE(v0, 5.0 - 1e-6) << k;
    EXPECT_LE(v0, 12.0 + 1e-6) << k;
    // The standing vehicle is the leader once within the sensor range (40 m centre to centre):
    // at a gap of 15-60 m, closing at the ego's speed. The rule driver stops behind it, waits,
    // and follows it once it has driven off.
    std::int64_t id = -1;
    double first_gap = -1.0, leader_speed_max = 0.0;
    StepResult r;
    while (true) {
      if (obs.leader_id >= 0 && id < 0) {
        id = obs.leader_id;
        first_gap = leader(obs, 0);
        EXPECT_EQ(leader(obs, 3), 1.0) << k;                           // present
        EXPECT_NEAR(leader(obs, 1), obs.path_features[0], 1e-6) << k;  // a standing vehicle
      }
      if (id >= 0 && obs.leader_id == id)
        leader_speed_max = std::max(leader_speed_max, obs.path_features[0] - leader(obs, 1));
      r = env.step(driver.act(obs, env.route()));
      obs = r.observation;
      if (r.terminated || r.truncated) break;
    }
    ASSERT_GE(id, 0) << k << ": the standing vehicle was never the leader";
    EXPECT_GE(first_gap, 15.0 - 1.5) << k;  // at most one step (1.2 m) closer than drawn
    EXPECT_LE(first_gap, 60.0) << k;
    EXPECT_GT(leader_speed_max, 5.0) << k << ": the standing vehicle never drove off";
    successes += r.info.success() ? 1 : 0;
    EXPECT_NE(r.info.reason, gin::EndReason::collision) << k;
  }
  EXPECT_EQ(successes, 4);
}

TEST(SumoProbes, EveryProbeStagesItsScene) {
  for (const gin::ProbeKind kind : {gin::ProbeKind::slow_leader, gin::ProbeKind::crossing}) {
    gin::EnvOptions o;
    o.probe = kind;
    NavigationEnv env(o, 3);
    for (int k = 0; k < 3; ++k) {
      const Observation obs = env.reset(static_cast<std::uint64_t>(k));
      EXPECT_EQ(env.route_edges(), (std::vector<std::string>{"A1B1", "B1C1"}));
      if (kind == gin::ProbeKind::slow_leader) {
        EXPECT_EQ(env.live_npc_count(), 1);
        if (obs.leader_id >= 0) {  // within the sensor range at the start
          EXPECT_GE(leader(obs, 0), 20.0 - 1e-6);
          EXPECT_LE(leader(obs, 0), 40.0 + 1e-6);
        }
      } else {
        EXPECT_GE(env.live_npc_count(), 1);
        EXPECT_LT(obs.leader_id, 0);       // the crossing traffic is not on the route yet
        EXPECT_LT(leader(obs, 4), 150.0);  // the junction ahead
      }
    }
  }
}

/// The probe map with `traffic`, for a hand-made scene around the junction B1.
gin::EnvOptions junction_options(gin::TrafficKind traffic) {
  gin::EnvOptions o;
  o.probe = gin::ProbeKind::crossing;  // the probe map; the scenes below replace the probe's
  o.traffic = traffic;
  return o;
}

/// The ego northbound on B0B1 -> B1B2, its start `before_end` m before the end of B0B1, and one
/// vehicle 60 m along the first edge of `npc_route` at 10 m/s, keeping its lane.
ScenarioSpec junction_scene(const NavigationEnv& env, double before_end,
                            const std::vector<std::string>& npc_route) {
  double approach = 0.0;
  for (const auto& lane : env.network().lanes())
    if (lane.id == "B0B1_0") approach = lane.length;
  ScenarioSpec s;
  s.route_edges = {"B0B1", "B1B2"};
  s.start_pos = approach - before_end;
  gin::envs::NpcSpec npc;
  npc.lane = npc_route.front() + "_0";
  npc.pos = 60.0;
  npc.speed = 10.0;
  npc.lane_changes = false;
  npc.route = npc_route;
  s.npcs.push_back(npc);
  return s;
}

/// The ego stands with its front 1.25 m past the stop line of the northbound approach to B1;
/// an eastbound vehicle drives towards the junction on the crossing road: in the paper's
/// traffic it stops short of the ego, SUMO's own drivers do not see it there.
int crossing_collisions(gin::TrafficKind traffic, double* closest) {
  const gin::EnvOptions o = junction_options(traffic);
  NavigationEnv env(o, 11);
  const ScenarioSpec s = junction_scene(env, 1.0, {"A1B1", "B1C1"});
  int collisions = 0;
  env.reset(1, s);
  double nearest = 1e9;  // m between the centres
  for (int t = 0; t < 150; ++t) {
    const StepResult r = env.step({-1.0, 0.0});
    for (const gin::AgentState& a : r.observation.frame.agents)
      nearest = std::min(
          nearest, std::hypot(a.x - r.observation.frame.ego.x, a.y - r.observation.frame.ego.y));
    if (r.info.reason == gin::EndReason::collision) ++collisions;
    if (r.terminated || r.truncated) break;
  }
  *closest = nearest;
  return collisions;
}

TEST(SumoProbes, PaperTrafficStopsForAStandingEgoInItsPath) {
  double paper_closest = 0.0, yielding_closest = 0.0;
  EXPECT_EQ(crossing_collisions(gin::TrafficKind::paper, &paper_closest), 0);
  // It came up to the ego and stopped there (it did not pass elsewhere or stay away).
  EXPECT_LT(paper_closest, 8.0);
  const int yielding = crossing_collisions(gin::TrafficKind::yielding, &yielding_closest);
  std::printf(
      "standing ego across the crossing road: paper 0 collisions (closest %.1f m), yielding %d "
      "(closest %.1f m)\n",
      paper_closest, yielding, yielding_closest);
}

/// The ego drives into the junction B1 northbound and stops there, its centre `stop_y` m north
/// (the junction spans y 142.8-157.2, the crossing road's lanes are at y 148.4 and 151.6); one
/// vehicle approaches from the west along `npc_route`. Returns the collisions of the episode
/// and the ego's centre y where it stood.
int turning_collisions(gin::TrafficKind traffic, const std::vector<std::string>& npc_route,
                       double stop_y, double* stood_y) {
  const gin::EnvOptions o = junction_options(traffic);
  NavigationEnv env(o, 11);
  const ScenarioSpec s = junction_scene(env, 6.0, npc_route);
  env.reset(1, s);
  int collisions = 0;
  bool braking = false;
  for (int t = 0; t < 200; ++t) {
    const StepResult r = env.step({braking ? -1.0 : 0.6, 0.0});
    const double v = r.observation.path_features[0];
    braking = braking || r.observation.frame.ego.y + v * v / (2.0 * o.max_brake) >= stop_y;
    *stood_y = r.observation.frame.ego.y;
    if (r.info.reason == gin::EndReason::collision) ++collisions;
    if (r.terminated || r.truncated) break;
  }
  return collisions;
}

TEST(SumoProbes, PaperTrafficLooksWhereItTurns) {
  // A left turn from the west sweeps across the ego's lane north of the crossing road, where a
  // straight look-out along the NPC's heading does not reach; straight traffic from the east
  // crosses the ego's box too.
  struct Case {
    std::vector<std::string> route;
    const char* name;
  };
  for (const Case& c : {Case{{"A1B1", "B1B2"}, "left turn from the west"},
                        Case{{"C1B1", "B1A1"}, "straight from the east"}}) {
    double stood = 0.0, stood_yielding = 0.0;
    EXPECT_EQ(turning_collisions(gin::TrafficKind::paper, c.route, 152.5, &stood), 0) << c.name;
    EXPECT_GT(stood, 149.0) << c.name << ": the ego did not stand inside the junction";
    EXPECT_LT(stood, 155.0) << c.name;
    const int yielding =
        turning_collisions(gin::TrafficKind::yielding, c.route, 152.5, &stood_yielding);
    std::printf("ego standing in the junction at y %.1f, %s: paper 0 collisions, yielding %d\n",
                stood, c.name, yielding);
  }
}

}  // namespace
