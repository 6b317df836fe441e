// The coefficients one update applies, pinned where a plausible mistake would hide: how far the
// target networks move (polyak tau exactly), which reduction over the twin critics the soft Q
// target and the actor loss use (the smaller twin), and the multiplier: the actor's CVaR weight
// never negative, kappa's own learning rate, which actions drive kappa, and the PID multiplier
// on the episode cost summed per environment.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include <torch/torch.h>

#include "algos/agent.h"
#include "tests/fixtures/toy_envs.h"
#include "algos/wcsac.h"
#include "algos/wcsac_math.h"
#include "gin/config.h"
#include "test_configs.h"

namespace {

using namespace gin::algos;
using gin::algos::testing::small_config;

void collect(Wcsac& agent, toy::Env& env, int steps) {
  toy::Observation obs = env.reset(3);
  ActingState acting;
  for (int t = 0; t < steps; ++t) {
    const ActResult act = agent.act(acting, obs.frame, obs.path, ActMode::kUniform);
    const toy::StepResult r = env.step(act.action);
    agent.observe({obs.frame, obs.path, act.action, r.reward, r.cost, act.aux_cost, r.terminated,
                   r.truncated, r.observation.frame, r.observation.path});
    if (r.terminated || r.truncated) {
      obs = env.reset(4 + t);
      acting.reset();
    } else {
      obs = r.observation;
    }
  }
}

std::vector<torch::Tensor> snapshot(const std::vector<torch::Tensor>& params) {
  std::vector<torch::Tensor> copy;
  for (const auto& p : params) copy.push_back(p.detach().clone());
  return copy;
}

/// Makes a ReLU MLP of the twin Q output `value` whatever its input: last layer's weight 0,
/// its bias `value`.
void make_constant(torch::nn::Sequential& net, float value) {
  torch::NoGradGuard no_grad;
  auto params = net->parameters();
  params[params.size() - 2].zero_();
  params.back().fill_(value);
}


TEST(AgentCoefficients, TargetNetworksMoveByExactlyTauPerUpdate) {
  constexpr double kTau = 0.125;  // not the default, so a hard-coded rate shows too
  auto config = small_config("wcsac");
  config.algo.polyak_tau = kTau;
  auto agent = make_agent(config);
  toy::SpeedLimitToy env;
  collect(*agent, env, 300);
  Wcsac& w = *agent;
  const auto q_before = snapshot(w.networks->q_target->parameters());
  const auto cost_before = snapshot(w.networks->cost_target->parameters());
  agent->update();
  auto expect_moved = [&](const std::vector<torch::Tensor>& before,
                          const std::vector<torch::Tensor>& target,
                          const std::vector<torch::Tensor>& online, const char* what) {
    ASSERT_EQ(before.size(), target.size());
    for (std::size_t i = 0; i < before.size(); ++i) {
      const torch::Tensor expected = (1.0 - kTau) * before[i] + kTau * online[i].detach();
      EXPECT_TRUE(torch::allclose(target[i], expected, 1e-5, 1e-6))
          << what << " parameter " << i << ": off by "
          << (target[i] - expected).abs().max().item<double>();
      EXPECT_FALSE(torch::allclose(target[i], online[i], 1e-5, 1e-6))
          << what << " parameter " << i << " copied";
    }
  };
  expect_moved(q_before, w.networks->q_target->parameters(), w.networks->q->parameters(), "Q target");
  expect_moved(cost_before, w.networks->cost_target->parameters(), w.networks->cost->parameters(), "cost target");
}

TEST(AgentCoefficients, SoftQTargetTakesTheSmallerTargetTwin) {
  auto config = small_config("sac");
  config.algo.init_entropy_weight = 1e-7;  // beta log pi' is negligible beside the twins
  auto agent = make_agent(config);
  toy::LaneKeepingToy env;
  collect(*agent, env, 100);
  Wcsac& w = *agent;
  const auto batch = agent->replay().sample(32);
  for (const float sign : {1.0f, -1.0f}) {  // whichever twin is the smaller one
    make_constant(w.networks->q_target->q1, 100.0f * sign);
    make_constant(w.networks->q_target->q2, -100.0f * sign);
    const torch::Tensor q = w.critic_targets(batch).q;
    const torch::Tensor expected =
        batch.reward + config.algo.gamma * (1.0 - batch.terminated) * -100.0;
    EXPECT_TRUE(torch::allclose(q, expected, 0.0, 1e-3))
        << "largest difference " << (q - expected).abs().max().item<double>();
  }
}

TEST(AgentCoefficients, ActorLossTakesTheSmallerTwin) {
  auto config = small_config("sac");
  config.algo.init_entropy_weight = 1e-7;
  toy::LaneKeepingToy env;
  for (const float sign : {1.0f, -1.0f}) {
    auto agent = make_agent(config);
    collect(*agent, env, 100);
    Wcsac& w = *agent;
    make_constant(w.networks->q->q1, 100.0f * sign);
    make_constant(w.networks->q->q2, -100.0f * sign);
    // The critic step moves the twins by about lr before the actor reads them: the actor loss
    // is -min(Q1, Q2) = 100 within that (the larger twin would give -100).
    const UpdateStats stats = agent->update();
    EXPECT_NEAR(stats.actor_loss, 100.0, 0.5);
  }
}

TEST(AgentMultiplier, ActorCvarWeightIsNeverNegative) {
  auto config = small_config("wcsac");
  config.algo.damp_scale = 100.0;
  config.algo.cost_limit = 50.0;  // far above any CVaR: slack, damp about +5000 > kappa
  auto agent = make_agent(config);
  toy::SpeedLimitToy env;
  collect(*agent, env, 300);
  for (int u = 0; u < 20; ++u) {
    const UpdateStats s = agent->update();
    EXPECT_GT(s.damp, s.kappa);
    EXPECT_EQ(s.cvar_weight, 0.0) << "update " << u;
  }
  config.algo.cost_limit = 0.0;  // violated: the weight is kappa - damp > kappa
  auto violated = make_agent(config);
  collect(*violated, env, 300);
  const UpdateStats s = violated->update();
  EXPECT_NEAR(s.cvar_weight, s.kappa - s.damp, 1e-9);
  EXPECT_GT(s.cvar_weight, s.kappa);
}

TEST(AgentMultiplier, KappaHasItsOwnLearningRate) {
  auto config = small_config("wcsac");
  config.algo.kappa_lr = 0.01;
  config.algo.lr = 1e-5;
  config.algo.cost_limit = 50.0;  // slack: kappa falls
  auto agent = make_agent(config);
  toy::SpeedLimitToy env;
  collect(*agent, env, 300);
  // Adam's first step moves raw kappa by the rate itself, against the gradient's sign.
  const UpdateStats s = agent->update();
  EXPECT_NEAR(agent->networks->kappa_raw.item<double>(), -0.01, 1e-6);
  EXPECT_NEAR(s.kappa, std::log1p(std::exp(-0.01)), 1e-6);
}

TEST(AgentMultiplier, KappaAndDampFollowTheReplayOrThePolicysActions) {
  const double kappa0 = std::log(2.0);  // softplus(0): the weight kappa_loss is taken at
  for (const auto source : {gin::KappaCvarKind::buffer, gin::KappaCvarKind::policy}) {
    auto config = small_config("wcsac");
    config.algo.kappa_cvar = source;
    config.algo.cost_limit = 0.2;
    auto agent = make_agent(config);
    toy::SpeedLimitToy env;
    collect(*agent, env, 300);
    const UpdateStats s = agent->update();
    // stats.cvar_mean is CVaR of the replay's actions: kappa and damp read it under buffer only.
    const double buffer_loss = kappa0 * (0.2 - s.cvar_mean);
    const double buffer_damp = config.algo.damp_scale * (0.2 - s.cvar_mean);
    if (source == gin::KappaCvarKind::buffer) {
      EXPECT_NEAR(s.kappa_loss, buffer_loss, 1e-5);
      EXPECT_NEAR(s.damp, buffer_damp, 1e-3);
    } else {
      EXPECT_GT(std::abs(s.kappa_loss - buffer_loss), 1e-4);
      EXPECT_GT(std::abs(s.damp - buffer_damp), 1e-2);
    }
  }
}

/// One step of environment `env` (of two SpeedLimitToys) with the given cost.
struct TwoEnvironments {
  toy::SpeedLimitToy envs[2];
  toy::Observation obs[2];
  ActingState acting[2];
  TwoEnvironments() {
    obs[0] = envs[0].reset(1);
    obs[1] = envs[1].reset(2);
  }
  void step(Wcsac& agent, int env, double cost, bool end) {
    const ActResult act = agent.act(acting[env], obs[env].frame, obs[env].path, ActMode::kUniform);
    const toy::StepResult r = envs[env].step(act.action);
    agent.observe({obs[env].frame, obs[env].path, act.action, r.reward, cost, 0.0, false, end,
                   r.observation.frame, r.observation.path, env});
    if (end) {
      obs[env] = envs[env].reset(10 + env);
      acting[env].reset();
    } else {
      obs[env] = r.observation;
    }
  }
};

TEST(AgentMultiplier, PidStepsOnEachEnvironmentsEpisodeCost) {
  auto config = small_config("wcsac");
  config.algo.multiplier = gin::MultiplierKind::pid;
  config.algo.episode_cost_limit = 1.0;
  config.algo.pid_kp = 1.0;  // lambda = J - 1 at an episode end
  config.algo.pid_ki = 0.0;
  config.algo.pid_kd = 0.0;
  auto agent = make_agent(config);
  TwoEnvironments two;
  // Interleaved: environment 0 costs 1 per step for 3 steps, environment 1 costs 2 per step.
  for (int t = 0; t < 3; ++t) {
    two.step(*agent, 0, 1.0, t == 2);
    two.step(*agent, 1, 2.0, false);
  }
  EXPECT_EQ(agent->update().cvar_weight, 2.0);  // J 3 of environment 0 alone
  two.step(*agent, 1, 2.0, true);               // environment 1: 4 steps, J 8
  const UpdateStats s = agent->update();
  EXPECT_EQ(s.cvar_weight, 7.0);
  EXPECT_EQ(s.kappa, 7.0);
  EXPECT_EQ(s.damp, 0.0);

  // The PID's memory is checkpointed (the running episodes' sums are not: the trainer starts
  // them again after a resume).
  const auto dir = std::filesystem::temp_directory_path() / "gin_pid_checkpoint";
  agent->save(dir.string(), true);
  auto resumed = make_agent(config);
  resumed->load(dir.string());
  EXPECT_EQ(resumed->update().cvar_weight, 7.0);
  std::filesystem::remove_all(dir);
}

TEST(AgentMultiplier, PidIntegralRaisesTheWeightWhileEpisodesExceedTheLimit) {
  auto config = small_config("wcsac");
  config.algo.multiplier = gin::MultiplierKind::pid;
  config.algo.episode_cost_limit = 1.0;
  config.algo.pid_kp = 0.0;
  config.algo.pid_ki = 0.5;
  config.algo.pid_kd = 0.0;
  auto agent = make_agent(config);
  TwoEnvironments two;
  // Episodes of cost 3 (error 2): lambda = 0.5 * 2k after k of them.
  for (int k = 1; k <= 3; ++k) {
    for (int t = 0; t < 3; ++t) two.step(*agent, 0, 1.0, t == 2);
    EXPECT_EQ(agent->update().cvar_weight, 0.5 * 2.0 * k);
  }
}

TEST(AgentMultiplier, PidEveryNStepsStepsOnTheMeanCostOfTheEpisodesThatEnded) {
  auto config = small_config("wcsac");
  config.algo.multiplier = gin::MultiplierKind::pid;
  config.algo.episode_cost_limit = 1.0;
  config.algo.pid_kp = 1.0;  // lambda = mean J - 1 at a window's end
  config.algo.pid_ki = 0.0;
  config.algo.pid_kd = 0.0;
  config.algo.pid_every_steps = 6;
  auto agent = make_agent(config);
  TwoEnvironments two;
  // Steps 1-5: environment 0 ends episodes of J 2 and J 4 (the third not yet ended); no PID
  // step before the window's sixth step.
  two.step(*agent, 0, 1.0, false);
  two.step(*agent, 0, 1.0, true);
  two.step(*agent, 0, 4.0, true);
  two.step(*agent, 0, 3.0, false);
  two.step(*agent, 1, 0.0, false);
  EXPECT_EQ(agent->update().cvar_weight, 0.0);
  two.step(*agent, 1, 0.0, false);              // step 6: mean of J 2 and 4
  EXPECT_EQ(agent->update().cvar_weight, 2.0);
  // A window in which no episode ends leaves lambda as it was.
  for (int t = 0; t < 6; ++t) two.step(*agent, 1, 0.0, false);
  EXPECT_EQ(agent->update().cvar_weight, 2.0);

  // The window is checkpointed: a resumed agent steps where the original does.
  two.step(*agent, 0, 0.0, true);  // environment 0's running episode ends with J 3
  const auto dir = std::filesystem::temp_directory_path() / "gin_pid_window_checkpoint";
  agent->save(dir.string(), true);
  auto resumed = make_agent(config);
  resumed->load(dir.string());
  std::filesystem::remove_all(dir);
  for (Wcsac* a : {agent.get(), resumed.get()}) {
    TwoEnvironments more;
    for (int t = 0; t < 4; ++t) more.step(*a, 1, 0.0, false);
    EXPECT_EQ(a->update().cvar_weight, 2.0);
    more.step(*a, 1, 1.0, true);  // step 6 of the window: episodes of J 3 and J 1
    EXPECT_EQ(a->update().cvar_weight, 1.0);
  }
}

}  // namespace
