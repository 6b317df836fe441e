#pragma once
/// The optional cost component of the WCSAC algorithm (algos/wcsac.h): the Gaussian cost
/// critic (Qc, Vc) and its polyak target, CVaR at risk level alpha, the safety weight
/// kappa = softplus(raw) learned against the per-step limit d, and the damp term (the maths in
/// algos/wcsac_math.h). Without it the algorithm optimises the SAC objective.
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include <torch/optim/adam.h>
#include <torch/serialize/archive.h>
#include <torch/types.h>

#include "algos/agent.h"
#include "gin/options/algo.h"
#include "gin/options/model.h"
#include "modules/actor_critic.h"

namespace gin::algos {

class CostCritic {
 public:
  /// Builds Qc/Vc for states of `state_dim` from the global torch generator (the caller seeds
  /// it); `cost_limit` is d. Throws for alpha outside (0, 1).
  CostCritic(int64_t state_dim, const ModelOptions& model, const AlgoOptions& algo,
             double cost_limit);

  /// The mean and variance targets given the current critic's Qc(s, a) (no gradient).
  std::pair<torch::Tensor, torch::Tensor> targets(const torch::Tensor& current_mean,
                                                  const torch::Tensor& next_state,
                                                  const torch::Tensor& next_action,
                                                  const replay::SampledBatch& batch);
  /// The critic loss term (mean MSE + W2 variance) of s, a of the batch; keeps CVaR(s, a) for
  /// the kappa step and fills the cost fields of `stats`.
  torch::Tensor loss(const torch::Tensor& s, const torch::Tensor& next_state,
                     const torch::Tensor& next_action, const replay::SampledBatch& batch,
                     UpdateStats& stats);
  /// After the critic step: kappa against the limit on the kept CVaR; the damp term.
  void step_kappa(UpdateStats& stats);
  /// kappa * ... term of the actor loss for the policy's actions (stats.damp from step_kappa).
  torch::Tensor actor_term(const torch::Tensor& s, const torch::Tensor& action,
                           const UpdateStats& stats);
  void update_target(double tau);
  void set_learning_rate(double lr);
  /// Trained by the critic optimiser (clipped and reported separately).
  std::vector<torch::Tensor> parameters() const;
  double cost_limit() const { return cost_limit_; }
  void save(torch::serialize::OutputArchive& archive) const;
  void load(torch::serialize::InputArchive& archive);

  modules::GaussianCostCritic cost{nullptr};
  modules::GaussianCostCritic cost_target{nullptr};
  torch::Tensor kappa_raw;  ///< kappa = softplus(kappa_raw)

 private:
  AlgoOptions algo_;
  double cost_limit_ = 0.0;
  torch::Tensor cvar_buffer_;  ///< CVaR(s, a_buffer) of the last critic step, detached [B]
  std::unique_ptr<torch::optim::Adam> kappa_optimizer_;
};

}  // namespace gin::algos
