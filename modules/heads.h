#pragma once
/// Pooling heads: fusion + distance average pooling (GIN, Eq. 7) and the max-pool head of the
/// single-frame SAC/WCSAC baselines.
#include <cstdint>

#include <torch/nn/cloneable.h>
#include <torch/nn/modules/linear.h>
#include <torch/nn/pimpl.h>
#include <torch/types.h>

namespace gin::modules {

/// What the agent reads of either head: the pooled state of a batch of per-node contexts.
class PoolingHead {
 public:
  virtual ~PoolingHead() = default;
  /// features [B, N, F], positions [B, N, 2] (ego frame, m), mask [B, N] -> [B, out_dim].
  virtual torch::Tensor pool(const torch::Tensor& features, const torch::Tensor& positions,
                             const torch::Tensor& mask) = 0;
  /// The head as a module: its parameters and its checkpoint.
  virtual torch::nn::Module& module() = 0;
};

/// DAP weights exp(-||p_i|| / tau) (Eq. 7): positions [B, N, 2] -> [B, N].
torch::Tensor dap_weights(const torch::Tensor& positions, double tau);

struct FusionDapHeadOptions {
  /// Dz.
  TORCH_ARG(int64_t, z_dim) = 64;
  /// F: size of H_g.
  TORCH_ARG(int64_t, out_dim) = 256;
  /// m: distance scale of the DAP weights.
  TORCH_ARG(double, tau) = 5.0;
  /// false: plain mean over valid nodes (the "no DAP" ablation).
  TORCH_ARG(bool, distance_weighting) = true;
};

/// h_i = ReLU(Linear([z_i, x_i, y_i])) shared over nodes; H_g = sum_i m_i w_i h_i / sum_i m_i
/// with w_i = exp(-||p_i|| / tau) and m_i the mask (the mean is over valid nodes only; a batch
/// row with no valid node gives H_g = 0). Permutation invariant over nodes.
class FusionDapHeadImpl : public torch::nn::Cloneable<FusionDapHeadImpl>, public PoolingHead {
 public:
  explicit FusionDapHeadImpl(const FusionDapHeadOptions& options = {});
  void reset() override;
  /// z [B, N, Dz], positions [B, N, 2] (ego frame, m), mask [B, N] -> H_g [B, F].
  torch::Tensor forward(const torch::Tensor& z, const torch::Tensor& positions,
                        const torch::Tensor& mask);
  torch::Tensor pool(const torch::Tensor& features, const torch::Tensor& positions,
                     const torch::Tensor& mask) override {
    return forward(features, positions, mask);
  }
  torch::nn::Module& module() override { return *this; }

  FusionDapHeadOptions options;
  torch::nn::Linear fusion{nullptr};
};
TORCH_MODULE(FusionDapHead);

struct MaxPoolHeadOptions {
  /// F_in: features per vehicle (9 in the reference baselines).
  TORCH_ARG(int64_t, in_features) = 9;
  /// F: output size.
  TORCH_ARG(int64_t, out_dim) = 256;
  /// 0: the reference's per-vehicle Linear + tanh. > 0: a per-vehicle layer of this many ReLU
  /// units that reads the vehicle's features beside the ego's (slot 0), then Linear + tanh.
  TORCH_ARG(int64_t, hidden) = 0;
};

/// Per-vehicle Linear + tanh (with `hidden`: [f_i, f_0] -> Linear -> ReLU -> Linear -> tanh),
/// then the maximum over valid vehicles (0 when none is valid).
class MaxPoolHeadImpl : public torch::nn::Cloneable<MaxPoolHeadImpl>, public PoolingHead {
 public:
  explicit MaxPoolHeadImpl(const MaxPoolHeadOptions& options = {});
  void reset() override;
  /// features [B, N, F_in], mask [B, N] -> [B, F].
  torch::Tensor forward(const torch::Tensor& features, const torch::Tensor& mask);
  /// The positions are not read.
  torch::Tensor pool(const torch::Tensor& features, const torch::Tensor& /*positions*/,
                     const torch::Tensor& mask) override {
    return forward(features, mask);
  }
  torch::nn::Module& module() override { return *this; }

  MaxPoolHeadOptions options;
  torch::nn::Linear hidden{nullptr};  ///< only when options.hidden() > 0
  torch::nn::Linear linear{nullptr};
};
TORCH_MODULE(MaxPoolHead);

}  // namespace gin::modules
