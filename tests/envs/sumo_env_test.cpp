#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>

#include <libsumo/libsumo.h>

#include "envs/navigation_env.h"
#include "envs/sumo/in_process_env.h"
#include "envs/rule_driver.h"
#include "gin/error.h"
#include "gin/seed.h"
#include "sumo_test_support.h"

namespace {

using gin::EnvOptions;
using gin::Polyline;
using gin::Vec2;
using gin::envs::NavigationEnv;
using gin::envs::NpcSpec;
using gin::envs::Observation;
using gin::envs::RuleDriver;
using gin::envs::ScenarioSpec;
using gin::envs::StepResult;

constexpr double kPi = 3.14159265358979323846;

/// Options for staged tests: no random NPCs.
EnvOptions quiet_options() { return gin_test::options_with_npcs(0); }

/// A straight northbound route on the default map: B0B1, B1B2, B2B3 (x about 204.8, right lane).
ScenarioSpec straight_route(double start_pos = 5.0, double length = 0.0) {
  ScenarioSpec s;
  s.route_edges = {"B0B1", "B1B2", "B2B3"};
  s.start_lane = 0;
  s.start_pos = start_pos;
  s.route_length = length;
  return s;
}

/// Distance from p to the nearest lane centre line of the environment's network.
double distance_to_lanes(const NavigationEnv& env, Vec2 p) {
  double best = 1e18;
  for (const auto& lane : env.lane_shapes()) {
    const Polyline& l = lane.shape;
    for (std::size_t i = 0; i + 1 < l.size(); ++i) {
      const double dx = l[i + 1].x - l[i].x, dy = l[i + 1].y - l[i].y;
      const double l2 = dx * dx + dy * dy;
      const double t =
          l2 > 0 ? std::clamp(((p.x - l[i].x) * dx + (p.y - l[i].y) * dy) / l2, 0.0, 1.0) : 0.0;
      best = std::min(best, std::hypot(p.x - l[i].x - t * dx, p.y - l[i].y - t * dy));
    }
  }
  return best;
}

/// Every metre of the route lies on the road: within half a lane change (1.6 m on 3.2 m lanes)
/// plus slack of some lane centre line. A jump between disconnected lanes would cut across
/// blocks and fail this.
void expect_route_on_road(const NavigationEnv& env) {
  const auto& path = env.route_path();
  double worst = 0.0;
  for (double s = 0.0; s <= path.length(); s += 1.0)
    worst = std::max(worst, distance_to_lanes(env, path.point_at(s)));
  EXPECT_LT(worst, 1.8) << "route leaves the road by " << worst << " m";
}

std::vector<double> episode_trace(NavigationEnv& env, std::uint64_t seed, int steps) {
  std::vector<double> trace;
  env.reset(seed);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < steps; ++k) {
    // Mostly forward so that the episode lasts; the steering is random.
    const StepResult r = env.step({0.5 + 0.5 * u(rng), 0.1 * u(rng)});
    trace.push_back(r.observation.frame.ego.x);
    trace.push_back(r.observation.frame.ego.y);
    for (const auto& a : r.observation.frame.agents) {
      trace.push_back(static_cast<double>(a.id));
      trace.push_back(a.x);
      trace.push_back(a.y);
      trace.push_back(a.yaw);
      trace.push_back(a.vx);
    }
    trace.push_back(r.reward);
    if (r.terminated || r.truncated) break;
  }
  return trace;
}

// Each environment has its own simulator process: two run side by side, each giving the
// episode it would give alone (the in-process libsumo allowed one simulation per process).
TEST(SumoEnv, TwoLiveEnvironmentsRunSideBySide) {
  NavigationEnv a(quiet_options(), 1);
  NavigationEnv b(quiet_options(), 2);
  EXPECT_NE(a.simulator_pid(), b.simulator_pid());
  const auto ta = episode_trace(a, 3, 20);
  const auto tb = episode_trace(b, 3, 20);
  NavigationEnv alone(quiet_options(), 1);
  EXPECT_EQ(episode_trace(alone, 3, 20), ta);
  EXPECT_NE(ta, tb);  // another root seed
}

// libsumo itself still runs one simulation per process (the worker's InProcessEnv).
TEST(SumoEnv, SecondInProcessSimulationIsAClearError) {
  gin::envs::InProcessEnv env(quiet_options(), 1);
  try {
    gin::envs::InProcessEnv second(quiet_options(), 2);
    FAIL() << "a second live simulation was allowed";
  } catch (const gin::SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("one simulation per process"), std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW(env.reset(3));
}

TEST(SumoEnv, ANewEnvironmentAfterTheFirstIsDestroyed) {
  { NavigationEnv env(quiet_options(), 1); }
  NavigationEnv again(quiet_options(), 1);
  EXPECT_NO_THROW(again.reset(1));
}

TEST(SumoEnv, MissingNetworkIsADataError) {
  EnvOptions o = quiet_options();
  o.net_file = "/nonexistent/x.net.xml";
  EXPECT_THROW(NavigationEnv(o, 1), gin::DataError);
}

TEST(SumoEnvRoute, RandomRoutesHaveTheConfiguredLengthAndStayOnTheRoad) {
  const EnvOptions o = quiet_options();
  NavigationEnv env(o, 11);
  std::set<std::string> starts;
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    const Observation obs = env.reset(seed);
    const double len = env.route_path().length();
    EXPECT_GE(len, o.route_length_min - 1e-6);
    EXPECT_LE(len, o.route_length_max + 1e-6);
    // The ego starts at the path's start, on it and aligned with it.
    EXPECT_NEAR(obs.frame.ego.x, env.route().front().x, 1e-9);
    EXPECT_NEAR(obs.frame.ego.y, env.route().front().y, 1e-9);
    EXPECT_NEAR(obs.path_features[1], 0.0, 1e-6);
    EXPECT_NEAR(obs.path_features[2], 0.0, 1e-6);
    EXPECT_GE(env.route_edges().size(), 2u);
    starts.insert(env.route_edges().front());
    expect_route_on_road(env);
  }
  EXPECT_GE(starts.size(), 4u) << "random starts should vary";
}

TEST(SumoEnvRoute, LeftTurnRouteIncludesTheJunctionLanes) {
  NavigationEnv env(quiet_options(), 1);
  ScenarioSpec s;
  s.route_edges = {"B0B1", "B1A1"};
  s.start_lane = 1;
  s.start_pos = 10.0;
  env.reset(1, s);
  const auto& path = env.route_path();
  // Starts heading north (+y), ends heading west (-x), through the junction near (200, 200).
  EXPECT_NEAR(path.heading_at(0.0), kPi / 2, 1e-6);
  EXPECT_NEAR(std::abs(path.heading_at(path.length())), kPi, 1e-6);
  // Lane B0B1_1 (69.2 m left of the start) + internal left-turn lanes + B1A1 (79.2 m).
  EXPECT_GT(path.length(), 69.2 + 79.2 + 5.0);
  expect_route_on_road(env);
}

TEST(SumoEnvDeterminism, SameSeedIsBitIdenticalOtherSeedDiffers) {
  EnvOptions o;  // default: 40 NPCs, rule-breakers included
  std::vector<double> a, b, c;
  {
    NavigationEnv env(o, 5);
    a = episode_trace(env, 42, 150);
    c = episode_trace(env, 43, 150);
    b = episode_trace(env, 42, 150);  // after another episode in the same process
  }
  ASSERT_GT(a.size(), 100u);
  EXPECT_EQ(a, b);  // bit-equal positions, ids, speeds, rewards
  EXPECT_NE(a, c);
  {
    NavigationEnv env(o, 5);  // a fresh environment gives the same episode too
    EXPECT_EQ(episode_trace(env, 42, 150), a);
  }
}

TEST(SumoEnvFeatures, PathTrackingSignsOnAStraightLane) {
  NavigationEnv env(quiet_options(), 1);
  ScenarioSpec s = straight_route(10.0);
  s.ego_lateral_offset = 0.8;  // left of the path
  s.ego_yaw_offset = 0.1;      // pointing left
  s.ego_speed = 5.0;
  const Observation obs = env.reset(1, s);
  EXPECT_NEAR(obs.path_features[0], 5.0, 1e-12);
  EXPECT_NEAR(obs.path_features[1], 0.8, 1e-9);
  EXPECT_NEAR(obs.path_features[2], 0.1, 1e-9);
  EXPECT_NEAR(obs.path_features[3], 0.8, 1e-9);  // straight: same ahead
  EXPECT_NEAR(obs.path_features[4], 0.1, 1e-9);
  // Driving on while pointing left moves the ego further left.
  const StepResult r = env.step({0.0, 0.0});
  EXPECT_GT(r.observation.path_features[1], 0.8);
  ScenarioSpec right = straight_route(10.0);
  right.ego_lateral_offset = -0.5;
  right.ego_yaw_offset = -0.05;
  const Observation o2 = env.reset(2, right);
  EXPECT_NEAR(o2.path_features[1], -0.5, 1e-9);
  EXPECT_NEAR(o2.path_features[2], -0.05, 1e-9);
}

TEST(SumoEnvFeatures, PathTrackingSignsBeforeALeftTurn) {
  NavigationEnv env(quiet_options(), 1);
  ScenarioSpec s;
  s.route_edges = {"B0B1", "B1A1"};
  s.start_lane = 1;
  s.start_pos = 77.0;  // 2.2 m before the junction: 5 m ahead is inside the left turn
  const Observation obs = env.reset(1, s);
  EXPECT_NEAR(obs.path_features[2], 0.0, 1e-6);
  EXPECT_LT(obs.path_features[4], -0.05) << "the path turns left ahead";
  // The tangent at the look-ahead point is rotated to the left about that point, so the ego,
  // behind it, lies left of the tangent line (e_lat_ahead > 0, gym-carla's preview distance).
  EXPECT_GT(obs.path_features[3], 0.0);
}

TEST(SumoEnvTermination, GoalWithTheRuleDriver) {
  NavigationEnv env(quiet_options(), 1);
  const Observation first = env.reset(1, straight_route(5.0, 60.0));
  RuleDriver driver(env.options(), env.network());
  const StepResult r = gin_test::drive_rule_driver(env, driver, first, 400).last;
  EXPECT_EQ(r.info.reason, gin::EndReason::goal);
  EXPECT_TRUE(r.terminated);
  EXPECT_FALSE(r.truncated);
  EXPECT_TRUE(r.info.success());
  EXPECT_GT(r.reward, env.options().reward.success * 0.9);
  EXPECT_NEAR(r.info.route_progress, 60.0, env.options().goal_radius + 0.5);
  EXPECT_THROW(env.step({0, 0}), gin::Error);  // ended: reset first
}

/// Steers the staged ego (right lane of the two-lane straight_route) with `steer` until the
/// episode ends; the largest |e_lat| seen before the end goes to *max_abs_lateral.
StepResult steer_until_done(NavigationEnv& env, double steer, double* max_abs_lateral) {
  ScenarioSpec s = straight_route(5.0);
  s.ego_speed = 8.0;
  env.reset(1, s);
  StepResult r;
  *max_abs_lateral = 0.0;
  for (int k = 0; k < 200; ++k) {
    r = env.step({0.0, steer});
    if (r.terminated || r.truncated) break;
    *max_abs_lateral = std::max(*max_abs_lateral, std::abs(r.observation.path_features[1]));
  }
  return r;
}

TEST(SumoEnvTermination, OffCarriagewayOnlyBeyondTheSameDirectionLanes) {
  // Two lanes of 3.2 m: from the right lane's centre the carriageway ends 1.6 m to the right
  // (the 1.75 m threshold applies) and 3.2 + 1.6 = 4.8 m to the left.
  NavigationEnv env(quiet_options(), 1);
  double max_lat = 0.0;
  StepResult r = steer_until_done(env, 0.15, &max_lat);
  EXPECT_EQ(r.info.reason, gin::EndReason::off_carriageway);
  EXPECT_TRUE(r.terminated);
  EXPECT_GT(max_lat, 3.2) << "driving in the left lane of the same direction goes on";
  EXPECT_GT(r.observation.path_features[1], 4.8);
  EXPECT_LT(r.observation.path_features[1], 5.8);

  r = steer_until_done(env, -0.15, &max_lat);
  EXPECT_EQ(r.info.reason, gin::EndReason::off_carriageway);
  EXPECT_LT(r.observation.path_features[1], -env.options().off_lane_threshold);
  EXPECT_GT(r.observation.path_features[1], -env.options().off_lane_threshold - 1.0);
  EXPECT_LE(max_lat, env.options().off_lane_threshold);
  EXPECT_EQ(r.cost, 50.0) << "env.off_road_cost defaults to 50 (the hardest collision's)";
}

TEST(SumoEnvTermination, OffRoadEndsCostEnvOffRoadCostAndTheRewardCostWeightChargesIt) {
  EnvOptions o = quiet_options();
  o.off_road_cost = 20.0;
  o.reward.cost = 0.5;
  NavigationEnv env(o, 1);
  double max_lat = 0.0;
  const StepResult r = steer_until_done(env, -0.15, &max_lat);
  ASSERT_EQ(r.info.reason, gin::EndReason::off_carriageway);
  EXPECT_EQ(r.cost, 20.0);
  // The same drive without the charge: the last step's reward is 0.5 * 20 higher.
  o.reward.cost = 0.0;
  NavigationEnv plain(o, 1);
  const StepResult p = steer_until_done(plain, -0.15, &max_lat);
  ASSERT_EQ(p.info.reason, gin::EndReason::off_carriageway);
  EXPECT_NEAR(p.reward - r.reward, 10.0, 1e-9);
}

TEST(SumoEnvTermination, OffRegion) {
  EnvOptions o = quiet_options();
  o.off_lane_threshold = 1000.0;
  o.region_margin = 5.0;
  NavigationEnv env(o, 1);
  ScenarioSpec s = straight_route(5.0);
  s.ego_speed = 8.0;
  s.ego_yaw_offset = -kPi / 2;  // drives east, away from a northbound route
  env.reset(1, s);
  const StepResult r = gin_test::hold_action(env, {0.0, 0.0}, 100);
  EXPECT_EQ(r.info.reason, gin::EndReason::off_region);
  EXPECT_TRUE(r.terminated);
  EXPECT_GT(r.observation.frame.ego.x, 204.8 + 5.0);
}

TEST(SumoEnvTermination, TimeLimitIsATruncation) {
  EnvOptions o = quiet_options();
  o.max_episode_seconds = 1.0;
  NavigationEnv env(o, 1);
  env.reset(1, straight_route());
  const StepResult r = gin_test::hold_action(env, {-1.0, 0.0}, 100);
  EXPECT_EQ(r.info.reason, gin::EndReason::time_limit);
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminated);
  EXPECT_EQ(r.info.step, 10);
}

TEST(SumoEnvTermination, SumoErrorEndsTheEpisodeTruncatedAndResetRecovers) {
  NavigationEnv env(quiet_options(), 1);
  env.reset(1, straight_route());
  env.inject_fault(3);
  const StepResult r = gin_test::hold_action(env, {0.5, 0.0}, 10);
  EXPECT_EQ(r.info.reason, gin::EndReason::sim_error);
  EXPECT_TRUE(r.truncated);
  EXPECT_EQ(r.info.step, 3);
  EXPECT_NE(r.info.error.find("injected"), std::string::npos);
  // A fresh simulation on the next reset.
  env.reset(2, straight_route());
  const StepResult ok = env.step({0.5, 0.0});
  EXPECT_EQ(ok.info.reason, gin::EndReason::none);
  // The throwing form propagates to the caller.
  env.inject_fault(1, gin::envs::FaultKind::kThrow);
  env.reset(3, straight_route());
  EXPECT_THROW(env.step({0.0, 0.0}), gin::SimulationError);
  EXPECT_NO_THROW(env.reset(4, straight_route()));
}

TEST(SumoEnvCollision, StagedCrashCostsByImpactSpeed) {
  NavigationEnv env(quiet_options(), 1);
  ScenarioSpec s = straight_route(5.0);
  s.ego_speed = 6.0;
  NpcSpec parked;
  parked.lane = "B0B1_0";
  parked.pos = 40.0;  // front bumper 40 m along the lane: its rear at 35 m
  parked.hold = true;
  s.npcs.push_back(parked);
  env.reset(1, s);
  StepResult r;
  gin::EpisodeSummary summary;
  for (int k = 0; k < 200; ++k) {
    r = env.step({1.0, 0.0});
    if (gin::envs::add_step(summary, r)) break;
  }
  ASSERT_EQ(r.info.reason, gin::EndReason::collision);
  EXPECT_TRUE(r.terminated);
  EXPECT_FALSE(r.info.sumo_only_contact) << "the project's own box test must find it";
  // The episode's summary says how: into the parked car ahead, on the road.
  const gin::CollisionDetail& d = summary.collision_detail;
  EXPECT_TRUE(summary.collision);
  EXPECT_EQ(d.side, "front");
  EXPECT_GT(d.x, 2.0);
  EXPECT_LT(d.x, 6.0);  // centres about a car length apart at contact
  EXPECT_LT(std::abs(d.y), 0.5);
  EXPECT_GT(d.ego_speed, 6.0);
  EXPECT_LT(d.other_speed, 0.1);
  EXPECT_LT(std::abs(d.heading), 0.1);
  EXPECT_FALSE(d.in_junction);
  EXPECT_EQ(r.info.collision_with, 1);
  EXPECT_GT(r.info.collision_speed, 6.0);  // it accelerated from 6 m/s into a parked car
  const auto& o = env.options();
  EXPECT_DOUBLE_EQ(r.cost, std::clamp(o.collision_cost_per_speed * r.info.collision_speed,
                                      o.collision_cost_min, o.collision_cost_max));
  EXPECT_GE(r.cost, o.collision_cost_min);
  EXPECT_LE(r.cost, o.collision_cost_max);
}

TEST(SumoEnvCollision, RewardCostWeightChargesTheCollisionCost) {
  // env.reward.cost w: the colliding step's reward is w * cost lower, the others equal.
  auto crash = [](double weight) {
    gin::EnvOptions o = quiet_options();
    o.reward.cost = weight;
    NavigationEnv env(o, 1);
    ScenarioSpec s = straight_route(5.0);
    s.ego_speed = 6.0;
    NpcSpec parked;
    parked.lane = "B0B1_0";
    parked.pos = 40.0;
    parked.hold = true;
    s.npcs.push_back(parked);
    env.reset(1, s);
    std::vector<StepResult> steps;
    do steps.push_back(env.step({1.0, 0.0}));
    while (!steps.back().terminated && !steps.back().truncated && steps.size() < 200);
    return steps;
  };
  const auto paper = crash(0.0), charged = crash(2.0);
  ASSERT_EQ(paper.size(), charged.size());
  ASSERT_EQ(charged.back().info.reason, gin::EndReason::collision);
  for (std::size_t k = 0; k + 1 < paper.size(); ++k) EXPECT_EQ(paper[k].reward, charged[k].reward);
  EXPECT_GE(charged.back().cost, 1.0);
  EXPECT_NEAR(paper.back().reward - charged.back().reward, 2.0 * charged.back().cost, 1e-9);
}

TEST(SumoEnvCollision, GentleTouchCostsAtLeastTheMinimum) {
  NavigationEnv env(quiet_options(), 1);
  ScenarioSpec s = straight_route(5.0);
  s.ego_speed = 0.1;  // creeps into it: 7.5 * 0.1 < 1, so the cost is the minimum
  NpcSpec parked;
  parked.lane = "B0B1_0";
  parked.pos = 12.6;  // rear at 7.6 m; the ego's front is at 5 + 2.25 = 7.25 m
  parked.hold = true;
  s.npcs.push_back(parked);
  env.reset(1, s);
  const StepResult r = gin_test::hold_action(env, {0.0, 0.0}, 400);
  ASSERT_EQ(r.info.reason, gin::EndReason::collision);
  EXPECT_NEAR(r.info.collision_speed, 0.1, 1e-9);
  EXPECT_DOUBLE_EQ(r.cost, env.options().collision_cost_min);
}

TEST(SumoEnvTraffic, NpcBehindAStoppedEgoStopsWithoutCollision) {
  NavigationEnv env(quiet_options(), 1);
  ScenarioSpec s = straight_route(50.0);
  NpcSpec follower;
  follower.lane = "B0B1_0";
  follower.pos = 12.0;
  follower.speed = 10.0;
  follower.lane_changes = false;
  follower.route = {"B0B1", "B1B2", "B2B3"};
  s.npcs.push_back(follower);
  env.reset(1, s);
  StepResult r;
  double min_gap = 1e9;
  double last_speed = -1.0;
  bool seen_moving = false;
  for (int k = 0; k < 150; ++k) {  // 15 s with the ego standing still
    r = env.step({-1.0, 0.0});
    ASSERT_FALSE(r.terminated) << r.info.reason;
    for (const auto& a : r.observation.frame.agents) {
      if (a.id != 1) continue;
      const double gap = (r.observation.frame.ego.y - 0.5 * r.observation.frame.ego.length) -
                         (a.y + 0.5 * a.length);
      min_gap = std::min(min_gap, gap);
      last_speed = std::hypot(a.vx, a.vy);
      seen_moving = seen_moving || last_speed > 5.0;
    }
  }
  EXPECT_TRUE(seen_moving);
  EXPECT_LT(last_speed, 0.1) << "the NPC should have stopped behind the ego";
  EXPECT_GT(min_gap, 0.5) << "the NPC should keep a gap";
  EXPECT_EQ(r.info.reason, gin::EndReason::none);
}

TEST(SumoEnvTraffic, AStandingEgoIsNeverTeleported) {
  // SUMO teleports a vehicle that has stood still for --time-to-teleport seconds; for the ego
  // that ended episodes as sim_error ("Vehicle 'ego' is not known") or in SUMO's
  // getBackPositionOnLane assertion. These two episodes of the default scene teleported the
  // standing ego after 10.1 s and 13.2 s with teleporting on.
  EnvOptions o;
  gin::envs::InProcessEnv env(o, 7);
  const std::uint64_t root = gin::derive_seed(7, "rollout");
  for (std::uint64_t k : {1, 2}) {
    env.reset(gin::derive_seed(root, k));
    StepResult r;
    for (int step = 0; step < 200; ++step) {
      r = env.step({-1.0, 0.0});
      for (const std::string& id : libsumo::Simulation::getStartingTeleportIDList())
        ASSERT_NE(id, "ego") << "episode " << k << " step " << step + 1;
      if (r.terminated || r.truncated) break;
    }
    EXPECT_NE(r.info.reason, gin::EndReason::sim_error) << r.info.error;
  }
}

TEST(SumoEnvTraffic, NpcsStayAroundTheEgoAndReenterFarFromIt) {
  EnvOptions o;
  NavigationEnv env(o, 7);
  env.reset(3);
  RuleDriver driver(o, env.network());
  Observation obs = env.last_observation();
  std::set<std::int64_t> initial;
  for (const auto& a : env.npc_states()) initial.insert(a.id);
  // The paper traffic's 1.5 s headway leaves fewer free insertion points at reset (27 of 40
  // here; 30 or more with SUMO's 1 s).
  EXPECT_GE(static_cast<int>(initial.size()), o.npc_count * 3 / 5);
  std::set<std::int64_t> seen = initial;
  int late_entries = 0;
  for (int k = 0; k < 300; ++k) {
    const StepResult r = env.step(driver.act(obs, env.route()));
    obs = r.observation;
    const auto npcs = env.npc_states();
    for (const auto& a : npcs) {
      const double d = std::hypot(a.x - obs.frame.ego.x, a.y - obs.frame.ego.y);
      EXPECT_LE(d, o.npc_radius + 1e-6);
      if (seen.insert(a.id).second) {
        ++late_entries;
        // Inserted at least npc_min_spawn_distance away, less what both moved until it
        // appeared: SUMO may hold an insertion back for a step or two until its spot is free.
        constexpr double kSteps = 3.0;
        EXPECT_GE(d, o.npc_min_spawn_distance - kSteps * 2.0 * o.max_speed * o.dt)
            << "NPC " << a.id << " at step " << k;
      }
    }
    EXPECT_LE(static_cast<int>(npcs.size()), o.npc_count);
    // The frame holds exactly the NPCs within the sensor range, with finite states.
    std::size_t in_range = 0;
    for (const auto& a : npcs)
      in_range += std::hypot(a.x - obs.frame.ego.x, a.y - obs.frame.ego.y) <= o.sensor_range;
    EXPECT_EQ(obs.frame.agents.size(), in_range);
    for (const auto& a : obs.frame.agents) {
      EXPECT_TRUE(std::isfinite(a.ax) && std::isfinite(a.ay) && std::isfinite(a.yaw_rate));
      EXPECT_GT(a.id, 0);
      EXPECT_GT(a.length, 0.0);
    }
    if (r.terminated || r.truncated) break;
  }
  EXPECT_GE(env.live_npc_count(), o.npc_count / 2);
  EXPECT_GT(late_entries, 0) << "NPCs left behind should have been replaced";
  RecordProperty("late_entries", late_entries);
}

TEST(SumoEnvIrregular, RealWorldStyleNetworkWorks) {
  EnvOptions o;
  o.net_file = std::string(GIN_TEST_DATA_DIR) + "/irregular.net.xml";
  o.route_length_min = 60.0;
  o.route_length_max = 160.0;
  o.npc_count = 8;
  NavigationEnv env(o, 3);
  // The sidewalk lanes exist but are not drivable.
  int sidewalks = 0;
  for (const auto& lane : env.network().lanes()) sidewalks += lane.drivable ? 0 : 1;
  EXPECT_GT(sidewalks, 0);
  RuleDriver driver(o, env.network());
  std::map<gin::EndReason, int> reasons;
  for (std::uint64_t seed = 0; seed < 6; ++seed) {
    const Observation obs = env.reset(seed);
    const double len = env.route_path().length();
    EXPECT_GE(len, o.route_length_min - 1e-6);
    EXPECT_LE(len, o.route_length_max + 1e-6);
    expect_route_on_road(env);
    const StepResult r = gin_test::drive_rule_driver(env, driver, obs, 600).last;
    EXPECT_NE(r.info.reason, gin::EndReason::none);
    EXPECT_NE(r.info.reason, gin::EndReason::sim_error) << r.info.error;
    ++reasons[r.info.reason];
  }
  EXPECT_GE(reasons[gin::EndReason::goal], 3)
      << "the rule driver should reach most goals on a quiet net";
}

}  // namespace
