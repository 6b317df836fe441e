#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

#include "algos/agent.h"
#include "algos/state_encoders.h"
#include "algos/wcsac.h"
#include "tests/fixtures/toy_envs.h"
#include "algos/wcsac_math.h"
#include "gin/config.h"
#include "gin/error.h"
#include "test_configs.h"
#include "toy_loop.h"

namespace {

using namespace gin::algos;

using gin::algos::testing::small_config;

/// Fills the agent's replay with `steps` uniform-random steps of `env`.
void collect(Wcsac& agent, toy::Env& env, long steps) {
  toy_loop::train(agent, env, {steps, steps, steps}, 5);
}

TEST(AgentFactory, BuildsEachAlgorithmAndRejectsBadCombinations) {
  EXPECT_EQ(make_agent(small_config("sac"))->name(), "sac");
  EXPECT_EQ(make_agent(small_config("wcsac"))->name(), "wcsac");
  EXPECT_EQ(make_agent(small_config("gin"))->name(), "gin");
  auto sac_with_encoder = small_config("sac");
  sac_with_encoder.model.encoder = gin::EncoderKind::social;
  EXPECT_THROW(make_agent(sac_with_encoder), gin::ConfigError);
  auto gin_without_encoder = small_config("gin");
  gin_without_encoder.model.encoder = gin::EncoderKind::none;
  EXPECT_THROW(make_agent(gin_without_encoder), gin::ConfigError);
  auto gin_hmm = small_config("gin");
  gin_hmm.model.encoder = gin::EncoderKind::hmm;
  EXPECT_THROW(make_agent(gin_hmm), gin::ConfigError);
}

TEST(AgentComposition, TheConfigurationNamesTheComponents) {
  // One algorithm class; SAC, WCSAC and GIN differ only in what it composes.
  struct Case {
    const char* label;
    gin::Config config;
    const char* name;
    int history;
    bool cost_critic, predictor, encoder;
  };
  auto with = [](gin::Config c, const std::function<void(gin::Config&)>& f) {
    f(c);
    return c;
  };
  const std::vector<Case> cases = {
      {"sac", small_config("sac"), "sac", 1, false, false, false},
      {"wcsac", small_config("wcsac"), "wcsac", 1, true, false, false},
      {"wcsac unconstrained",
       with(small_config("wcsac"), [](gin::Config& c) { c.algo.cost_constraint = false; }), "wcsac",
       1, false, false, false},
      {"gin", small_config("gin"), "gin", 4, true, true, true},
      {"gin vgru",
       with(small_config("gin"), [](gin::Config& c) { c.model.encoder = gin::EncoderKind::vgru; }),
       "gin", 4, true, true, true},
      {"gin random_noise",
       with(small_config("gin"),
            [](gin::Config& c) { c.model.encoder = gin::EncoderKind::random_noise; }),
       "gin", 4, true, false, true},
      {"gin prediction false",
       with(small_config("gin"), [](gin::Config& c) { c.algo.prediction = false; }), "gin", 4, true,
       false, true},
      {"gin unconstrained",
       with(small_config("gin"), [](gin::Config& c) { c.algo.cost_constraint = false; }), "gin", 4,
       false, true, true},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.label);
    auto agent = make_agent(c.config);
    auto& w = *agent;
    EXPECT_EQ(w.name(), c.name);
    EXPECT_EQ(w.history(), c.history);
    EXPECT_EQ(w.has_cost_critic(), c.cost_critic);
    EXPECT_EQ(static_cast<bool>(w.networks->cost), c.cost_critic);
    EXPECT_EQ(w.has_predictor(), c.predictor);
    EXPECT_EQ(static_cast<bool>(w.networks->encoder), c.encoder);
    EXPECT_EQ(agent->replay().options().prediction_window,
              c.predictor ? c.config.features.history + c.config.features.horizon : 0);
    toy::InteractingTrafficToy env(6);
    collect(*agent, env, 80);
    const auto stats = agent->update();
    EXPECT_EQ(stats.has_cost, c.cost_critic);
    EXPECT_EQ(stats.has_prediction, c.predictor);
  }
}

TEST(AgentFactory, ShippedPresetsBuild) {
  for (const char* name : {"sac.yaml", "wcsac.yaml", "gin.yaml"}) {
    const auto config =
        gin::load_config(std::string(GIN_SOURCE_DIR) + "/experiments/configs/" + name);
    auto agent = make_agent(config);
    EXPECT_EQ(agent->name(), gin::config::name_of(config.algo.name)) << name;
  }
}

TEST(AgentState, SingleFrameStateIs261AtPaperSizes) {
  gin::Config c;
  c.algo.name = gin::AlgoKind::sac;
  c.model.encoder = gin::EncoderKind::none;
  c.model.head = gin::HeadKind::maxpool;
  c.features.leader = false;  // the paper's F_k
  AgentOptions o{c.algo, c.features, c.model, 100, 100, 1};
  Wcsac sac(o);
  toy::InteractingTrafficToy env;
  const auto obs = env.reset(1);
  ActingState acting;
  const auto act = sac.act(acting, obs.frame, obs.path, ActMode::kDeterministic);
  EXPECT_LE(std::abs(act.action[0]), 1.0);
  EXPECT_EQ(sac.networks->actor->options.state_dim(), 261);
  // With the leader block: 5 more.
  c.features.leader = true;
  Wcsac with_leader(AgentOptions{c.algo, c.features, c.model, 100, 100, 1});
  EXPECT_EQ(with_leader.networks->actor->options.state_dim(), 266);
  EXPECT_LE(
      std::abs(with_leader.act(acting, obs.frame, obs.path, ActMode::kDeterministic).action[0]),
      1.0);
}

TEST(AgentState, ScaledInputsAreTheRawNetworkOnScaledFeatures) {
  // model.scale_inputs multiplies the single-frame features and F_k by fixed scales and adds no
  // parameter: the scaled agent on raw inputs acts as the raw agent (same seed, same weights) on
  // inputs scaled by hand, for SAC (max pool over the 9 features) and GIN (F_k only).
  for (const std::string name : {"sac", "gin"}) {
    gin::Config raw_config = small_config(name);
    raw_config.features.leader = false;  // F_k alone (the leader block is always scaled)
    gin::Config scaled_config = raw_config;
    scaled_config.model.scale_inputs = true;
    auto raw = make_agent(raw_config);
    auto scaled = make_agent(scaled_config);
    auto& r = *raw;
    auto& s = *scaled;
    const int h = r.history(), n = raw_config.features.nodes, l = raw_config.features.hops;
    torch::manual_seed(5);
    const torch::Tensor nodes = torch::randn({1, 10, h, n}) * 20.0;
    const torch::Tensor adjacency = torch::rand({1, l + 1, n, n});
    const torch::Tensor positions = torch::randn({1, n, 2}) * 20.0;
    const torch::Tensor mask = torch::ones({1, h, n});
    const torch::Tensor path = torch::tensor({{12.0f, 0.4f, 0.1f, 0.5f, 0.2f}});
    torch::Tensor node_scales = torch::ones({10});
    for (int k = 0; k < 9; ++k) node_scales[k] = kSingleFrameScales[k];
    torch::Tensor path_scales = torch::ones({5});
    for (int k = 0; k < 5; ++k) path_scales[k] = kPathFeatureScales[k];
    torch::NoGradGuard no_grad;
    const torch::Tensor a_scaled = s.policy_action({nodes, adjacency, positions, mask, path});
    // GIN's encoder reads the raw graph either way; only F_k is scaled.
    const torch::Tensor by_hand_nodes =
        name == "sac" ? nodes * node_scales.view({1, 10, 1, 1}) : nodes;
    const torch::Tensor a_by_hand =
        r.policy_action({by_hand_nodes, adjacency, positions, mask, path * path_scales});
    const torch::Tensor a_raw = r.policy_action({nodes, adjacency, positions, mask, path});
    EXPECT_TRUE(torch::allclose(a_scaled, a_by_hand, 1e-5, 1e-6)) << name << a_scaled << a_by_hand;
    EXPECT_FALSE(torch::allclose(a_scaled, a_raw, 1e-3, 1e-4)) << name << ": scaling had no effect";
  }
}

TEST(AgentAct, DeterministicIsRepeatableAndSamplingUsesTheGenerator) {
  auto agent = make_agent(small_config("gin"));
  toy::InteractingTrafficToy env;
  const auto obs = env.reset(3);
  ActingState acting;
  const auto a = agent->act(acting, obs.frame, obs.path, ActMode::kDeterministic);
  acting.reset();
  const auto b = agent->act(acting, obs.frame, obs.path, ActMode::kDeterministic);
  EXPECT_EQ(a.action, b.action);
  acting.reset();
  const auto c = agent->act(acting, obs.frame, obs.path, ActMode::kSample);
  acting.reset();
  const auto d = agent->act(acting, obs.frame, obs.path, ActMode::kSample);
  EXPECT_NE(c.action, d.action);
  const auto u = agent->act(acting, obs.frame, obs.path, ActMode::kUniform);
  EXPECT_LE(std::abs(u.action[0]), 1.0);
  EXPECT_LE(std::abs(u.action[1]), 1.0);
}

/// The deterministic actions of acting on `steps` observations of `env` from reset(seed) on, each
/// step driving the ego with a fixed action (the agent's choices do not steer the sequence).
std::vector<gin::replay::Action> act_alone(Wcsac& agent, std::uint64_t seed, int steps) {
  toy::InteractingTrafficToy env(10);
  toy::Observation obs = env.reset(seed);
  ActingState acting;
  std::vector<gin::replay::Action> out;
  for (int t = 0; t < steps; ++t) {
    out.push_back(agent.act(acting, obs.frame, obs.path, ActMode::kDeterministic).action);
    obs = env.step({0.3, 0.0}).observation;
  }
  return out;
}

TEST(AgentAct, EachEnvironmentKeepsItsOwnActingWindow) {
  // Two environments interleaved on one agent act as each does alone: the acting window (H 4)
  // lives in the caller's ActingState, not in the agent. Batched over both, the same numbers up
  // to float rounding of the batch-2 products.
  auto agent = make_agent(small_config("gin"));
  const auto alone_a = act_alone(*agent, 21, 6);
  const auto alone_b = act_alone(*agent, 22, 6);
  ASSERT_NE(alone_a, alone_b);
  toy::InteractingTrafficToy env_a(10), env_b(10);
  toy::Observation a = env_a.reset(21), b = env_b.reset(22);
  ActingState state_a, state_b;
  for (int t = 0; t < 6; ++t) {
    EXPECT_EQ(agent->act(state_a, a.frame, a.path, ActMode::kDeterministic).action, alone_a[t])
        << t;
    EXPECT_EQ(agent->act(state_b, b.frame, b.path, ActMode::kDeterministic).action, alone_b[t])
        << t;
    a = env_a.step({0.3, 0.0}).observation;
    b = env_b.step({0.3, 0.0}).observation;
  }
  a = env_a.reset(21);
  b = env_b.reset(22);
  state_a.reset();
  state_b.reset();
  for (int t = 0; t < 6; ++t) {
    const auto both = agent->act({{&a.frame, &a.path, &state_a}, {&b.frame, &b.path, &state_b}},
                                 ActMode::kDeterministic);
    ASSERT_EQ(both.size(), 2u);
    for (int i = 0; i < 2; ++i) {
      EXPECT_NEAR(both[0].action[i], alone_a[t][i], 1e-5) << t;
      EXPECT_NEAR(both[1].action[i], alone_b[t][i], 1e-5) << t;
    }
    a = env_a.step({0.3, 0.0}).observation;
    b = env_b.step({0.3, 0.0}).observation;
  }
}

TEST(AgentAct, BatchedDrawsHappenInInputOrder) {
  // Uniform warm-up: a batch of two draws what acting on the first, then the second, draws.
  // Sampling: a fixed sequence of batched inputs gives fixed actions, one draw per environment.
  for (const char* name : {"sac", "gin"}) {
    SCOPED_TRACE(name);
    auto batched = make_agent(small_config(name));
    auto one_by_one = make_agent(small_config(name));
    toy::InteractingTrafficToy env_a(10), env_b(10);
    const toy::Observation a = env_a.reset(31), b = env_b.reset(32);
    ActingState sa, sb, oa, ob;
    const auto both =
        batched->act({{&a.frame, &a.path, &sa}, {&b.frame, &b.path, &sb}}, ActMode::kUniform);
    EXPECT_EQ(both[0].action, one_by_one->act(oa, a.frame, a.path, ActMode::kUniform).action);
    EXPECT_EQ(both[1].action, one_by_one->act(ob, b.frame, b.path, ActMode::kUniform).action);
    EXPECT_NE(both[0].action, both[1].action);
    std::vector<std::vector<ActResult>> runs;
    for (int run = 0; run < 2; ++run) {
      auto agent = make_agent(small_config(name));
      ActingState ra, rb;
      runs.push_back(
          agent->act({{&a.frame, &a.path, &ra}, {&a.frame, &a.path, &rb}}, ActMode::kSample));
    }
    EXPECT_EQ(runs[0][0].action, runs[1][0].action);
    EXPECT_EQ(runs[0][1].action, runs[1][1].action);
    EXPECT_NE(runs[0][0].action, runs[0][1].action);  // the same observation, two draws
  }
}

TEST(AgentAct, PredictionsOnlyWhereTheActingStateAsksAndTheAgentHasASocialContext) {
  toy::InteractingTrafficToy env(10);
  const toy::Observation obs = env.reset(41);
  auto gin_agent = make_agent(small_config("gin"));
  ActingState quiet, recording(/*record_prediction=*/true);
  EXPECT_FALSE(gin_agent->act(quiet, obs.frame, obs.path, ActMode::kDeterministic).prediction);
  const auto with = gin_agent->act(recording, obs.frame, obs.path, ActMode::kDeterministic);
  ASSERT_TRUE(with.prediction.has_value());
  const ActingPrediction& p = *with.prediction;
  ASSERT_FALSE(p.ids.empty());
  EXPECT_EQ(p.ids[0], 0);  // the ego first
  EXPECT_EQ(p.history.size(), p.ids.size());
  ASSERT_EQ(p.future.size(), p.ids.size());
  EXPECT_EQ(p.future[0].size(), static_cast<std::size_t>(small_config("gin").features.horizon + 1));
  EXPECT_EQ(p.z_dim, small_config("gin").model.gru_hidden);
  EXPECT_EQ(p.z.size(), p.ids.size() * static_cast<std::size_t>(p.z_dim));
  // Warm-up actions before the hazard starts encode nothing: no prediction.
  ActingState warm(/*record_prediction=*/true);
  EXPECT_FALSE(gin_agent->act(warm, obs.frame, obs.path, ActMode::kUniform).prediction);
  auto sac = make_agent(small_config("sac"));
  ActingState sac_state(/*record_prediction=*/true);
  EXPECT_FALSE(sac->act(sac_state, obs.frame, obs.path, ActMode::kDeterministic).prediction);
}

TEST(AgentUpdate, SacStatsAreFiniteAndTargetsMove) {
  auto agent = make_agent(small_config("sac"));
  toy::LaneKeepingToy env;
  collect(*agent, env, 200);
  auto* sac = agent.get();
  ASSERT_NE(sac, nullptr);
  const auto target_before = sac->networks->q_target->parameters()[0].clone();
  const auto stats = agent->update();
  EXPECT_FALSE(stats.has_cost);
  EXPECT_FALSE(stats.has_prediction);
  EXPECT_TRUE(std::isfinite(stats.q_loss));
  EXPECT_GT(stats.actor_grad_norm, 0.0);
  EXPECT_GT(stats.critic_grad_norm, 0.0);
  EXPECT_GT(stats.beta, 0.0);
  EXPECT_NEAR(stats.lr, 3e-4, 1e-6);
  EXPECT_FALSE(torch::equal(target_before, sac->networks->q_target->parameters()[0]));
  EXPECT_EQ(agent->updates(), 1);
}

TEST(AgentUpdate, CostCriticGradientsAreNonZeroAndKappaMoves) {
  auto agent = make_agent(small_config("wcsac"));
  toy::SpeedLimitToy env;
  collect(*agent, env, 300);  // random speeds: many steps above the limit carry cost
  auto* wcsac = agent.get();
  ASSERT_NE(wcsac, nullptr);
  std::vector<torch::Tensor> before;
  for (const auto& p : wcsac->networks->cost->parameters()) before.push_back(p.clone());
  const double kappa_before = torch::nn::functional::softplus(wcsac->networks->kappa_raw).item<double>();
  const auto stats = agent->update();
  EXPECT_TRUE(stats.has_cost);
  EXPECT_GT(stats.cost_grad_norm, 0.0);
  EXPECT_GT(stats.vc_mean, 0.0);
  EXPECT_NEAR(stats.cvar_mean, stats.qc_mean + cvar_multiplier(0.1) * std::sqrt(stats.vc_mean),
              0.5);
  // Every tensor of both cost networks (mean and variance) was updated.
  const auto after = wcsac->networks->cost->parameters();
  for (std::size_t i = 0; i < after.size(); ++i)
    EXPECT_FALSE(torch::equal(before[i], after[i]))
        << "cost critic parameter " << i << " unchanged";
  EXPECT_NE(stats.kappa, kappa_before);
  // The cost critic's target network follows by polyak averaging, the online one is not copied.
  const auto target_after = wcsac->networks->cost_target->parameters();
  for (std::size_t i = 0; i < target_after.size(); ++i) {
    EXPECT_FALSE(torch::equal(before[i], target_after[i]))
        << "cost target parameter " << i << " frozen";
    EXPECT_FALSE(torch::equal(after[i], target_after[i]))
        << "cost target parameter " << i << " copied";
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
  config.model.encoder = gin::EncoderKind::random_noise;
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
  ActingState acting;
  const auto first = agent->act(acting, frame, path, ActMode::kDeterministic);
  EXPECT_EQ(first.aux_cost, 0.0);  // env step 0 < aux_cost_start
  agent->observe({frame, path, first.action, 0.0, 2.0, first.aux_cost, false, false, next, path});
  const auto second = agent->act(acting, next, path, ActMode::kDeterministic);
  EXPECT_TRUE(second.hazard);
  EXPECT_DOUBLE_EQ(second.aux_cost, 0.75);
  gin::Frame last = next;
  last.time = 0.2;
  agent->observe({next, path, second.action, 0.0, 2.0, second.aux_cost, false, true, last, path});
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
      EXPECT_EQ(sa.kappa, sb.kappa) << i << " " << sa.kappa_loss << " " << sb.kappa_loss << " cvar "
                                    << sa.cvar_mean << " " << sb.cvar_mean;
      EXPECT_EQ(sa.prediction_loss, sb.prediction_loss);
    }
    const auto obs = env.reset(77);
    ActingState acting_a, acting_b;
    EXPECT_EQ(a->act(acting_a, obs.frame, obs.path, ActMode::kSample).action,
              b->act(acting_b, obs.frame, obs.path, ActMode::kSample).action);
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
  EXPECT_NEAR(at_100->cost_limit(), per_step_cost_limit(10.0, 0.99, 100),
              1e-12);
  config.env.dt = 0.05;
  const auto at_200 = make_agent(config);
  EXPECT_NEAR(at_200->cost_limit(), per_step_cost_limit(10.0, 0.99, 200),
              1e-12);
  EXPECT_NE(at_100->cost_limit(), at_200->cost_limit());
  const auto plain = make_agent(small_config("wcsac"));
  EXPECT_DOUBLE_EQ(plain->cost_limit(),
                   0.01);  // algo.cost_limit without an episode limit
}

}  // namespace
