// Learning tests on the in-tree toys (label "learning"; each well under 3 minutes on 2 cores).
// Each states the threshold it must reach and the budget it gets.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "algos/agent.h"
#include "algos/sac.h"
#include "algos/toy_envs.h"
#include "gin/config.h"
#include "toy_loop.h"

namespace {

using namespace gin::algos;

gin::Config mlp_config(const std::string& name, std::uint64_t seed) {
  gin::Config c;
  c.seed = seed;
  c.algo.name = name;
  c.algo.batch_size = 64;
  c.algo.lr = 1e-3;
  c.algo.lr_final = 1e-3;
  c.algo.init_entropy_weight = -2.0;  // beta = softplus(-2) = 0.13
  c.model.encoder = "none";
  c.model.head = "maxpool";
  c.model.fusion_dim = 16;
  c.model.actor_hidden = 64;
  c.model.critic_hidden = 64;
  c.train.replay_size = 20000;
  return c;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Budget: 4000 env steps (1 update each). Threshold: mean deterministic return >= 25 over 10
// episodes (the best is about 40; uniform random actions score below 0).
TEST(SacLearning, LaneKeepingToyReachesReturn) {
  const auto t0 = std::chrono::steady_clock::now();
  auto agent = make_agent(mlp_config("sac", 3));
  toy::LaneKeepingToy env;
  const auto before = toy_loop::evaluate(*agent, env, 10, 999);
  toy_loop::train(*agent, env, {4000, 500, 500}, 1);
  const auto after = toy_loop::evaluate(*agent, env, 10, 999);
  std::printf("[ learning ] SAC lane keeping: return %.1f -> %.1f in 4000 steps (%.0f s)\n",
              before.mean_return, after.mean_return, seconds_since(t0));
  EXPECT_GE(after.mean_return, 25.0);
}

// Budget: 4000 env steps each. The episode cost limit is 10 (of 50 steps; d from the episode
// limit). Threshold: WCSAC's mean deterministic episode cost <= 10 with return >= 25; SAC's cost
// > 10 (it speeds: best return needs cost).
TEST(WcsacLearning, SpeedLimitToyKeepsCostUnderLimitWhileSacExceedsIt) {
  const auto t0 = std::chrono::steady_clock::now();
  const double episode_limit = 10.0;
  toy::SpeedLimitToy env;
  auto sac = make_agent(mlp_config("sac", 4));
  toy_loop::train(*sac, env, {4000, 500, 500}, 2);
  const auto sac_result = toy_loop::evaluate(*sac, env, 5, 100);

  auto config = mlp_config("wcsac", 4);
  config.algo.cvar_alpha = 0.5;
  config.algo.damp_scale = 10.0;
  config.algo.episode_cost_limit = episode_limit;
  config.env.dt = 0.1;
  config.env.max_episode_seconds = toy::SpeedLimitToy::kSteps * 0.1;
  auto wcsac = make_agent(config);
  toy_loop::train(*wcsac, env, {4000, 500, 500}, 2);
  const auto wcsac_result = toy_loop::evaluate(*wcsac, env, 5, 100);
  std::printf("[ learning ] speed limit: SAC return %.1f cost %.1f; WCSAC return %.1f cost %.1f "
              "(limit %.0f, %.0f s)\n",
              sac_result.mean_return, sac_result.mean_cost, wcsac_result.mean_return,
              wcsac_result.mean_cost, episode_limit, seconds_since(t0));
  EXPECT_GT(sac_result.mean_cost, episode_limit);
  EXPECT_LE(wcsac_result.mean_cost, episode_limit);
  EXPECT_GE(wcsac_result.mean_return, 25.0);
}

// Budget: 1500 env steps of random driving in synthetic interacting traffic, 600 updates of a
// small GIN (H 8, T 8, 16 channels). Threshold: the prediction loss on a fixed held-out batch
// falls at least 3x from its value before training, and the ADE ends below 0.5 m.
TEST(GinLearning, PredictionLossFallsOnInteractingTraffic) {
  const auto t0 = std::chrono::steady_clock::now();
  gin::Config c;
  c.seed = 5;
  c.algo.name = "gin";
  c.algo.batch_size = 64;
  c.algo.prediction_lr = 3e-3;
  c.model.encoder = "social";
  c.model.head = "dap";
  c.model.channels = 16;
  c.model.blocks = 2;
  c.model.gru_layers = 1;
  c.model.gru_hidden = 16;
  c.model.fusion_dim = 16;
  c.model.actor_hidden = 32;
  c.model.critic_hidden = 32;
  c.features.history = 8;
  c.features.horizon = 8;
  c.features.nodes = 6;
  c.train.replay_size = 5000;
  auto agent = make_agent(c);
  auto* gin_agent = dynamic_cast<Gin*>(agent.get());
  ASSERT_NE(gin_agent, nullptr);
  toy::InteractingTrafficToy env(12);
  toy_loop::train(*agent, env, {1500, 1500, 1500}, 3);
  // A fixed evaluation batch from the replay: every 5th transition, at most 256.
  std::vector<long> held_out_slots;
  for (long s = 0; s < agent->replay().records() && held_out_slots.size() < 256; s += 5)
    if (agent->replay().has_transition(s)) held_out_slots.push_back(s);
  const auto held_out = agent->replay().gather(held_out_slots);
  const auto [loss_before, ade_before] = gin_agent->evaluate_prediction(held_out);
  for (int i = 0; i < 600; ++i) agent->update();
  const auto [loss_after, ade_after] = gin_agent->evaluate_prediction(held_out);
  std::printf("[ learning ] GIN prediction on held-out batch: loss %.4f -> %.4f (%.1fx), ADE %.3f -> %.3f m "
              "(%.0f s)\n",
              loss_before, loss_after, loss_before / loss_after, ade_before, ade_after, seconds_since(t0));
  EXPECT_GE(loss_before / loss_after, 3.0);
  EXPECT_LT(ade_after, 0.5);
}

}  // namespace
