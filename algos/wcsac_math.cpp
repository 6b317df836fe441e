#include "algos/wcsac_math.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gin/error.h"

namespace gin::algos {
namespace {
constexpr double kInvSqrt2Pi = 0.39894228040143267794;
constexpr double kVarianceMin = 1e-8;
constexpr double kVarianceMax = 1e8;

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }
double normal_pdf(double x) { return kInvSqrt2Pi * std::exp(-0.5 * x * x); }
}  // namespace

double normal_quantile(double p) {
  GIN_CHECK(p > 0.0 && p < 1.0, "normal_quantile needs p in (0, 1), got " << p);
  // Bisection to a bracket, then Newton on Phi(x) - p (Phi is monotone, phi > 0).
  double lo = -40.0, hi = 40.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (normal_cdf(mid) < p ? lo : hi) = mid;
  }
  double x = 0.5 * (lo + hi);
  for (int i = 0; i < 5; ++i) {
    const double pdf = normal_pdf(x);
    if (pdf <= 0.0) break;
    x -= (normal_cdf(x) - p) / pdf;
  }
  return x;
}

double cvar_multiplier(double alpha) {
  GIN_CHECK(alpha > 0.0 && alpha < 1.0, "CVaR risk level alpha must be in (0, 1), got " << alpha);
  return normal_pdf(normal_quantile(alpha)) / alpha;
}

torch::Tensor cvar(const torch::Tensor& qc, const torch::Tensor& vc, double alpha) {
  return qc + cvar_multiplier(alpha) * torch::sqrt(vc);
}

torch::Tensor soft_q_target(const torch::Tensor& reward, const torch::Tensor& terminated,
                            double gamma, const torch::Tensor& q1_next,
                            const torch::Tensor& q2_next, const torch::Tensor& log_prob_next,
                            const torch::Tensor& beta) {
  return reward +
         gamma * (1.0 - terminated) * (torch::min(q1_next, q2_next) - beta * log_prob_next);
}

torch::Tensor cost_mean_target(const torch::Tensor& cost, const torch::Tensor& qc_next,
                               const torch::Tensor& done, double gamma) {
  return cost + gamma * (1.0 - done) * qc_next;
}

torch::Tensor cost_variance_target(const torch::Tensor& cost, const torch::Tensor& qc,
                                   const torch::Tensor& qc_next, const torch::Tensor& vc_next,
                                   const torch::Tensor& done, double gamma) {
  const torch::Tensor alive = 1.0 - done;
  const torch::Tensor bootstrap =
      2.0 * gamma * cost * qc_next + gamma * gamma * vc_next + gamma * gamma * qc_next * qc_next;
  return (cost * cost + alive * bootstrap - qc * qc).clamp(kVarianceMin, kVarianceMax);
}

torch::Tensor cost_second_moment_target(const torch::Tensor& cost, const torch::Tensor& qc_next,
                                        const torch::Tensor& s_next, const torch::Tensor& done,
                                        double gamma) {
  return cost * cost + gamma * (1.0 - done) * (2.0 * cost * qc_next + gamma * s_next);
}

torch::Tensor variance_from_second_moment(const torch::Tensor& s, const torch::Tensor& qc) {
  return (s - qc * qc).clamp_min(kVarianceMin);
}

torch::Tensor w2_variance_loss(const torch::Tensor& vc, const torch::Tensor& vt) {
  return 0.5 * (vc + vt - 2.0 * torch::sqrt(vc * vt)).mean();
}

torch::Tensor kappa_loss(const torch::Tensor& kappa, double cost_limit, const torch::Tensor& cvar) {
  return (kappa * (cost_limit - cvar.detach())).mean();
}

double damp_term(double damp_scale, double cost_limit, const torch::Tensor& cvar_buffer) {
  return damp_scale * (cost_limit - cvar_buffer.detach()).mean().item<double>();
}

double actor_cvar_weight(double kappa, double damp) { return std::max(0.0, kappa - damp); }

torch::Tensor actor_cost_loss(double kappa, double damp, const torch::Tensor& cvar_policy) {
  return (actor_cvar_weight(kappa, damp) * cvar_policy).mean();
}

PidState pid_multiplier_step(const PidState& state, double episode_cost, double episode_limit,
                             const PidGains& gains) {
  const double error = episode_cost - episode_limit;
  const double derivative = std::max(0.0, episode_cost - state.previous_cost);
  PidState next;
  next.integral = std::max(0.0, state.integral + error);
  next.previous_cost = episode_cost;
  next.multiplier =
      std::max(0.0, gains.kp * error + gains.ki * next.integral + gains.kd * derivative);
  return next;
}

double per_step_cost_limit(double episode_limit, double gamma, long horizon) {
  GIN_CHECK_GT(horizon, 0);
  GIN_CHECK(gamma > 0.0 && gamma <= 1.0, "gamma must be in (0, 1], got " << gamma);
  if (gamma == 1.0) return episode_limit / static_cast<double>(horizon);
  return episode_limit * (1.0 - std::pow(gamma, static_cast<double>(horizon))) /
         ((1.0 - gamma) * static_cast<double>(horizon));
}

void polyak_update(torch::nn::Module& target, const torch::nn::Module& source, double tau) {
  torch::NoGradGuard no_grad;
  const auto target_params = target.parameters();
  const auto source_params = source.parameters();
  GIN_CHECK_EQ(target_params.size(), source_params.size());
  for (std::size_t i = 0; i < target_params.size(); ++i) {
    auto t = target_params[i];
    t.mul_(1.0 - tau).add_(source_params[i], tau);
  }
  const auto target_buffers = target.buffers();
  const auto source_buffers = source.buffers();
  GIN_CHECK_EQ(target_buffers.size(), source_buffers.size());
  for (std::size_t i = 0; i < target_buffers.size(); ++i) {
    auto t = target_buffers[i];
    t.copy_(source_buffers[i]);
  }
}

double clip_gradients(const std::vector<torch::Tensor>& parameters, double max_norm) {
  std::vector<torch::Tensor> with_grad;
  for (const auto& p : parameters)
    if (p.grad().defined()) with_grad.push_back(p);
  if (with_grad.empty()) return 0.0;
  const double limit = max_norm > 0.0 ? max_norm : std::numeric_limits<double>::infinity();
  return torch::nn::utils::clip_grad_norm_(with_grad, limit);
}

double linear_lr(long step, double lr0, double lr1, long decay_steps) {
  if (decay_steps <= 0 || step <= 0) return lr0;
  if (step >= decay_steps) return lr1;
  const double f = static_cast<double>(step) / static_cast<double>(decay_steps);
  return lr0 + (lr1 - lr0) * f;
}

}  // namespace gin::algos
