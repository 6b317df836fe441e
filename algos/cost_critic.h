#pragma once
/// The optional cost component of the WCSAC algorithm (algos/wcsac.h): the Gaussian cost
/// critic (Qc and Vc, or Qc and the second moment S with algo.cost_variance second_moment) and
/// its polyak target, CVaR at risk level alpha, and the actor's weight on CVaR: max(0,
/// kappa - damp) with kappa = softplus(raw) learned against the per-step limit d (algo.multiplier
/// wcsac), or the PID Lagrangian on the episode cost (pid). The maths is in algos/wcsac_math.h.
/// Without it the algorithm optimises the SAC objective.
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include <torch/optim/adam.h>
#include <torch/serialize/archive.h>
#include <torch/types.h>

#include "algos/agent.h"
#include "algos/agent_networks.h"
#include "algos/wcsac_math.h"
#include "gin/options/algo.h"
#include "gin/options/model.h"
#include "modules/actor_critic.h"

namespace gin::algos {

class CostCritic {
 public:
  /// Trains the cost critic, its target and kappa of `networks` (built with a cost critic);
  /// `cost_limit` is d. Throws for alpha outside (0, 1). `episode_steps` is T, for the PID's
  /// episode limit when only d is given (L = d T).
  CostCritic(AgentNetworks networks, const AlgoOptions& algo, double cost_limit,
             double episode_steps);

  /// The mean target and the second head's target (the variance under w2, S under
  /// second_moment) given the current critic's Qc(s, a) (no gradient).
  std::pair<torch::Tensor, torch::Tensor> targets(const torch::Tensor& current_mean,
                                                  const torch::Tensor& next_state,
                                                  const torch::Tensor& next_action,
                                                  const replay::SampledBatch& batch);
  /// The variance Vc [B] of a critic output (the second head itself under w2,
  /// max(S - Qc^2, 1e-8) under second_moment).
  torch::Tensor variance(const modules::CostCriticOutput& output) const;
  /// The critic loss term (mean MSE + W2 variance, or + S squared error) of s, a of the batch;
  /// keeps CVaR(s, a) for the kappa step and fills the cost fields of `stats`.
  torch::Tensor loss(const torch::Tensor& s, const torch::Tensor& next_state,
                     const torch::Tensor& next_action, const replay::SampledBatch& batch,
                     UpdateStats& stats);
  /// CVaR(s, a) [B] under the current critic, with gradient to s and a.
  torch::Tensor cvar_of(const torch::Tensor& s, const torch::Tensor& action);
  /// After the critic step: kappa against d on CVaR of the replay's actions (kept by loss()) or
  /// of `cvar_policy` (algo.kappa_cvar policy; detached here), the damp term and the actor's
  /// weight on CVaR (PID: lambda of the last episode end). Fills kappa, damp, cvar_weight.
  void step_multiplier(const torch::Tensor& cvar_policy, UpdateStats& stats);
  /// The cost term of the actor loss: stats.cvar_weight * mean(cvar_policy).
  torch::Tensor actor_term(const torch::Tensor& cvar_policy, const UpdateStats& stats) const;
  /// Adds an environment step's cost to its environment's episode; at the episode's end
  /// (terminated or truncated) the PID multiplier steps on the episode cost (algo.multiplier
  /// pid), or with algo.pid_every_steps N once every N calls on the mean cost of the episodes
  /// ended since its last step. Episodes are summed per Transition::env.
  void observe_cost(int env, double cost, bool episode_end);
  void update_target(double tau);
  /// Trained by the critic optimiser (clipped and reported separately).
  std::vector<torch::Tensor> parameters() const;
  double cost_limit() const { return cost_limit_; }
  /// kappa's optimiser and the PID state (the networks save themselves).
  void save(torch::serialize::OutputArchive& archive) const;
  void load(torch::serialize::InputArchive& archive);

 private:
  AgentNetworks networks_;
  AlgoOptions algo_;
  double cost_limit_ = 0.0;
  double episode_cost_limit_ = 0.0;  ///< L of the PID multiplier
  torch::Tensor cvar_buffer_;        ///< CVaR(s, a_buffer) of the last critic step, detached [B]
  std::unique_ptr<torch::optim::Adam> kappa_optimizer_;
  PidState pid_;
  /// algo.pid_every_steps: steps since the PID's last step, the costs and the number of the
  /// episodes that ended in them (checkpointed).
  long window_steps_ = 0;
  double window_cost_ = 0.0;
  long window_episodes_ = 0;
  /// Cost so far of each environment's running episode; not checkpointed: the trainer starts
  /// the running episodes again after a resume.
  std::vector<double> episode_costs_;
};

}  // namespace gin::algos
