// Actor and critics: the squashed-Gaussian log-density against an independent
// change-of-variables value, sampling, clamps, gradients, clone(), positive variance.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <ATen/CPUGeneratorImpl.h>

#include <cmath>

#include "gin/error.h"
#include "modules/actor_critic.h"
#include "tests/modules/module_checks.h"

namespace gm = gin::modules;
using gm::testing::max_abs;

namespace {
constexpr int64_t kB = 5, kS = 11, kA = 2;
at::Generator generator(uint64_t seed) { return at::make_generator<at::CPUGeneratorImpl>(seed); }

/// log p_A(a) for a = tanh(u), u ~ N(m, s^2), by the change of variables with the Jacobian of
/// tanh taken numerically (central difference, double precision): log N(u) - log |da/du|.
double change_of_variables_log_prob(double u, double m, double s) {
  const double h = 1e-6;
  const double jacobian = (std::tanh(u + h) - std::tanh(u - h)) / (2.0 * h);
  const double gaussian = -0.5 * std::pow((u - m) / s, 2) - std::log(s) - 0.5 * std::log(2 * M_PI);
  return gaussian - std::log(jacobian);
}
}  // namespace

TEST(SquashedGaussianLogProb, EqualsChangeOfVariables) {
  const std::vector<double> us = {-3.0, -1.2, -0.3, 0.0, 0.4, 1.7, 2.9};
  for (double u0 : us) {
    for (double m : {-0.5, 0.8}) {
      for (double s : {0.3, 1.4}) {
        // Two action dimensions: the log-density is the sum of the per-dimension values.
        const double u1 = -0.6 * u0 + 0.1;
        const torch::Tensor u = torch::tensor({{u0, u1}}, torch::kDouble);
        const torch::Tensor mean = torch::tensor({{m, m}}, torch::kDouble);
        const torch::Tensor log_std = torch::full({2}, std::log(s), torch::kDouble);
        const double got = gm::squashed_gaussian_log_prob(u, mean, log_std).item<double>();
        const double want =
            change_of_variables_log_prob(u0, m, s) + change_of_variables_log_prob(u1, m, s);
        EXPECT_NEAR(got, want, 1e-6) << "u " << u0 << " m " << m << " s " << s;
      }
    }
  }
}

TEST(SquashedGaussianLogProb, TanhLogDetStableForLargeU) {
  const torch::Tensor u = torch::tensor({-30.0f, -15.0f, 15.0f, 30.0f});
  const torch::Tensor got = gm::tanh_log_det(u);
  EXPECT_TRUE(torch::isfinite(got).all().item<bool>());
  // log(1 - tanh(u)^2) = log 4 - 2|u| - 2 log(1 + exp(-2|u|)) ~ log 4 - 2|u|.
  const torch::Tensor asymptote = std::log(4.0) - 2.0 * u.abs();
  EXPECT_LT(max_abs(got, asymptote), 1e-4);
  // The naive formula underflows in float.
  EXPECT_FALSE(torch::isfinite(torch::log(1 - torch::tanh(u).pow(2))).all().item<bool>());
}

TEST(SquashedGaussianActor, ShapesRangeAndDeterministicMode) {
  torch::manual_seed(1);
  gm::SquashedGaussianActor actor(gm::SquashedGaussianActorOptions(kS).hidden(32));
  const torch::Tensor s = torch::randn({kB, kS});
  const gm::ActorOutput det = actor->forward(s, true);
  EXPECT_EQ(det.action.sizes(), (std::vector<int64_t>{kB, kA}));
  EXPECT_EQ(det.log_prob.sizes(), (std::vector<int64_t>{kB}));
  EXPECT_EQ(det.mean.sizes(), (std::vector<int64_t>{kB, kA}));
  EXPECT_TRUE(torch::equal(det.action, torch::tanh(det.mean)));
  EXPECT_TRUE(torch::equal(actor->act_deterministic(s), det.action));
  EXPECT_THROW(actor->forward(s, false), gin::Error);  // sampling needs a generator
  const gm::ActorOutput a = actor->forward(s, false, generator(3));
  const gm::ActorOutput b = actor->forward(s, false, generator(3));
  EXPECT_TRUE(torch::equal(a.action, b.action));
  EXPECT_FALSE(torch::equal(a.action, det.action));
  EXPECT_LE(a.action.abs().max().item<double>(), 1.0);
  // The reported log-prob is the density of the returned action.
  const torch::Tensor u = torch::atanh(a.action.to(torch::kDouble));
  const torch::Tensor log_std = actor->log_std_param.to(torch::kDouble);
  EXPECT_LT(max_abs(a.log_prob.to(torch::kDouble),
                    gm::squashed_gaussian_log_prob(u, a.mean.to(torch::kDouble), log_std)),
            2e-3);
}

TEST(SquashedGaussianActor, SampleMomentsFollowTheStd) {
  gm::SquashedGaussianActor actor(gm::SquashedGaussianActorOptions(kS).hidden(16));
  {
    torch::NoGradGuard g;
    actor->log_std_param.fill_(std::log(0.2));
  }
  const torch::Tensor s = torch::zeros({20000, kS});
  const auto out = actor->forward(s, false, generator(9));
  const torch::Tensor u = torch::atanh(out.action.to(torch::kDouble).clamp(-1 + 1e-12, 1 - 1e-12));
  EXPECT_NEAR((u - out.mean.to(torch::kDouble)).std().item<double>(), 0.2, 0.01);
}

TEST(SquashedGaussianActor, LogStdClampAndStateDependentHead) {
  gm::SquashedGaussianActor fixed(gm::SquashedGaussianActorOptions(kS).hidden(16));
  {
    torch::NoGradGuard g;
    fixed->log_std_param.fill_(7.0);
  }
  const torch::Tensor s = torch::randn({kB, kS});
  EXPECT_NEAR(fixed->log_std(torch::zeros({1, 16})).max().item<double>(), 2.0, 1e-7);
  gm::SquashedGaussianActor dependent(
      gm::SquashedGaussianActorOptions(kS).hidden(16).state_dependent_std(true).log_std_min(-5));
  EXPECT_FALSE(dependent->log_std_param.defined());
  ASSERT_TRUE(dependent->log_std_head);
  const torch::Tensor ls = dependent->log_std(dependent->trunk->forward(s));
  EXPECT_EQ(ls.sizes(), (std::vector<int64_t>{kB, kA}));
  EXPECT_GE(ls.min().item<double>(), -5.0);
  EXPECT_THROW(gm::SquashedGaussianActor(gm::SquashedGaussianActorOptions(kS).log_std_min(3)),
               gin::Error);
}

TEST(SquashedGaussianActor, GradientsAndClone) {
  for (bool dependent : {false, true}) {
    gm::SquashedGaussianActor actor(
        gm::SquashedGaussianActorOptions(kS).hidden(16).state_dependent_std(dependent));
    const auto out = actor->forward(torch::randn({kB, kS}), false, generator(1));
    // SAC's actor loss shape: alpha log pi - Q(a), with a stand-in Q.
    gm::testing::expect_gradients_everywhere(
        *actor, (0.2 * out.log_prob - (out.action * torch::randn({kB, kA})).sum(1)).mean());
    auto copy = std::dynamic_pointer_cast<gm::SquashedGaussianActorImpl>(actor->clone());
    gm::testing::expect_clone_equal_and_distinct(*actor, *copy);
  }
}

TEST(TwinQ, ShapesIndependenceGradientsClone) {
  torch::manual_seed(2);
  gm::TwinQ q(gm::CriticOptions(kS, kA).hidden(32));
  const torch::Tensor s = torch::randn({kB, kS}), a = torch::rand({kB, kA}) * 2 - 1;
  const gm::TwinQOutput out = q->forward(s, a);
  EXPECT_EQ(out.q1.sizes(), (std::vector<int64_t>{kB}));
  EXPECT_EQ(out.q2.sizes(), (std::vector<int64_t>{kB}));
  EXPECT_GT(max_abs(out.q1, out.q2), 1e-6);  // independently initialised
  gm::testing::expect_gradients_everywhere(*q,
                                           (out.q1 - 1).pow(2).mean() + (out.q2 + 1).pow(2).mean());
  auto copy = std::dynamic_pointer_cast<gm::TwinQImpl>(q->clone());
  gm::testing::expect_clone_equal_and_distinct(*q, *copy);
  EXPECT_THROW(q->forward(s, torch::zeros({kB, kA + 1})), gin::Error);
}

TEST(GaussianCostCritic, VarianceIsPositive) {
  torch::manual_seed(3);
  gm::GaussianCostCritic c(gm::CriticOptions(kS, kA).hidden(32));
  const torch::Tensor s = torch::randn({kB, kS}) * 10, a = torch::rand({kB, kA}) * 2 - 1;
  const gm::CostCriticOutput out = c->forward(s, a);
  EXPECT_EQ(out.mean.sizes(), (std::vector<int64_t>{kB}));
  EXPECT_EQ(out.variance.sizes(), (std::vector<int64_t>{kB}));
  EXPECT_GT(out.variance.min().item<double>(), 0.0);
  {
    // Drive the variance head's pre-activation far negative: softplus underflows to 0 in
    // float, the floor keeps the variance positive.
    torch::NoGradGuard g;
    auto last = c->variance_net[4]->as<torch::nn::Linear>();
    last->bias.fill_(-500.0);
    const auto low = c->forward(s, a);
    EXPECT_GT(low.variance.min().item<double>(), 0.0);
    EXPECT_NEAR(low.variance.max().item<double>(), c->options.variance_floor(), 1e-9);
    last->bias.fill_(0.0);
  }
  const auto again = c->forward(s, a);
  gm::testing::expect_gradients_everywhere(*c, again.mean.pow(2).mean() + again.variance.mean());
  auto copy = std::dynamic_pointer_cast<gm::GaussianCostCriticImpl>(c->clone());
  gm::testing::expect_clone_equal_and_distinct(*c, *copy);
}
