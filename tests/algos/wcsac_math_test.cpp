#include <gtest/gtest.h>

#include <cmath>

#include "algos/wcsac_math.h"
#include "gin/error.h"
#include "modules/actor_critic.h"

namespace {

using gin::algos::cvar_multiplier;

TEST(WcsacMath, NormalQuantileKnownValues) {
  EXPECT_NEAR(gin::algos::normal_quantile(0.5), 0.0, 1e-12);
  EXPECT_NEAR(gin::algos::normal_quantile(0.1), -1.2815515655446004, 1e-10);
  EXPECT_NEAR(gin::algos::normal_quantile(0.975), 1.959963984540054, 1e-10);
}

TEST(WcsacMath, CvarMultiplierAtReferenceRiskLevels) {
  // phi(Phi^-1(0.1)) / 0.1 = 0.17549833193248685 / 0.1; phi(0) / 0.5 = 0.3989422804 / 0.5.
  EXPECT_NEAR(cvar_multiplier(0.1), 1.7549833193248685, 1e-9);
  EXPECT_NEAR(cvar_multiplier(0.5), 0.7978845608028654, 1e-9);
  EXPECT_THROW(cvar_multiplier(0.0), gin::Error);
  EXPECT_THROW(cvar_multiplier(1.0), gin::Error);
}

TEST(WcsacMath, CvarAddsScaledStd) {
  const auto qc = torch::tensor({1.0f, 0.0f});
  const auto vc = torch::tensor({4.0f, 1.0f});
  const auto c = gin::algos::cvar(qc, vc, 0.5);
  EXPECT_NEAR(c[0].item<float>(), 1.0 + 0.7978845608 * 2.0, 1e-5);
  EXPECT_NEAR(c[1].item<float>(), 0.7978845608, 1e-5);
}

TEST(WcsacMath, CvarAtAlphaTenPercentIsNotTheMeanNorTheVariance) {
  // Qc 1, Vc 9: CVaR_0.1 = 1 + 1.75498 * 3 = 6.2650; the mean would be 1, the variance form 16.8.
  const auto c = gin::algos::cvar(torch::tensor({1.0f}), torch::tensor({9.0f}), 0.1);
  EXPECT_NEAR(c[0].item<float>(), 1.0 + 1.7549833193 * 3.0, 1e-5);
}

TEST(WcsacMath, SoftQTargetBootstrapsTruncationsButNotTerminals) {
  // r 1, gamma 0.9, min(Q1', Q2') = min(4, 3) = 3, beta 0.5, log pi' -2:
  //   running or truncated: 1 + 0.9 * (3 + 1) = 4.6;  terminated: 1.
  const auto r = torch::tensor({1.0f, 1.0f});
  const auto terminated = torch::tensor({0.0f, 1.0f});
  const auto t = gin::algos::soft_q_target(r, terminated, 0.9, torch::tensor({4.0f, 4.0f}),
                                           torch::tensor({3.0f, 3.0f}),
                                           torch::tensor({-2.0f, -2.0f}), torch::tensor(0.5f));
  EXPECT_NEAR(t[0].item<float>(), 4.6, 1e-6);
  EXPECT_NEAR(t[1].item<float>(), 1.0, 1e-6);
  // The smaller of the twins is used whichever it is.
  const auto swapped = gin::algos::soft_q_target(
      r, terminated, 0.9, torch::tensor({3.0f, 3.0f}), torch::tensor({4.0f, 4.0f}),
      torch::tensor({-2.0f, -2.0f}), torch::tensor(0.5f));
  EXPECT_NEAR(swapped[0].item<float>(), 4.6, 1e-6);
}

TEST(WcsacMath, DampIsNegativeWhileTheConstraintIsViolated) {
  // damp = scale * mean(d - CVaR): d 0.5, CVaR {1.5, 2.5} -> 10 * (0.5 - 2) = -15.
  EXPECT_NEAR(gin::algos::damp_term(10.0, 0.5, torch::tensor({1.5f, 2.5f})), -15.0, 1e-5);
  // Slack: CVaR {0, 0.2} under d 0.5 -> 10 * 0.4 = +4.
  EXPECT_NEAR(gin::algos::damp_term(10.0, 0.5, torch::tensor({0.0f, 0.2f})), 4.0, 1e-5);
  EXPECT_EQ(gin::algos::damp_term(0.0, 0.5, torch::tensor({3.0f})), 0.0);
}

TEST(WcsacMath, ActorCostLossWeightsCvarByKappaMinusDamp) {
  // kappa 0.7, damp -15 (violated): weight 15.7 on the mean CVaR; gradient 15.7 / B per entry.
  auto cv = torch::tensor({1.0f, 3.0f}, torch::requires_grad());
  const auto loss = gin::algos::actor_cost_loss(0.7, -15.0, cv);
  EXPECT_NEAR(loss.item<float>(), 15.7 * 2.0, 1e-4);
  loss.backward();
  EXPECT_NEAR(cv.grad()[0].item<float>(), 15.7 / 2.0, 1e-5);
}

TEST(WcsacMath, ActorCvarWeightIsClampedAtZero) {
  EXPECT_NEAR(gin::algos::actor_cvar_weight(0.7, -15.0), 15.7, 1e-12);
  EXPECT_NEAR(gin::algos::actor_cvar_weight(0.7, 0.2), 0.5, 1e-12);
  // With slack (damp +4 > kappa 0.7) kappa - damp is -3.3: the weight is 0, not negative, so the
  // actor is never paid to seek cost.
  EXPECT_EQ(gin::algos::actor_cvar_weight(0.7, 4.0), 0.0);
  auto cv = torch::tensor({1.0f, 3.0f}, torch::requires_grad());
  const auto loss = gin::algos::actor_cost_loss(0.7, 4.0, cv);
  EXPECT_EQ(loss.item<float>(), 0.0f);
  loss.backward();
  EXPECT_EQ(cv.grad()[0].item<float>(), 0.0f);
}

TEST(WcsacMath, PidMultiplierHandComputed) {
  // Limit 10, kp 0.1, ki 0.01, kd 0.5, starting from I 0, J_prev 0:
  //   J 14: e 4, D max(0, 14 - 0) 14, I 4, lambda 0.4 + 0.04 + 7 = 7.44
  //   J 12: e 2, D max(0, 12 - 14) 0, I 6, lambda 0.2 + 0.06 = 0.26
  //   J 0: e -10, D 0, I max(0, 6 - 10) 0, lambda max(0, -1 + 0 + 0) = 0
  //   J 13: e 3, D 13, I 3, lambda 0.3 + 0.03 + 6.5 = 6.83
  const gin::algos::PidGains gains{0.1, 0.01, 0.5};
  gin::algos::PidState s;
  s = gin::algos::pid_multiplier_step(s, 14.0, 10.0, gains);
  EXPECT_NEAR(s.integral, 4.0, 1e-12);
  EXPECT_NEAR(s.multiplier, 7.44, 1e-12);
  EXPECT_EQ(s.previous_cost, 14.0);
  s = gin::algos::pid_multiplier_step(s, 12.0, 10.0, gains);
  EXPECT_NEAR(s.integral, 6.0, 1e-12);
  EXPECT_NEAR(s.multiplier, 0.26, 1e-12);
  s = gin::algos::pid_multiplier_step(s, 0.0, 10.0, gains);
  EXPECT_EQ(s.integral, 0.0);
  EXPECT_EQ(s.multiplier, 0.0);
  s = gin::algos::pid_multiplier_step(s, 13.0, 10.0, gains);
  EXPECT_NEAR(s.integral, 3.0, 1e-12);
  EXPECT_NEAR(s.multiplier, 6.83, 1e-12);
}

TEST(WcsacMath, CostMeanTargetMasksDone) {
  const auto t = gin::algos::cost_mean_target(
      torch::tensor({1.0f, 1.0f}), torch::tensor({2.0f, 2.0f}), torch::tensor({0.0f, 1.0f}), 0.9);
  EXPECT_NEAR(t[0].item<float>(), 1.0 + 0.9 * 2.0, 1e-6);
  EXPECT_NEAR(t[1].item<float>(), 1.0, 1e-6);
}

TEST(WcsacMath, VarianceTargetHandComputedWithDoneMask) {
  // c 1, Qc 0.5, Qc' 2, Vc' 3, gamma 0.9:
  //   alive: 1 + 2*0.9*1*2 + 0.81*3 + 0.81*4 - 0.25 = 10.02;  done: 1 - 0.25 = 0.75.
  const auto c = torch::tensor({1.0f, 1.0f});
  const auto qc = torch::tensor({0.5f, 0.5f});
  const auto qn = torch::tensor({2.0f, 2.0f});
  const auto vn = torch::tensor({3.0f, 3.0f});
  const auto done = torch::tensor({0.0f, 1.0f});
  const auto vt = gin::algos::cost_variance_target(c, qc, qn, vn, done, 0.9);
  EXPECT_NEAR(vt[0].item<float>(), 10.02, 1e-5);
  EXPECT_NEAR(vt[1].item<float>(), 0.75, 1e-6);
  // Clipped from below: c 0, Qc 2, done -> 0 - 4 < 0 -> 1e-8.
  const auto low =
      gin::algos::cost_variance_target(torch::zeros({1}), torch::full({1}, 2.0f), torch::zeros({1}),
                                       torch::zeros({1}), torch::ones({1}), 0.99);
  EXPECT_NEAR(low[0].item<float>(), 1e-8, 1e-12);
}

TEST(WcsacMath, SecondMomentTargetHandComputedWithDoneMask) {
  // c 1, Qc' 2, S' 5, gamma 0.9: alive 1 + 0.9 (2*1*2 + 0.9*5) = 1 + 0.9 * 8.5 = 8.65; done 1.
  const auto t = gin::algos::cost_second_moment_target(
      torch::tensor({1.0f, 1.0f}), torch::tensor({2.0f, 2.0f}), torch::tensor({5.0f, 5.0f}),
      torch::tensor({0.0f, 1.0f}), 0.9);
  EXPECT_NEAR(t[0].item<float>(), 8.65, 1e-5);
  EXPECT_NEAR(t[1].item<float>(), 1.0, 1e-6);
  // No clipping: c 0 and Qc' 0 give gamma^2 S' (0.81 * 5 = 4.05).
  const auto quiet = gin::algos::cost_second_moment_target(
      torch::zeros({1}), torch::zeros({1}), torch::full({1}, 5.0f), torch::zeros({1}), 0.9);
  EXPECT_NEAR(quiet[0].item<float>(), 4.05, 1e-5);
}

TEST(WcsacMath, VarianceFromSecondMoment) {
  // A crash of cost 50 with probability 0.02: S 50, Qc 1 -> Vc 49 = 2500 * 0.02 * 0.98.
  auto s = torch::tensor({50.0f, 3.0f}, torch::requires_grad());
  auto qc = torch::tensor({1.0f, 2.0f}, torch::requires_grad());
  const auto vc = gin::algos::variance_from_second_moment(s, qc);
  EXPECT_NEAR(vc[0].item<float>(), 49.0, 1e-5);
  EXPECT_NEAR(vc[1].item<float>(), 1e-8, 1e-12);  // 3 - 4 < 0: the floor
  vc.sum().backward();
  // d Vc / d S = 1 and d Vc / d Qc = -2 Qc above the floor; no gradient at the floor.
  EXPECT_EQ(s.grad()[0].item<float>(), 1.0f);
  EXPECT_NEAR(qc.grad()[0].item<float>(), -2.0, 1e-6);
  EXPECT_EQ(s.grad()[1].item<float>(), 0.0f);
}

TEST(WcsacMath, W2VarianceLoss) {
  // 0.5 * mean(1 + 4 - 2*2, 4 + 4 - 2*4) = 0.5 * mean(1, 0) = 0.25
  const auto loss =
      gin::algos::w2_variance_loss(torch::tensor({1.0f, 4.0f}), torch::tensor({4.0f, 4.0f}));
  EXPECT_NEAR(loss.item<float>(), 0.25, 1e-6);
  // Zero when equal; gradient w.r.t. vc is 0.5 (1 - sqrt(vt / vc)) / B.
  auto vc = torch::tensor({1.0f}, torch::requires_grad());
  gin::algos::w2_variance_loss(vc, torch::tensor({4.0f})).backward();
  EXPECT_NEAR(vc.grad()[0].item<float>(), 0.5 * (1.0 - 2.0), 1e-6);
}

TEST(WcsacMath, KappaGradientSignAboveAndBelowLimit) {
  // kappa = softplus(raw), raw 0: d loss / d raw = sigmoid(0) * (d - CVaR).
  for (const auto& [cvar_value, expected] :
       {std::pair{0.5, 0.5 * (0.1 - 0.5)}, std::pair{0.0, 0.5 * (0.1 - 0.0)}}) {
    auto raw = torch::zeros({}, torch::requires_grad());
    const auto kappa = torch::nn::functional::softplus(raw);
    gin::algos::kappa_loss(kappa, 0.1, torch::full({3}, static_cast<float>(cvar_value))).backward();
    EXPECT_NEAR(raw.grad().item<float>(), expected, 1e-6);
  }
  // CVaR above d -> negative gradient -> gradient descent raises kappa; below d -> lowers it.
}

TEST(WcsacMath, KappaLossDoesNotReachTheCritic) {
  auto cv = torch::full({2}, 0.7f, torch::requires_grad());
  auto raw = torch::zeros({}, torch::requires_grad());
  gin::algos::kappa_loss(torch::nn::functional::softplus(raw), 0.1, cv).backward();
  EXPECT_FALSE(cv.grad().defined());
}

TEST(WcsacMath, PerStepLimitFromEpisodeLimit) {
  // 10 * (1 - 0.99^100) / (0.01 * 100) = 10 * 0.633967659 = 6.33967659
  EXPECT_NEAR(gin::algos::per_step_cost_limit(10.0, 0.99, 100), 6.3396765872, 1e-8);
  EXPECT_NEAR(gin::algos::per_step_cost_limit(5.0, 1.0, 50), 0.1, 1e-12);
}

TEST(WcsacMath, LinearLearningRate) {
  EXPECT_DOUBLE_EQ(gin::algos::linear_lr(0, 3e-4, 1e-4, 500000), 3e-4);
  EXPECT_NEAR(gin::algos::linear_lr(250000, 3e-4, 1e-4, 500000), 2e-4, 1e-15);
  EXPECT_DOUBLE_EQ(gin::algos::linear_lr(900000, 3e-4, 1e-4, 500000), 1e-4);
  EXPECT_DOUBLE_EQ(gin::algos::linear_lr(900000, 3e-4, 1e-4, 0), 3e-4);
}

TEST(WcsacMath, PolyakUpdate) {
  torch::nn::Linear source(2, 1);
  auto target = std::dynamic_pointer_cast<torch::nn::LinearImpl>(source->clone());
  {
    torch::NoGradGuard g;
    source->weight.fill_(1.0);
    source->bias.fill_(1.0);
    target->weight.fill_(0.0);
    target->bias.fill_(0.0);
  }
  gin::algos::polyak_update(*target, *source, 0.1);
  EXPECT_NEAR(target->weight[0][0].item<float>(), 0.1, 1e-7);
  gin::algos::polyak_update(*target, *source, 0.1);
  EXPECT_NEAR(target->weight[0][1].item<float>(), 0.19, 1e-7);
  EXPECT_NEAR(target->bias[0].item<float>(), 0.19, 1e-7);
  EXPECT_NEAR(source->weight[0][0].item<float>(), 1.0, 1e-7);  // the source is untouched
}

TEST(WcsacMath, SquashedLogProbMatchesDirectFormula) {
  // u 0.5, mean 0, log std 0: log N(0.5; 0, 1) - log(1 - tanh(0.5)^2), per dimension.
  const double direct =
      -0.5 * std::log(2 * M_PI) - 0.125 - std::log(1.0 - std::pow(std::tanh(0.5), 2));
  const auto lp = gin::modules::squashed_gaussian_log_prob(torch::full({1, 2}, 0.5f),
                                                           torch::zeros({1, 2}), torch::zeros({2}));
  EXPECT_NEAR(lp[0].item<float>(), 2.0 * direct, 1e-5);  // = 2 * -0.80366...
  // Far in the tail the stable form stays finite where log(1 - tanh^2) underflows.
  const auto tail = gin::modules::squashed_gaussian_log_prob(
      torch::full({1, 1}, 20.0f), torch::zeros({1, 1}), torch::zeros({1}));
  EXPECT_TRUE(std::isfinite(tail[0].item<float>()));
}

}  // namespace
