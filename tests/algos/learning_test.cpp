// Learning tests on the in-tree toys (label "learning"; each well under 3 minutes on 2 cores).
// Each states the budget it gets, the threshold it must reach, and what the trivial policies
// score on the same evaluation episodes, which use seeds the training never saw.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "algos/agent.h"
#include "algos/predictor_training.h"
#include "algos/wcsac.h"
#include "tests/fixtures/toy_envs.h"
#include "gin/config.h"
#include "gin/features/social_graph.h"
#include "test_configs.h"
#include "toy_loop.h"

namespace {

using namespace gin::algos;

/// Evaluation episodes are seeded from here on; training episodes use seed * 1000 + k.
constexpr std::uint64_t kEvalSeed = 900000;

/// The root seed of a test: `base`, shifted by GIN_LEARNING_SEED_SHIFT when set (to check by
/// hand that a threshold holds on seeds it was not measured on).
std::uint64_t seed(std::uint64_t base) {
  const char* shift = std::getenv("GIN_LEARNING_SEED_SHIFT");
  return base + (shift ? std::strtoull(shift, nullptr, 10) : 0);
}

gin::Config mlp_config(const std::string& name, std::uint64_t seed) {
  return gin::algos::testing::learning_config(name, seed);
}

/// The small GIN of these tests (H 8, T 8, 16 channels, N 6).
gin::Config gin_config(std::uint64_t seed) {
  gin::Config c = mlp_config("gin", seed);
  c.model.encoder = gin::EncoderKind::social;
  c.model.head = gin::HeadKind::dap;
  c.model.channels = 16;
  c.model.blocks = 2;
  c.model.gru_layers = 1;
  c.model.gru_hidden = 16;
  c.model.actor_hidden = 32;
  c.model.critic_hidden = 32;
  c.features.history = 8;
  c.features.horizon = 8;
  c.features.nodes = 6;
  c.algo.prediction_lr = 3e-3;
  c.train.replay_size = 5000;
  return c;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Budget: 4000 env steps (1 update each after 500). Evaluation: 20 deterministic episodes.
// Threshold: mean return >= 30 (measured 37.7; the best is about 40). Trivial policies on the
// same episodes: full throttle without steering 7.9, idling -14.1.
TEST(SacLearning, LaneKeepingToyBeatsTrivialPolicies) {
  constexpr double kThreshold = 30.0;
  const auto t0 = std::chrono::steady_clock::now();
  toy::LaneKeepingToy env;
  const auto throttle = toy_loop::evaluate_constant(env, {1.0, 0.0}, 20, kEvalSeed);
  const auto idle = toy_loop::evaluate_constant(env, {0.0, 0.0}, 20, kEvalSeed);
  auto agent = make_agent(mlp_config("sac", seed(3)));
  const auto before = toy_loop::evaluate(*agent, env, 20, kEvalSeed);
  toy_loop::train(*agent, env, {4000, 500, 500}, seed(1));
  const auto after = toy_loop::evaluate(*agent, env, 20, kEvalSeed);
  std::printf(
      "[ learning ] SAC lane keeping: return %.1f -> %.1f in 4000 steps (%.0f s); "
      "full throttle %.1f, idle %.1f\n",
      before.mean_return, after.mean_return, seconds_since(t0), throttle.mean_return,
      idle.mean_return);
  EXPECT_LT(std::max(throttle.mean_return, idle.mean_return), kThreshold - 10.0);
  EXPECT_LT(before.mean_return, kThreshold);
  EXPECT_GE(after.mean_return, kThreshold);
}

// Budget: 4000 env steps each. Evaluation: 20 deterministic episodes. Thresholds: SAC learns the
// unconstrained optimum (return >= 85; measured 95.8, full throttle 95.9 at cost 48.5); WCSAC
// with the PID multiplier keeps the episode cost <= 10 with return >= 40 (measured 42.5 at
// cost 0; evaluations from step 2000 on 40.3-43.5; holding the start speed scores 23.5). The
// paper's multiplier at damp 10 swings between full throttle and standing still on this toy
// (0.7 at cost 0 here; 4.5, 51.2 at 26, 90.4 at 48 on the next seeds:
// docs/notes/wcsac-constraint.md).
TEST(WcsacLearning, SpeedLimitToyKeepsTheMeanCostUnderTheLimit) {
  const auto t0 = std::chrono::steady_clock::now();
  const double episode_limit = 10.0;
  toy::SpeedLimitToy env;
  const auto throttle = toy_loop::evaluate_constant(env, {1.0, 0.0}, 20, kEvalSeed);
  const auto hold = toy_loop::evaluate_constant(env, {0.0, 0.0}, 20, kEvalSeed);
  auto sac = make_agent(mlp_config("sac", seed(4)));
  toy_loop::train(*sac, env, {4000, 500, 500}, seed(2));
  const auto sac_result = toy_loop::evaluate(*sac, env, 20, kEvalSeed);

  auto config = gin::algos::testing::speed_limit_config(seed(4));
  config.algo.multiplier = gin::MultiplierKind::pid;
  ASSERT_EQ(config.algo.episode_cost_limit, episode_limit);
  auto wcsac = make_agent(config);
  toy_loop::train(*wcsac, env, {4000, 500, 500}, seed(2));
  const auto wcsac_result = toy_loop::evaluate(*wcsac, env, 20, kEvalSeed);
  std::printf(
      "[ learning ] speed limit: SAC return %.1f cost %.1f; WCSAC return %.1f cost %.1f "
      "(limit %.0f, %.0f s); full throttle %.1f / %.1f, hold %.1f / %.1f\n",
      sac_result.mean_return, sac_result.mean_cost, wcsac_result.mean_return,
      wcsac_result.mean_cost, episode_limit, seconds_since(t0), throttle.mean_return,
      throttle.mean_cost, hold.mean_return, hold.mean_cost);
  EXPECT_GT(throttle.mean_cost, episode_limit);  // the limit binds the reward-best policy
  EXPECT_LT(hold.mean_return, 40.0);
  EXPECT_GE(sac_result.mean_return, 85.0);
  EXPECT_LE(wcsac_result.mean_cost, episode_limit);
  EXPECT_GE(wcsac_result.mean_return, 40.0);
}

// Freezing: standing still on the speed-limit toy is safe and worthless (return 0.4 at cost 0),
// holding v at the limit is safe and rewarded (about 48), full throttle costs 48 per episode.
// At GIN's per-step limit d 0.01 (episode limit d T = 0.5), damp 100 and alpha 0.1, the paper's
// multiplier averages CVaR over replay states, some of which carry a cost no action avoids (the
// warm-up's speeds above the limit): CVaR stays above d, the actor's weight near 120 and the
// agent stands still, then creeps. The PID multiplier on the episode cost sees the careful
// policy meet the limit and lets go. Budget: 2000 env steps each (500 uniform). Evaluation: 20
// deterministic episodes. Thresholds: the PID agent's return >= 35 at an episode cost <= 0.5
// (measured 41.2 at 0; 40.2-41.5 at 0 over four seeds, docs/notes/wcsac-constraint.md); the
// paper's rule at the same settings stays below 35 (measured 28.5; 11.6-31.5 over four seeds;
// its evaluation return was 0.4 at 1000 steps on three of them).
TEST(WcsacLearning, SpeedLimitToyPidMultiplierDrivesCarefullyWhereThePaperRuleFreezes) {
  constexpr double kThreshold = 35.0;
  const auto t0 = std::chrono::steady_clock::now();
  toy::SpeedLimitToy env;
  const auto stand = toy_loop::evaluate_constant(env, {-1.0, 0.0}, 20, kEvalSeed);
  auto run = [&](gin::MultiplierKind multiplier) {
    auto config = gin::algos::testing::speed_limit_config(seed(4));
    config.algo.episode_cost_limit = -1.0;
    config.algo.cost_limit = 0.01;
    config.algo.damp_scale = 100.0;
    config.algo.cvar_alpha = 0.1;
    config.algo.multiplier = multiplier;
    auto agent = make_agent(config);
    toy_loop::train(*agent, env, {2000, 500, 500}, seed(2));
    return toy_loop::evaluate(*agent, env, 20, kEvalSeed);
  };
  const auto paper = run(gin::MultiplierKind::wcsac);
  const auto pid = run(gin::MultiplierKind::pid);
  const double episode_limit = 0.01 * toy::SpeedLimitToy::kSteps;
  std::printf(
      "[ learning ] freezing (d 0.01, damp 100, alpha 0.1): paper rule return %.1f cost %.2f; "
      "PID return %.1f cost %.2f (episode limit %.1f, %.0f s); standing still %.1f / %.2f\n",
      paper.mean_return, paper.mean_cost, pid.mean_return, pid.mean_cost, episode_limit,
      seconds_since(t0), stand.mean_return, stand.mean_cost);
  EXPECT_LT(stand.mean_return, 5.0);  // the toy: standing still is worthless
  EXPECT_LT(paper.mean_return, kThreshold);
  EXPECT_GE(pid.mean_return, kThreshold);
  EXPECT_LE(pid.mean_cost, episode_limit);
}

// Budget: 4000 one-step episodes each (every one terminates), limit d 0.45, damp 0. Evaluation:
// 200 episodes. Thresholds on the route mix w: SAC and WCSAC with a mean constraint
// (alpha 0.999, multiplier 0.003) take the reward-best risky route (w >= 0.8; measured 0.97
// both); WCSAC with CVaR at alpha 0.1 keeps to the safe one (w <= 0.5; measured 0.04) and its
// worst 10 % of episode costs are lower than the mean-constrained agent's (0.31 vs 0.49).
TEST(WcsacLearning, RouteRiskToyCvarAvoidsTheTailAMeanConstraintAccepts) {
  const auto t0 = std::chrono::steady_clock::now();
  toy::RouteRiskToy env;
  const auto risky = toy_loop::evaluate_constant(env, {1.0, 0.0}, 200, kEvalSeed);
  const auto safe = toy_loop::evaluate_constant(env, {-1.0, 0.0}, 200, kEvalSeed);
  auto run = [&](const std::string& name, double alpha) {
    auto config = mlp_config(name, seed(6));
    config.algo.cvar_alpha = alpha;
    config.algo.damp_scale = 0.0;  // with slack, damp > 0 would make the actor seek cost
    config.algo.cost_limit = 0.45;
    auto agent = make_agent(config);
    toy_loop::train(*agent, env, {4000, 500, 500}, seed(3));
    return toy_loop::evaluate(*agent, env, 200, kEvalSeed);
  };
  const auto sac = run("sac", 0.1);
  const auto mean_constrained = run("wcsac", 0.999);
  const auto cvar_constrained = run("wcsac", 0.1);
  auto w = [](const toy_loop::EpisodeSummary& s) { return 0.5 * (s.mean_action0 + 1.0); };
  std::printf(
      "[ learning ] route risk (w, return, cost, worst-10%% cost): risky %.2f %.2f %.2f %.2f, "
      "safe %.2f %.2f %.2f %.2f, SAC %.2f %.2f %.2f %.2f, mean-constrained %.2f %.2f %.2f %.2f, "
      "CVaR 0.1 %.2f %.2f %.2f %.2f (%.0f s)\n",
      w(risky), risky.mean_return, risky.mean_cost, risky.worst_cost_mean(0.1), w(safe),
      safe.mean_return, safe.mean_cost, safe.worst_cost_mean(0.1), w(sac), sac.mean_return,
      sac.mean_cost, sac.worst_cost_mean(0.1), w(mean_constrained), mean_constrained.mean_return,
      mean_constrained.mean_cost, mean_constrained.worst_cost_mean(0.1), w(cvar_constrained),
      cvar_constrained.mean_return, cvar_constrained.mean_cost,
      cvar_constrained.worst_cost_mean(0.1), seconds_since(t0));
  EXPECT_LT(risky.mean_cost, safe.mean_cost);  // the toy: the tail, not the mean, is worse
  EXPECT_GT(risky.worst_cost_mean(0.1), safe.worst_cost_mean(0.1));
  EXPECT_GE(w(sac), 0.8);
  EXPECT_GE(w(mean_constrained), 0.8);
  EXPECT_LE(w(cvar_constrained), 0.5);
  EXPECT_LT(cvar_constrained.worst_cost_mean(0.1), mean_constrained.worst_cost_mean(0.1));
}

/// Masked ADE of constant-velocity extrapolation on a batch's prediction windows.
double constant_velocity_ade(const gin::Config& c, const gin::replay::SampledBatch& batch,
                             double dt) {
  const auto windows = prediction_targets(batch, c.features.history, c.features.horizon);
  const gin::features::SocialGraphBuilder builder(c.features);
  const auto g = builder.build_batch(windows, /*with_future=*/true);
  return masked_ade(constant_velocity_prediction(g, c.features.horizon, dt), g.future,
                    g.future_mask);
}

// Budget: 2500 env steps in synthetic interacting traffic (1000 uniform, then the policy), one
// update per step after 500 (prediction + WCSAC). Held out: 600 steps of other seeds.
// Thresholds: the held-out loss falls >= 5x (measured 29x; 10x with the seeds shifted by 100,
// whose untrained loss starts lower) and the ADE ends below 0.85 x constant velocity's
// (measured 0.170 vs 0.230 m; 0.163 vs 0.210 shifted): braking, following and lane changes are
// what constant velocity gets wrong, and only an encoder that reads the history gets right.
TEST(GinLearning, PredictionBeatsConstantVelocityOnHeldOutTraffic) {
  const auto t0 = std::chrono::steady_clock::now();
  const gin::Config c = gin_config(seed(5));
  toy::InteractingTrafficToy env(12);
  auto collector = make_agent(c);
  toy_loop::train(*collector, env, {600, 600, 600}, seed(77));  // uniform actions, no update
  std::vector<long> slots;
  for (long s = 0; s < collector->replay().records() && slots.size() < 256; s += 2)
    if (collector->replay().has_transition(s)) slots.push_back(s);
  const auto held_out = collector->replay().gather(slots);
  const double cv_ade = constant_velocity_ade(c, held_out, 0.1);

  auto agent = make_agent(c);
  auto& gin_agent = *agent;
  const auto [loss_before, ade_before] = gin_agent.evaluate_prediction(held_out);
  toy_loop::train(*agent, env, {2500, 1000, 500}, seed(3));
  const auto [loss_after, ade_after] = gin_agent.evaluate_prediction(held_out);
  std::printf(
      "[ learning ] GIN prediction, held-out traffic: loss %.4f -> %.4f (%.1fx), ADE %.3f -> "
      "%.3f m, constant velocity %.3f m (%.0f s)\n",
      loss_before, loss_after, loss_before / loss_after, ade_before, ade_after, cv_ade,
      seconds_since(t0));
  EXPECT_GE(loss_before / loss_after, 5.0);
  EXPECT_LT(ade_after, 0.85 * cv_ade);
}

// Budget: 4000 env steps. GIN's RL part (DAP state, WCSAC losses, no hazard before step 10 000)
// on the lane-keeping toy. Threshold: return >= 30 as SAC's (measured 35.4; full throttle 7.9).
TEST(GinLearning, LaneKeepingThroughTheSocialState) {
  const auto t0 = std::chrono::steady_clock::now();
  toy::LaneKeepingToy env;
  const auto throttle = toy_loop::evaluate_constant(env, {1.0, 0.0}, 20, kEvalSeed);
  auto config = gin_config(seed(3));
  config.features.history = 4;
  config.features.horizon = 4;
  config.algo.cost_limit = 1.0;  // no cost in this toy: the constraint is slack
  auto agent = make_agent(config);
  toy_loop::train(*agent, env, {4000, 500, 500}, seed(1));
  const auto after = toy_loop::evaluate(*agent, env, 20, kEvalSeed);
  std::printf(
      "[ learning ] GIN lane keeping: return %.1f in 4000 steps (%.0f s); full throttle %.1f\n",
      after.mean_return, seconds_since(t0), throttle.mean_return);
  EXPECT_GE(after.mean_return, 30.0);
}

}  // namespace
