#pragma once
/// Every network of the agent (algos/wcsac.h) as the children of one module: the actor, twin Q
/// and its polyak target, the one pooling head, the context encoder and decoder where the
/// composition has them, the Gaussian cost critic and its target, and the raw entropy weight
/// and safety weight as parameters. Save and load are one call each; a child's checkpoint key is
/// its name (the keys agents have always written, so every checkpoint loads).
#include <cstdint>
#include <memory>
#include <vector>

#include <torch/nn/module.h>
#include <torch/nn/pimpl.h>
#include <torch/serialize/archive.h>
#include <torch/types.h>

#include "gin/options/algo.h"
#include "gin/options/model.h"
#include "modules/actor_critic.h"
#include "modules/decoder.h"
#include "modules/encoders.h"
#include "modules/heads.h"

namespace gin::algos {

/// What the networks are built for.
struct NetworkShapes {
  int64_t context_features = 0;  ///< F per node of the state encoder's context
  int64_t state_dim = 0;         ///< [pooled context, F_k]: model.fusion_dim + path features
  bool cost_critic = false;      ///< build the cost critic, its target and kappa
};

class AgentNetworksImpl : public torch::nn::Module {
 public:
  /// Builds, from the global torch generator (the caller seeds it) and in this order: the
  /// pooling head (model.head), the actor, twin Q and its target, beta_raw (beta =
  /// softplus(beta_raw) starts at algo.init_entropy_weight), then the cost critic, its target
  /// and kappa_raw (0) when `shapes.cost_critic`. `encoder` and `decoder` (either may be null)
  /// are built by the caller (their own seeds) and become children as they are.
  AgentNetworksImpl(const ModelOptions& model, const AlgoOptions& algo, const NetworkShapes& shapes,
                    gin::modules::ContextEncoder encoder, gin::modules::TrajectoryDecoder decoder);

  /// The pooled state of a batch of contexts (features [B, N, F], positions [B, N, 2], mask
  /// [B, N]) -> [B, model.fusion_dim].
  torch::Tensor pool(const torch::Tensor& features, const torch::Tensor& positions,
                     const torch::Tensor& mask) const {
    return head->pool(features, positions, mask);
  }
  std::vector<torch::Tensor> head_parameters() const { return head->module().parameters(); }
  /// Every module the deterministic policy reads (the actor, the head, the encoder), and the
  /// decoder where there is one.
  std::vector<torch::nn::Module*> policy_modules() const;

  /// Writes each child under its name and beta_raw / kappa_raw under theirs.
  void save_to(torch::serialize::OutputArchive& archive) const;
  /// Reads what save_to wrote; throws CheckpointError naming a tensor whose shape differs.
  void load_from(torch::serialize::InputArchive& archive);

  gin::modules::SquashedGaussianActor actor{nullptr};
  gin::modules::TwinQ q{nullptr};
  gin::modules::TwinQ q_target{nullptr};
  /// Max pool (model.head maxpool, key "maxpool_head") or fusion + DAP (dap, "dap_head").
  std::shared_ptr<gin::modules::PoolingHead> head;
  torch::Tensor beta_raw;                        ///< beta = softplus(beta_raw)
  gin::modules::ContextEncoder encoder{nullptr};      ///< the learned context encoders only
  gin::modules::TrajectoryDecoder decoder{nullptr};   ///< with a learned context encoder
  gin::modules::GaussianCostCritic cost{nullptr};     ///< with a cost critic
  gin::modules::GaussianCostCritic cost_target{nullptr};
  torch::Tensor kappa_raw;                       ///< kappa = softplus(kappa_raw); with a cost critic
};
TORCH_MODULE(AgentNetworks);

}  // namespace gin::algos
