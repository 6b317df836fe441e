#pragma once
/// Actor and critics of (WC)SAC: tanh-squashed Gaussian actor, twin Q, Gaussian cost critic.
#include <cstdint>

#include <ATen/core/Generator.h>
#include <c10/util/Optional.h>
#include <torch/nn/cloneable.h>
#include <torch/nn/modules/container/sequential.h>
#include <torch/nn/modules/linear.h>
#include <torch/nn/pimpl.h>
#include <torch/types.h>

namespace gin::modules {

/// log(1 - tanh(u)^2) computed stably as 2 (log 2 - u - softplus(-2u)); elementwise.
torch::Tensor tanh_log_det(const torch::Tensor& u);

/// Log-density of a = tanh(u) for u ~ N(mean, exp(log_std)^2) per dimension, summed over the
/// last dimension: sum_j [log N(u_j; mean_j, std_j) - log(1 - tanh(u_j)^2)].
/// u, mean [B, A], log_std [B, A] or [A] -> [B].
torch::Tensor squashed_gaussian_log_prob(const torch::Tensor& u, const torch::Tensor& mean,
                                         const torch::Tensor& log_std);

struct ActorOutput {
  /// Action [B, A] in [-1, 1] (tanh(mean) when deterministic).
  torch::Tensor action;
  /// log pi(action | state) [B] with the exact tanh correction.
  torch::Tensor log_prob;
  /// Pre-squash mean [B, A].
  torch::Tensor mean;
};

struct SquashedGaussianActorOptions {
  explicit SquashedGaussianActorOptions(int64_t state_dim) : state_dim_(state_dim) {}
  /// S: state size ([H_g, F_k] = 261 for GIN).
  TORCH_ARG(int64_t, state_dim);
  /// A: action size ([acc, steer]).
  TORCH_ARG(int64_t, action_dim) = 2;
  /// Units of each of the two tanh hidden layers.
  TORCH_ARG(int64_t, hidden) = 256;
  /// true: log std from a linear head on the last hidden layer; false: a parameter [A].
  TORCH_ARG(bool, state_dependent_std) = false;
  TORCH_ARG(double, log_std_min) = -20.0;
  TORCH_ARG(double, log_std_max) = 2.0;
};

/// S -> hidden (tanh) -> hidden (tanh) -> mean [A]; action = tanh(u), u ~ N(mean, std).
class SquashedGaussianActorImpl : public torch::nn::Cloneable<SquashedGaussianActorImpl> {
 public:
  explicit SquashedGaussianActorImpl(const SquashedGaussianActorOptions& options);
  void reset() override;
  /// state [B, S] -> action [B, A], log_prob [B], mean [B, A]. Sampling (deterministic false)
  /// draws the noise from `generator`, which is then required (gin::Error without it).
  ActorOutput forward(const torch::Tensor& state, bool deterministic = false,
                      c10::optional<at::Generator> generator = c10::nullopt);
  /// Deterministic action tanh(mean) [B, A] only (the exported policy's path).
  torch::Tensor act_deterministic(const torch::Tensor& state);
  /// Clamped log std [B, A] (state dependent) or [A].
  torch::Tensor log_std(const torch::Tensor& hidden_features);

  SquashedGaussianActorOptions options;
  torch::nn::Sequential trunk{nullptr};
  torch::nn::Linear mean_head{nullptr};
  /// State-dependent std head (state_dependent_std) or the parameter log_std_param [A].
  torch::nn::Linear log_std_head{nullptr};
  torch::Tensor log_std_param;
};
TORCH_MODULE(SquashedGaussianActor);

struct CriticOptions {
  CriticOptions(int64_t state_dim, int64_t action_dim = 2)
      : state_dim_(state_dim), action_dim_(action_dim) {}
  TORCH_ARG(int64_t, state_dim);
  TORCH_ARG(int64_t, action_dim);
  /// Units of each of the two ReLU hidden layers.
  TORCH_ARG(int64_t, hidden) = 256;
  /// Added to the softplus variance so it stays > 0 in float (GaussianCostCritic only).
  TORCH_ARG(double, variance_floor) = 1e-8;
};

struct TwinQOutput {
  torch::Tensor q1;  ///< [B]
  torch::Tensor q2;  ///< [B]
};

/// Two independent Q networks on [state, action]: ReLU MLPs S+A -> hidden -> hidden -> 1.
class TwinQImpl : public torch::nn::Cloneable<TwinQImpl> {
 public:
  explicit TwinQImpl(const CriticOptions& options);
  void reset() override;
  /// state [B, S], action [B, A] -> q1 [B], q2 [B].
  TwinQOutput forward(const torch::Tensor& state, const torch::Tensor& action);

  CriticOptions options;
  torch::nn::Sequential q1{nullptr}, q2{nullptr};
};
TORCH_MODULE(TwinQ);

struct CostCriticOutput {
  torch::Tensor mean;      ///< Qc [B]
  torch::Tensor variance;  ///< Vc [B], softplus + floor, > 0
};

/// WCSAC's Gaussian cost critic: a mean network Qc and a variance network Vc (softplus output),
/// each a ReLU MLP S+A -> hidden -> hidden -> 1.
class GaussianCostCriticImpl : public torch::nn::Cloneable<GaussianCostCriticImpl> {
 public:
  explicit GaussianCostCriticImpl(const CriticOptions& options);
  void reset() override;
  /// state [B, S], action [B, A] -> mean [B], variance [B].
  CostCriticOutput forward(const torch::Tensor& state, const torch::Tensor& action);

  CriticOptions options;
  torch::nn::Sequential mean_net{nullptr}, variance_net{nullptr};
};
TORCH_MODULE(GaussianCostCritic);

}  // namespace gin::modules
