#pragma once
/// The state encoder component of the WCSAC algorithm (algos/wcsac.h): what turns a graph of
/// state windows into the per-node context the pooling head reads. One per composition:
///  * single frame   the 9 features of each vehicle at t (x, y, cos, sin, vx, vy, ax, ay, yaw
///                   rate): SAC and WCSAC, H = 1;
///  * context        Z of a learned context encoder over H frames (modules::ContextEncoder:
///                   social = GIN, vgru, random_noise), detached for the RL losses unless
///                   algo.rl_grad_to_encoder;
///  * hmm            the filtered state posterior of a fixed Gaussian HMM (Table III).
#include <cstdint>
#include <memory>
#include <vector>

#include <torch/serialize/archive.h>
#include <torch/types.h>

#include "algos/hmm.h"
#include "gin/features/social_graph.h"
#include "modules/encoders.h"

namespace gin::algos {

/// The per-node input of a pooling head, for a batch of states.
struct NodeContext {
  torch::Tensor features;   ///< [B, N, F]: 9 single-frame features, Z, or the HMM posterior
  torch::Tensor positions;  ///< [B, N, 2] ego frame at the reference, m
  torch::Tensor mask;       ///< [B, N] 1 = slot filled
  torch::Tensor hidden;     ///< learned encoders: the GRU state the decoder starts from
                            ///< [layers, B*N, Dz]; undefined otherwise

  /// Rows [from, from + count) of every tensor (hidden: the matching B*N block).
  NodeContext rows(int64_t from, int64_t count) const;
};

class StateEncoder {
 public:
  virtual ~StateEncoder() = default;
  /// Frames of a state window (H; 1 for the single-frame state).
  virtual int history() const = 0;
  /// F, the per-node features of the context.
  virtual int64_t context_features() const = 0;
  /// The context of a graph of state windows (built with history() frames). `grad`: the RL
  /// losses are to be back-propagated into whatever produced it (only a learned encoder with
  /// algo.rl_grad_to_encoder lets them through).
  virtual NodeContext encode(const features::SocialGraphBatch& graph, bool grad) = 0;
  /// Parameters the critic loss trains (a learned encoder with algo.rl_grad_to_encoder).
  virtual std::vector<torch::Tensor> critic_parameters() const { return {}; }
  /// Z is a social context (the pictures of gin render / gin tsne read it from act()).
  virtual bool social_context() const { return false; }
  /// The learned encoder (nullptr for the others).
  virtual modules::ContextEncoder context_encoder() const { return nullptr; }
  virtual void save(torch::serialize::OutputArchive& archive) const {}
  virtual void load(torch::serialize::InputArchive& archive) {}
};

/// SAC / WCSAC: the single-frame features.
std::unique_ptr<StateEncoder> single_frame_encoder();
/// GIN: a learned context encoder over `history` frames (saved as "encoder").
std::unique_ptr<StateEncoder> context_state_encoder(modules::ContextEncoder encoder, int history,
                                                    bool rl_grad_to_encoder);
/// The HMM ablation: the posterior of `hmm` over `history` frames (fixed, not saved).
std::unique_ptr<StateEncoder> hmm_state_encoder(GaussianHmm hmm, int history);

}  // namespace gin::algos
