// The cost critic's variance on a rare large cost (algos/cost_critic.h), trained alone on
// transitions of RareCrashToy (crash probability 0.02, cost 50) by the critic's own loss, with
// the agent's gradient clipping and polyak target. The second_moment form must come within 20 %
// of the true variance; the W2 form's figure is printed beside it (it fits sqrt(Vc) to the mean
// of the per-sample sqrt(Vt), which gives about c^2 p^2 instead of c^2 p (1 - p)).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include <torch/torch.h>

#include "algos/checkpoint_io.h"
#include "algos/cost_critic.h"
#include "tests/fixtures/toy_envs.h"
#include "algos/wcsac_math.h"

namespace {

using namespace gin::algos;

constexpr double kProbability = 0.02;
constexpr double kCrashCost = 50.0;
constexpr double kGamma = 0.99;
constexpr long kTransitions = 60000;
constexpr int kBatch = 512;
constexpr int kUpdates = 3000;
constexpr double kTau = 0.02;
constexpr double kTolerance = 0.2;

struct Transitions {
  torch::Tensor state, cost, terminated, next_state;  // states one-hot over the steps left
  torch::Tensor fraction_left;                        // F_k[0] of the state
};

Transitions collect(int steps, std::uint64_t seed) {
  toy::RareCrashToy env(steps, kProbability, kCrashCost);
  std::vector<float> s, c, d, s2;
  std::uint64_t episode = 0;
  toy::Observation obs = env.reset(seed * 1000000 + episode);
  while (static_cast<long>(s.size()) < kTransitions) {
    const toy::StepResult r = env.step({0.0, 0.0});
    s.push_back(static_cast<float>(obs.path[0]));
    c.push_back(static_cast<float>(r.cost));
    d.push_back(r.terminated ? 1.0f : 0.0f);
    s2.push_back(static_cast<float>(r.observation.path[0]));
    obs = r.terminated ? env.reset(seed * 1000000 + ++episode) : r.observation;
  }
  // The critic reads the steps left one-hot, so each state is fitted on its own samples.
  auto one_hot = [steps](const std::vector<float>& v) {
    return torch::one_hot(torch::round(torch::tensor(v) * steps).to(torch::kLong), steps + 1)
        .to(torch::kFloat);
  };
  return {one_hot(s), torch::tensor(c), torch::tensor(d), one_hot(s2), torch::tensor(s)};
}

/// Variance of the discounted cost from a state with `remaining` steps left, summed directly:
/// the crash happens at step j < remaining with probability (1 - p)^j p and costs c gamma^j.
double true_variance(int remaining) {
  double mean = 0.0, second = 0.0;
  for (int j = 0; j < remaining; ++j) {
    const double weight = std::pow(1.0 - kProbability, j) * kProbability;
    const double discounted = kCrashCost * std::pow(kGamma, j);
    mean += weight * discounted;
    second += weight * discounted * discounted;
  }
  return second - mean * mean;
}

/// Trains a cost critic of the given form; returns its Vc at each remaining-steps count
/// (1 .. steps), averaged over random actions.
std::vector<double> fitted_variances(gin::CostVarianceKind form, int steps) {
  const Transitions data = collect(steps, 5);
  gin::AlgoOptions algo;
  algo.gamma = kGamma;
  algo.cost_variance = form;
  gin::ModelOptions model;
  model.critic_hidden = 64;
  torch::manual_seed(7);
  NetworkShapes shapes;
  shapes.context_features = 1;
  shapes.state_dim = steps + 1;
  shapes.cost_critic = true;
  AgentNetworks networks(model, algo, shapes, nullptr, nullptr);
  CostCritic critic(networks, algo, 0.0, steps);
  torch::optim::Adam optimizer(critic.parameters(), torch::optim::AdamOptions(1e-3));
  auto gen = at::make_generator<at::CPUGeneratorImpl>(3);
  for (int u = 0; u < kUpdates; ++u) {
    if (u == 2 * kUpdates / 3) set_learning_rate(optimizer, 1e-4);  // average the noise out
    const torch::Tensor rows = torch::randint(kTransitions, {kBatch}, gen);
    gin::replay::SampledBatch batch;
    batch.action = torch::rand({kBatch, 2}, gen) * 2.0 - 1.0;
    batch.cost = data.cost.index_select(0, rows);
    batch.terminated = data.terminated.index_select(0, rows);
    const torch::Tensor next_action = torch::rand({kBatch, 2}, gen) * 2.0 - 1.0;
    UpdateStats stats;
    const torch::Tensor loss =
        critic.loss(data.state.index_select(0, rows), data.next_state.index_select(0, rows),
                    next_action, batch, stats);
    optimizer.zero_grad();
    loss.backward();
    clip_gradients(critic.parameters(), 1.0);  // as the agent clips the cost critic
    optimizer.step();
    critic.update_target(kTau);
  }
  torch::NoGradGuard no_grad;
  std::vector<double> out;
  for (int remaining = 1; remaining <= steps; ++remaining) {
    const torch::Tensor s =
        torch::one_hot(torch::full({64}, remaining, torch::kLong), steps + 1).to(torch::kFloat);
    const torch::Tensor a = torch::rand({64, 2}, gen) * 2.0 - 1.0;
    out.push_back(critic.variance(networks->cost->forward(s, a)).mean().item<double>());
  }
  return out;
}

/// The crash rate in the collected transitions at a state with `remaining` steps left (the
/// sample's own p, to tell sampling error from fitting error).
double crash_rate(int steps, int remaining) {
  const Transitions data = collect(steps, 5);
  const torch::Tensor at =
      (data.fraction_left - static_cast<float>(remaining) / steps).abs() < 1e-6;
  return (data.cost.masked_select(at) > 0).to(torch::kDouble).mean().item<double>();
}

void expect_second_moment_fits(int steps) {
  const auto second = fitted_variances(gin::CostVarianceKind::second_moment, steps);
  const auto w2 = fitted_variances(gin::CostVarianceKind::w2, steps);
  for (int remaining = 1; remaining <= steps; ++remaining) {
    const double truth = true_variance(remaining);
    const double fitted = second[remaining - 1];
    std::printf(
        "[ variance ] %d-step toy, %d steps left: true Vc %.2f; second_moment %.2f (%+.0f %%), "
        "w2 %.2f (%+.0f %%); crash rate in the data %.4f\n",
        steps, remaining, truth, fitted, 100.0 * (fitted / truth - 1.0), w2[remaining - 1],
        100.0 * (w2[remaining - 1] / truth - 1.0), crash_rate(steps, remaining));
    EXPECT_NEAR(fitted, truth, kTolerance * truth) << remaining << " steps left";
    EXPECT_LT(w2[remaining - 1], 0.5 * truth) << "the W2 form now sees the tail: update the notes";
  }
}

// One step: Qc 1, E[C^2] 50, true variance 2500 p (1 - p) = 49 (W2: about 2500 p^2 = 1).
TEST(CostCriticFit, SecondMomentFindsTheVarianceOfARareCrashInOneStep) {
  expect_second_moment_fits(1);
}

// Five steps: the variance reaches the first state only through the bootstrap (2 c Qc' +
// gamma S' of the next state) and the polyak target.
TEST(CostCriticFit, SecondMomentFindsTheVarianceOfARareCrashOverFiveSteps) {
  expect_second_moment_fits(5);
}

}  // namespace
