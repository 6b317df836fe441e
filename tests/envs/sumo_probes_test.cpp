// The probe scenarios (env.probe, envs/probes.h), the leader block of the observation and the
// paper traffic's look-out for the ego, in SUMO on the probe map.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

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
    ASSERT_GE(obs.leader_id, 0) << k;
    EXPECT_GE(leader(obs, 0), 15.0 - 1e-6) << k;  // gap
    EXPECT_LE(leader(obs, 0), 60.0 + 1e-6) << k;
    EXPECT_EQ(leader(obs, 3), 1.0) << k;  // present
    const double v0 = obs.path_features[0];
    EXPECT_GE(v0, 5.0 - 1e-6) << k;
    EXPECT_LE(v0, 12.0 + 1e-6) << k;
    EXPECT_NEAR(leader(obs, 1), v0, 1e-6) << k;  // closing on a standing vehicle
    // The rule driver stops behind it, waits, and follows it once it has driven off.
    const std::int64_t id = obs.leader_id;
    double leader_speed_max = 0.0;
    StepResult r;
    do {
      r = env.step(driver.act(obs, env.route()));
      obs = r.observation;
      if (obs.leader_id == id)
        leader_speed_max = std::max(leader_speed_max, obs.path_features[0] - leader(obs, 1));
    } while (!r.terminated && !r.truncated);
    EXPECT_GT(leader_speed_max, 5.0) << k << ": the standing vehicle never drove off";
    successes += r.info.success() ? 1 : 0;
    EXPECT_NE(r.info.reason, "collision") << k;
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
        ASSERT_GE(obs.leader_id, 0);
        EXPECT_GE(leader(obs, 0), 20.0 - 1e-6);
        EXPECT_LE(leader(obs, 0), 40.0 + 1e-6);
      } else {
        EXPECT_GE(env.live_npc_count(), 1);
        EXPECT_LT(obs.leader_id, 0);       // the crossing traffic is not on the route yet
        EXPECT_LT(leader(obs, 4), 150.0);  // the junction ahead
      }
    }
  }
}

/// The ego stands with its front 1.25 m past the stop line of the northbound approach to B1;
/// an eastbound vehicle drives towards the junction on the crossing road: in the paper's
/// traffic it stops short of the ego, SUMO's own drivers do not see it there.
int crossing_collisions(gin::TrafficKind traffic) {
  gin::EnvOptions o;
  o.probe = gin::ProbeKind::crossing;  // the probe map; the scene below replaces the probe's
  o.traffic = traffic;
  NavigationEnv env(o, 11);
  double approach = 0.0;
  for (const auto& lane : env.network().lanes())
    if (lane.id == "B0B1_0") approach = lane.length;
  ScenarioSpec s;
  s.route_edges = {"B0B1", "B1B2"};
  s.start_pos = approach - 1.0;
  gin::envs::NpcSpec npc;
  npc.lane = "A1B1_0";
  npc.pos = 60.0;
  npc.speed = 10.0;
  npc.lane_changes = false;
  npc.route = {"A1B1", "B1C1"};
  s.npcs.push_back(npc);
  int collisions = 0;
  env.reset(1, s);
  for (int t = 0; t < 150; ++t) {
    const StepResult r = env.step({-1.0, 0.0});
    if (r.info.reason == "collision") ++collisions;
    if (r.terminated || r.truncated) break;
  }
  return collisions;
}

TEST(SumoProbes, PaperTrafficStopsForAStandingEgoInItsPath) {
  EXPECT_EQ(crossing_collisions(gin::TrafficKind::paper), 0);
  const int yielding = crossing_collisions(gin::TrafficKind::yielding);
  std::printf("standing ego across the crossing road: collisions paper 0, yielding %d\n", yielding);
}

}  // namespace
