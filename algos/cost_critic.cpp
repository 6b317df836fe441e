#include "algos/cost_critic.h"

#include <torch/torch.h>

#include "algos/checkpoint_io.h"
#include "algos/module_util.h"
#include "algos/wcsac_math.h"

namespace gin::algos {

namespace F = torch::nn::functional;

CostCritic::CostCritic(int64_t state_dim, const ModelOptions& model, const AlgoOptions& algo,
                       double cost_limit)
    : algo_(algo), cost_limit_(cost_limit) {
  cvar_multiplier(algo.cvar_alpha);  // checks alpha in (0, 1) at construction
  cost = modules::GaussianCostCritic(
      modules::CriticOptions(state_dim, replay::kActionCount).hidden(model.critic_hidden));
  cost_target = clone_frozen(cost);
  kappa_raw = torch::zeros({}, torch::kFloat32).requires_grad_(true);
  kappa_optimizer_ = std::make_unique<torch::optim::Adam>(std::vector<torch::Tensor>{kappa_raw},
                                                          torch::optim::AdamOptions(algo.lr));
}

std::vector<torch::Tensor> CostCritic::parameters() const { return cost->parameters(); }

std::pair<torch::Tensor, torch::Tensor> CostCritic::targets(const torch::Tensor& current_mean,
                                                            const torch::Tensor& next_state,
                                                            const torch::Tensor& next_action,
                                                            const replay::SampledBatch& batch) {
  torch::NoGradGuard no_grad;
  const double gamma = algo_.gamma;
  const auto target = cost_target->forward(next_state, next_action);
  return {cost_mean_target(batch.cost, target.mean, batch.terminated, gamma),
          cost_variance_target(batch.cost, current_mean.detach(), target.mean, target.variance,
                               batch.terminated, gamma)};
}

torch::Tensor CostCritic::loss(const torch::Tensor& s, const torch::Tensor& next_state,
                               const torch::Tensor& next_action, const replay::SampledBatch& batch,
                               UpdateStats& stats) {
  const auto current = cost->forward(s, batch.action);
  const auto [mean_target, variance_target] = targets(current.mean, next_state, next_action, batch);
  const torch::Tensor mean_loss = F::mse_loss(current.mean, mean_target);
  const torch::Tensor variance_loss = w2_variance_loss(current.variance, variance_target);
  cvar_buffer_ = cvar(current.mean, current.variance, algo_.cvar_alpha).detach();
  stats.has_cost = true;
  stats.cost_mean_loss = mean_loss.item<double>();
  stats.cost_variance_loss = variance_loss.item<double>();
  stats.qc_mean = current.mean.mean().item<double>();
  stats.vc_mean = current.variance.mean().item<double>();
  stats.cvar_mean = cvar_buffer_.mean().item<double>();
  return mean_loss + variance_loss;
}

void CostCritic::step_kappa(UpdateStats& stats) {
  // Safety weight against the limit, on CVaR(s, a_buffer) (detached).
  const torch::Tensor loss = kappa_loss(F::softplus(kappa_raw), cost_limit_, cvar_buffer_);
  kappa_optimizer_->zero_grad();
  loss.backward();
  kappa_optimizer_->step();
  stats.kappa_loss = loss.item<double>();
  stats.kappa = F::softplus(kappa_raw).item<double>();
  stats.damp = damp_term(algo_.damp_scale, cost_limit_, cvar_buffer_);
}

torch::Tensor CostCritic::actor_term(const torch::Tensor& s, const torch::Tensor& action,
                                     const UpdateStats& stats) {
  const auto c = cost->forward(s, action);
  const double kappa = F::softplus(kappa_raw).item<double>();
  return actor_cost_loss(kappa, stats.damp, cvar(c.mean, c.variance, algo_.cvar_alpha));
}

void CostCritic::update_target(double tau) { polyak_update(*cost_target, *cost, tau); }

void CostCritic::set_learning_rate(double lr) { algos::set_learning_rate(*kappa_optimizer_, lr); }

void CostCritic::save(torch::serialize::OutputArchive& archive) const {
  write_module(archive, "cost", *cost);
  write_module(archive, "cost_target", *cost_target);
  archive.write("kappa_raw", kappa_raw.detach());
  write_optimizer(archive, "kappa_optimizer", *kappa_optimizer_);
}

void CostCritic::load(torch::serialize::InputArchive& archive) {
  load_module_checked(archive, "cost", *cost);
  load_module_checked(archive, "cost_target", *cost_target);
  read_into(archive, "kappa_raw", kappa_raw);
  read_optimizer(archive, "kappa_optimizer", *kappa_optimizer_);
}

}  // namespace gin::algos
