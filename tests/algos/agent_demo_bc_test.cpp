// The actor's behaviour-cloning term on the demonstrations of each batch (train.demo_bc_weight):
// it is the squared error of the deterministic action on the batch's demonstration rows only,
// and it pulls the policy towards the demonstrated action where the critic does not.
#include <gtest/gtest.h>

#include <cmath>

#include "algos/agent.h"
#include "algos/wcsac.h"
#include "gin/config.h"
#include "test_configs.h"
#include "tests/fixtures/toy_envs.h"

namespace {

using namespace gin::algos;
using gin::algos::testing::small_config;

/// The expert's constant action in these tests (inside the squash's range).
const gin::replay::Action kDemoAction{0.6f, -0.4f};

/// One episode of `steps` steps with reward 0: the expert's (action kDemoAction, marked as a
/// demonstration) or the learner's (uniform actions).
void play(Wcsac& agent, toy::Env& env, std::uint64_t seed, int steps, bool demonstration) {
  toy::Observation obs = env.reset(seed);
  ActingState acting;
  for (int t = 0; t < steps; ++t) {
    const ActResult act = agent.act(acting, obs.frame, obs.path, ActMode::kUniform);
    const gin::replay::Action action = demonstration ? kDemoAction : act.action;
    const toy::StepResult r = env.step(action);
    Transition tr{obs.frame, obs.path, action, 0.0, 0.0, act.aux_cost, false, t + 1 == steps,
                  r.observation.frame, r.observation.path};
    tr.demonstration = demonstration;
    agent.observe(tr);
    obs = r.observation;
  }
}

gin::Config demo_config(double bc_weight) {
  auto config = small_config("sac");
  config.train.warmup_policy = gin::WarmupPolicy::rule;
  config.train.random_steps = 40;
  config.train.demo_share = 0.25;  // 8 of the batch of 32
  config.train.demo_bc_weight = bc_weight;
  config.algo.lr = 1e-3;
  config.algo.lr_final = 1e-3;
  return config;
}

/// Mean squared distance of the deterministic action to kDemoAction over a demonstration
/// episode's states after `updates` updates.
double distance_after(double bc_weight, int updates, double* last_bc_loss) {
  auto agent = make_agent(demo_config(bc_weight));
  toy::InteractingTrafficToy env(8);
  play(*agent, env, 1, 40, true);
  play(*agent, env, 2, 200, false);
  UpdateStats s;
  for (int k = 0; k < updates; ++k) s = agent->update();
  if (last_bc_loss) *last_bc_loss = s.demo_bc_loss;
  toy::Observation obs = env.reset(1);
  ActingState acting;
  double sum = 0.0;
  for (int t = 0; t < 20; ++t) {
    const ActResult act = agent->act(acting, obs.frame, obs.path, ActMode::kDeterministic);
    sum += std::pow(act.action[0] - kDemoAction[0], 2) + std::pow(act.action[1] - kDemoAction[1], 2);
    obs = env.step(kDemoAction).observation;
  }
  return sum / 20.0;
}

TEST(AgentDemoCloning, TheBatchMarksItsDemonstrationRows) {
  auto agent = make_agent(demo_config(1.0));
  toy::InteractingTrafficToy env(8);
  play(*agent, env, 1, 40, true);
  play(*agent, env, 2, 200, false);
  const auto batch = agent->sample_batch();
  ASSERT_EQ(batch.demonstrations, 8);
  // The marked rows are the expert's: every one of them has its action.
  const auto demo_actions = batch.action.slice(0, 0, 8);
  EXPECT_TRUE(torch::allclose(demo_actions.select(1, 0), torch::full({8}, kDemoAction[0])));
  EXPECT_TRUE(torch::allclose(demo_actions.select(1, 1), torch::full({8}, kDemoAction[1])));
}

TEST(AgentDemoCloning, TheTermPullsThePolicyTowardsTheDemonstratedAction) {
  double bc_loss_without = -1.0, bc_loss_with = -1.0;
  const double without = distance_after(0.0, 150, &bc_loss_without);
  const double with = distance_after(20.0, 150, &bc_loss_with);
  EXPECT_EQ(bc_loss_without, 0.0);  // no term, nothing reported
  EXPECT_GT(bc_loss_with, 0.0);
  EXPECT_LT(bc_loss_with, 0.05);
  EXPECT_LT(with, 0.05);
  EXPECT_LT(with, 0.25 * without) << "with " << with << ", without " << without;
}

}  // namespace
