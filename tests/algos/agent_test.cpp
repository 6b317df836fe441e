#include <gtest/gtest.h>

#include <filesystem>

#include "algos/agent.h"
#include "algos/sac.h"
#include "algos/toy_envs.h"
#include "algos/wcsac_math.h"
#include "gin/config.h"
#include "gin/error.h"
#include "test_configs.h"
#include "toy_loop.h"

namespace {

using namespace gin::algos;

using gin::algos::testing::small_config;

/// Fills the agent's replay with `steps` uniform-random steps of `env`.
void collect(Agent& agent, toy::Env& env, long steps) {
  toy_loop::train(agent, env, {steps, steps, steps}, 5);
}

TEST(AgentFactory, BuildsEachAlgorithmAndRejectsBadCombinations) {
  EXPECT_EQ(make_agent(small_config("sac"))->name(), "sac");
  EXPECT_EQ(make_agent(small_config("wcsac"))->name(), "wcsac");
  EXPECT_EQ(make_agent(small_config("gin"))->name(), "gin");
  auto sac_with_encoder = small_config("sac");
  sac_with_encoder.model.encoder = "social";
  EXPECT_THROW(make_agent(sac_with_encoder), gin::ConfigError);
  auto gin_without_encoder = small_config("gin");
  gin_without_encoder.model.encoder = "none";
  EXPECT_THROW(make_agent(gin_without_encoder), gin::ConfigError);
  auto gin_hmm = small_config("gin");
  gin_hmm.model.encoder = "hmm";
  EXPECT_THROW(make_agent(gin_hmm), gin::ConfigError);
}

TEST(AgentFactory, ShippedPresetsBuild) {
  for (const char* name : {"sac.yaml", "wcsac.yaml", "gin.yaml"}) {
    const auto config = gin::load_config(std::string(GIN_SOURCE_DIR) + "/experiments/configs/" + name);
    auto agent = make_agent(config);
    EXPECT_EQ(agent->name(), config.algo.name) << name;
  }
}

TEST(AgentState, SingleFrameStateIs261AtPaperSizes) {
  gin::Config c;
  c.algo.name = "sac";
  c.model.encoder = "none";
  c.model.head = "maxpool";
  AgentOptions o{c.algo, c.features, c.model, 100, 100, 1};
  Sac sac(o);
  toy::InteractingTrafficToy env;
  const auto obs = env.reset(1);
  const auto act = sac.act(obs.frame, obs.path, ActMode::kDeterministic);
  EXPECT_LE(std::abs(act.action[0]), 1.0);
  EXPECT_EQ(sac.actor->options.state_dim(), 261);
}

TEST(AgentAct, DeterministicIsRepeatableAndSamplingUsesTheGenerator) {
  auto agent = make_agent(small_config("gin"));
  toy::InteractingTrafficToy env;
  const auto obs = env.reset(3);
  agent->begin_episode();
  const auto a = agent->act(obs.frame, obs.path, ActMode::kDeterministic);
  agent->begin_episode();
  const auto b = agent->act(obs.frame, obs.path, ActMode::kDeterministic);
  EXPECT_EQ(a.action, b.action);
  agent->begin_episode();
  const auto c = agent->act(obs.frame, obs.path, ActMode::kSample);
  agent->begin_episode();
  const auto d = agent->act(obs.frame, obs.path, ActMode::kSample);
  EXPECT_NE(c.action, d.action);
  const auto u = agent->act(obs.frame, obs.path, ActMode::kUniform);
  EXPECT_LE(std::abs(u.action[0]), 1.0);
  EXPECT_LE(std::abs(u.action[1]), 1.0);
}

TEST(AgentUpdate, SacStatsAreFiniteAndTargetsMove) {
  auto agent = make_agent(small_config("sac"));
  toy::LaneKeepingToy env;
  collect(*agent, env, 200);
  auto* sac = dynamic_cast<Sac*>(agent.get());
  ASSERT_NE(sac, nullptr);
  const auto target_before = sac->q_target->parameters()[0].clone();
  const auto stats = agent->update();
  EXPECT_FALSE(stats.has_cost);
  EXPECT_FALSE(stats.has_prediction);
  EXPECT_TRUE(std::isfinite(stats.q_loss));
  EXPECT_GT(stats.actor_grad_norm, 0.0);
  EXPECT_GT(stats.critic_grad_norm, 0.0);
  EXPECT_GT(stats.beta, 0.0);
  EXPECT_NEAR(stats.lr, 3e-4, 1e-6);
  EXPECT_FALSE(torch::equal(target_before, sac->q_target->parameters()[0]));
  EXPECT_EQ(agent->updates(), 1);
}

TEST(AgentUpdate, CostCriticGradientsAreNonZeroAndKappaMoves) {
  auto agent = make_agent(small_config("wcsac"));
  toy::SpeedLimitToy env;
  collect(*agent, env, 300);  // random speeds: many steps above the limit carry cost
  auto* wcsac = dynamic_cast<Wcsac*>(agent.get());
  ASSERT_NE(wcsac, nullptr);
  std::vector<torch::Tensor> before;
  for (const auto& p : wcsac->cost->parameters()) before.push_back(p.clone());
  const double kappa_before = torch::nn::functional::softplus(wcsac->kappa_raw).item<double>();
  const auto stats = agent->update();
  EXPECT_TRUE(stats.has_cost);
  EXPECT_GT(stats.cost_grad_norm, 0.0);
  EXPECT_GT(stats.vc_mean, 0.0);
  EXPECT_NEAR(stats.cvar_mean, stats.qc_mean + cvar_multiplier(0.1) * std::sqrt(stats.vc_mean), 0.5);
  // Every tensor of both cost networks (mean and variance) was updated.
  const auto after = wcsac->cost->parameters();
  for (std::size_t i = 0; i < after.size(); ++i)
    EXPECT_FALSE(torch::equal(before[i], after[i])) << "cost critic parameter " << i << " unchanged";
  EXPECT_NE(stats.kappa, kappa_before);
  // The cost critic's target network follows by polyak averaging, the online one is not copied.
  const auto target_after = wcsac->cost_target->parameters();
  for (std::size_t i = 0; i < target_after.size(); ++i) {
    EXPECT_FALSE(torch::equal(before[i], target_after[i])) << "cost target parameter " << i << " frozen";
    EXPECT_FALSE(torch::equal(after[i], target_after[i])) << "cost target parameter " << i << " copied";
  }
}

TEST(AgentUpdate, CostConstraintOffIsTheSacObjective) {
  auto config = small_config("wcsac");
  config.algo.cost_constraint = false;
  auto agent = make_agent(config);
  toy::SpeedLimitToy env;
  collect(*agent, env, 100);
  const auto stats = agent->update();
  EXPECT_FALSE(stats.has_cost);
  EXPECT_EQ(stats.cost_grad_norm, 0.0);
}

TEST(AgentUpdate, GradientClippingClips) {
  torch::nn::Linear layer(4, 3);
  const auto loss = (layer->forward(torch::full({2, 4}, 100.0f))).pow(2).sum();
  loss.backward();
  const double before = clip_gradients(layer->parameters(), 0.5);
  EXPECT_GT(before, 0.5);
  double after = 0.0;
  for (const auto& p : layer->parameters()) after += p.grad().pow(2).sum().item<double>();
  EXPECT_NEAR(std::sqrt(after), 0.5, 1e-4);
  EXPECT_NEAR(clip_gradients(layer->parameters(), 0.0), 0.5, 1e-4);  // 0 = off: only measures
}

TEST(AgentUpdate, GinTrainsPredictorAndRl) {
  auto agent = make_agent(small_config("gin"));
  toy::InteractingTrafficToy env(8);
  collect(*agent, env, 120);
  const auto stats = agent->update();
  EXPECT_TRUE(stats.has_prediction);
  EXPECT_TRUE(stats.has_cost);
  EXPECT_GT(stats.prediction_loss, 0.0);
  EXPECT_GT(stats.prediction_ade, 0.0);
  EXPECT_GT(stats.prediction_grad_norm, 0.0);
  EXPECT_TRUE(std::isfinite(stats.actor_loss));
}

TEST(AgentUpdate, GinRandomNoiseEncoderHasNoPredictor) {
  auto config = small_config("gin");
  config.model.encoder = "random_noise";
  auto agent = make_agent(config);
  toy::InteractingTrafficToy env(8);
  collect(*agent, env, 60);
  const auto stats = agent->update();
  EXPECT_FALSE(stats.has_prediction);
  EXPECT_TRUE(std::isfinite(stats.q_loss));
}

TEST(AgentAuxCost, HazardCostIsAddedAfterTheStart) {
  auto config = small_config("gin");
  config.algo.aux_cost_start = 1;
  config.algo.aux_cost_value = 0.75;
  auto agent = make_agent(config);
  gin::Frame frame;
  frame.ego.id = 0;
  frame.ego.vx = 5.0;
  gin::AgentState other;  // overlapping the ego: the box-box case fires whatever is predicted
  other.id = 4;
  other.x = 1.0;
  other.vx = 5.0;
  frame.agents.push_back(other);
  gin::Frame next = frame;
  next.time = 0.1;
  next.ego.x += 0.5;
  next.agents[0].x += 0.5;
  const gin::replay::PathFeatures path{5, 0, 0, 0, 0};
  agent->begin_episode();
  const auto first = agent->act(frame, path, ActMode::kDeterministic);
  EXPECT_EQ(first.aux_cost, 0.0);  // env step 0 < aux_cost_start
  agent->observe({frame, path, first.action, 0.0, 2.0, false, false, next, path});
  const auto second = agent->act(next, path, ActMode::kDeterministic);
  EXPECT_TRUE(second.hazard);
  EXPECT_DOUBLE_EQ(second.aux_cost, 0.75);
  gin::Frame last = next;
  last.time = 0.2;
  agent->observe({next, path, second.action, 0.0, 2.0, false, true, last, path});
  const auto batch = agent->replay().gather({0, 1});
  EXPECT_FLOAT_EQ(batch.cost[0].item<float>(), 2.0f);
  EXPECT_FLOAT_EQ(batch.cost[1].item<float>(), 2.75f);
}

TEST(AgentCheckpoint, SaveLoadContinuesExactly) {
  for (const char* name : {"sac", "wcsac", "gin"}) {
    SCOPED_TRACE(name);
    const std::string dir = ::testing::TempDir() + "/gin_agent_ckpt_" + name;
    std::filesystem::remove_all(dir);
    const auto config = small_config(name);
    auto a = make_agent(config);
    toy::InteractingTrafficToy env(6);
    toy_loop::train(*a, env, {150, 60, 60}, 2);
    a->save(dir, /*with_replay=*/true);
    auto b = make_agent(config);
    b->load(dir);
    EXPECT_EQ(b->env_steps(), a->env_steps());
    EXPECT_EQ(b->updates(), a->updates());
    for (int i = 0; i < 3; ++i) {
      const auto sa = a->update();
      const auto sb = b->update();
      EXPECT_EQ(sa.q_loss, sb.q_loss);
      EXPECT_EQ(sa.actor_loss, sb.actor_loss);
      EXPECT_EQ(sa.cost_variance_loss, sb.cost_variance_loss);
      EXPECT_EQ(sa.kappa, sb.kappa) << i << " " << sa.kappa_loss << " " << sb.kappa_loss << " cvar " << sa.cvar_mean << " " << sb.cvar_mean;
      EXPECT_EQ(sa.prediction_loss, sb.prediction_loss);
    }
    const auto obs = env.reset(77);
    a->begin_episode();
    b->begin_episode();
    EXPECT_EQ(a->act(obs.frame, obs.path, ActMode::kSample).action,
              b->act(obs.frame, obs.path, ActMode::kSample).action);
    std::filesystem::remove_all(dir);
  }
}

TEST(AgentCheckpoint, WrongAlgorithmIsACheckpointError) {
  const std::string dir = ::testing::TempDir() + "/gin_agent_ckpt_wrong";
  std::filesystem::remove_all(dir);
  make_agent(small_config("sac"))->save(dir, false);
  auto gin_agent = make_agent(small_config("gin"));
  EXPECT_THROW(gin_agent->load(dir), gin::CheckpointError);
  EXPECT_THROW(gin_agent->load(dir + "/missing"), gin::CheckpointError);
  std::filesystem::remove_all(dir);
}

TEST(AgentCostLimit, MakeAgentDerivesTheEpisodeLengthFromTheEnvSection) {
  // T = max_episode_seconds / dt: 10 s at 0.1 s -> 100 steps; at 0.05 s -> 200 steps.
  auto config = small_config("wcsac");
  config.algo.episode_cost_limit = 10.0;
  config.env.max_episode_seconds = 10.0;
  config.env.dt = 0.1;
  const auto at_100 = make_agent(config);
  EXPECT_NEAR(dynamic_cast<Wcsac&>(*at_100).cost_limit(), per_step_cost_limit(10.0, 0.99, 100), 1e-12);
  config.env.dt = 0.05;
  const auto at_200 = make_agent(config);
  EXPECT_NEAR(dynamic_cast<Wcsac&>(*at_200).cost_limit(), per_step_cost_limit(10.0, 0.99, 200), 1e-12);
  EXPECT_NE(dynamic_cast<Wcsac&>(*at_100).cost_limit(), dynamic_cast<Wcsac&>(*at_200).cost_limit());
  const auto plain = make_agent(small_config("wcsac"));
  EXPECT_DOUBLE_EQ(dynamic_cast<Wcsac&>(*plain).cost_limit(), 0.01);  // algo.cost_limit without an episode limit
}

}  // namespace
