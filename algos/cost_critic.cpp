#include "algos/cost_critic.h"

#include <cmath>
#include <utility>

#include <torch/torch.h>

#include "algos/checkpoint_io.h"
#include "algos/module_util.h"
#include "algos/wcsac_math.h"
#include "gin/error.h"

namespace gin::algos {

namespace F = torch::nn::functional;

CostCritic::CostCritic(AgentNetworks networks, const AlgoOptions& algo, double cost_limit,
                       double episode_steps)
    : networks_(std::move(networks)),
      algo_(algo),
      cost_limit_(cost_limit),
      episode_cost_limit_(algo.episode_cost_limit > 0.0 ? algo.episode_cost_limit
                                                        : cost_limit * episode_steps) {
  cvar_multiplier(algo.cvar_alpha);  // checks alpha in (0, 1) at construction
  GIN_CHECK(networks_->cost, "CostCritic: the networks were built without a cost critic");
  kappa_optimizer_ = std::make_unique<torch::optim::Adam>(
      std::vector<torch::Tensor>{networks_->kappa_raw}, torch::optim::AdamOptions(algo.kappa_lr));
}

std::vector<torch::Tensor> CostCritic::parameters() const { return networks_->cost->parameters(); }

std::pair<torch::Tensor, torch::Tensor> CostCritic::targets(const torch::Tensor& current_mean,
                                                            const torch::Tensor& next_state,
                                                            const torch::Tensor& next_action,
                                                            const replay::SampledBatch& batch) {
  torch::NoGradGuard no_grad;
  const double gamma = algo_.gamma;
  const auto target = networks_->cost_target->forward(next_state, next_action);
  const torch::Tensor mean = cost_mean_target(batch.cost, target.mean, batch.terminated, gamma);
  if (algo_.cost_variance == CostVarianceKind::second_moment)
    return {mean, cost_second_moment_target(batch.cost, target.mean, target.variance,
                                            batch.terminated, gamma)};
  return {mean, cost_variance_target(batch.cost, current_mean.detach(), target.mean,
                                     target.variance, batch.terminated, gamma)};
}

torch::Tensor CostCritic::variance(const modules::CostCriticOutput& output) const {
  if (algo_.cost_variance == CostVarianceKind::second_moment)
    return variance_from_second_moment(output.variance, output.mean);
  return output.variance;
}

torch::Tensor CostCritic::loss(const torch::Tensor& s, const torch::Tensor& next_state,
                               const torch::Tensor& next_action, const replay::SampledBatch& batch,
                               UpdateStats& stats) {
  const auto current = networks_->cost->forward(s, batch.action);
  const auto [mean_target, second_target] = targets(current.mean, next_state, next_action, batch);
  const torch::Tensor mean_loss = F::mse_loss(current.mean, mean_target);
  const torch::Tensor second_loss = algo_.cost_variance == CostVarianceKind::second_moment
                                        ? F::mse_loss(current.variance, second_target)
                                        : w2_variance_loss(current.variance, second_target);
  const torch::Tensor vc = variance(current).detach();
  cvar_buffer_ = cvar(current.mean.detach(), vc, algo_.cvar_alpha);
  stats.has_cost = true;
  stats.cost_mean_loss = mean_loss.item<double>();
  stats.cost_variance_loss = second_loss.item<double>();
  stats.qc_mean = current.mean.mean().item<double>();
  stats.vc_mean = vc.mean().item<double>();
  stats.cvar_mean = cvar_buffer_.mean().item<double>();
  return mean_loss + second_loss;
}

torch::Tensor CostCritic::cvar_of(const torch::Tensor& s, const torch::Tensor& action) {
  const auto c = networks_->cost->forward(s, action);
  return cvar(c.mean, variance(c), algo_.cvar_alpha);
}

void CostCritic::step_multiplier(const torch::Tensor& cvar_policy, UpdateStats& stats) {
  if (algo_.multiplier == MultiplierKind::pid) {
    stats.kappa = pid_.multiplier;
    stats.damp = 0.0;
    stats.cvar_weight = pid_.multiplier;
    return;
  }
  // Safety weight against the limit on CVaR (detached) of the replay's or the policy's actions.
  const torch::Tensor driving =
      algo_.kappa_cvar == KappaCvarKind::policy ? cvar_policy.detach() : cvar_buffer_;
  const torch::Tensor loss = kappa_loss(F::softplus(networks_->kappa_raw), cost_limit_, driving);
  kappa_optimizer_->zero_grad();
  loss.backward();
  kappa_optimizer_->step();
  stats.kappa_loss = loss.item<double>();
  stats.kappa = F::softplus(networks_->kappa_raw).item<double>();
  stats.damp = damp_term(algo_.damp_scale, cost_limit_, driving);
  stats.cvar_weight = actor_cvar_weight(stats.kappa, stats.damp);
}

torch::Tensor CostCritic::actor_term(const torch::Tensor& cvar_policy,
                                     const UpdateStats& stats) const {
  if (algo_.multiplier == MultiplierKind::pid)
    return actor_cost_loss(stats.cvar_weight, 0.0, cvar_policy);
  return actor_cost_loss(stats.kappa, stats.damp, cvar_policy);
}

void CostCritic::observe_cost(int env, double cost, bool episode_end) {
  GIN_CHECK_GE(env, 0);
  if (static_cast<std::size_t>(env) >= episode_costs_.size())
    episode_costs_.resize(static_cast<std::size_t>(env) + 1, 0.0);
  double& sum = episode_costs_[static_cast<std::size_t>(env)];
  sum += cost;
  const PidGains gains{algo_.pid_kp, algo_.pid_ki, algo_.pid_kd};
  const bool pid = algo_.multiplier == MultiplierKind::pid;
  if (episode_end) {
    if (pid && algo_.pid_every_steps == 0)
      pid_ = pid_multiplier_step(pid_, sum, episode_cost_limit_, gains);
    window_cost_ += sum;
    ++window_episodes_;
    sum = 0.0;
  }
  if (!pid || algo_.pid_every_steps == 0 || ++window_steps_ < algo_.pid_every_steps) return;
  if (window_episodes_ > 0)
    pid_ = pid_multiplier_step(pid_, window_cost_ / static_cast<double>(window_episodes_),
                               episode_cost_limit_, gains);
  window_steps_ = 0;
  window_cost_ = 0.0;
  window_episodes_ = 0;
}

void CostCritic::update_target(double tau) { polyak_update(*networks_->cost_target, *networks_->cost, tau); }

void CostCritic::save(torch::serialize::OutputArchive& archive) const {
  write_optimizer(archive, "kappa_optimizer", *kappa_optimizer_);
  if (algo_.multiplier == MultiplierKind::pid) {
    write_scalar(archive, "pid_integral", pid_.integral);
    write_scalar(archive, "pid_previous_cost", pid_.previous_cost);
    write_scalar(archive, "pid_multiplier", pid_.multiplier);
    if (algo_.pid_every_steps > 0) {
      write_scalar(archive, "pid_window_steps", static_cast<double>(window_steps_));
      write_scalar(archive, "pid_window_cost", window_cost_);
      write_scalar(archive, "pid_window_episodes", static_cast<double>(window_episodes_));
    }
  }
}

void CostCritic::load(torch::serialize::InputArchive& archive) {
  read_optimizer(archive, "kappa_optimizer", *kappa_optimizer_);
  // The rate is this configuration's (older checkpoints saved the networks' decaying rate).
  set_learning_rate(*kappa_optimizer_, algo_.kappa_lr);
  if (algo_.multiplier == MultiplierKind::pid) {
    pid_.integral = read_scalar(archive, "pid_integral");
    pid_.previous_cost = read_scalar(archive, "pid_previous_cost");
    pid_.multiplier = read_scalar(archive, "pid_multiplier");
    if (algo_.pid_every_steps > 0) {
      window_steps_ = std::lround(read_scalar(archive, "pid_window_steps"));
      window_cost_ = read_scalar(archive, "pid_window_cost");
      window_episodes_ = std::lround(read_scalar(archive, "pid_window_episodes"));
    }
  }
  episode_costs_.clear();
}

}  // namespace gin::algos
