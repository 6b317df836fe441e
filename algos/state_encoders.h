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
  /// What the encoder keeps besides the networks (algos/agent_networks.h save those): the
  /// random-noise encoder's generator.
  virtual void save(torch::serialize::OutputArchive& archive) const {}
  virtual void load(torch::serialize::InputArchive& archive) {}
};

/// Fixed input scales of model.scale_inputs, one per channel: the single-frame features are
/// multiplied by kSingleFrameScales (x, y by 1/20 m; cos, sin by 1; vx, vy by 1/10 m/s;
/// ax, ay by 1/5 m/s^2; yaw rate by 1 s/rad) and F_k by kPathFeatureScales (speed by
/// 1/10 m/s; the lateral errors (m) and heading errors (rad) stay), so that every channel is of
/// order one at the max-pool head's tanh (docs/RESULTS.md, "Levers on SAC and WCSAC": the
/// scaling alone did not change the learning figures).
inline constexpr float kSingleFrameScales[9] = {0.05f, 0.05f, 1.0f, 1.0f, 0.1f,
                                                0.1f,  0.2f,  0.2f, 1.0f};
inline constexpr float kPathFeatureScales[5] = {0.1f, 1.0f, 1.0f, 1.0f, 1.0f};
/// Scales of the leader block (features.leader), applied whatever model.scale_inputs says: gap
/// by 1/40 m, closing speed by 1/10 m/s, 1/TTC (at most 2 1/s) and the flag by 1, the junction
/// distance by 1/100 m, so that each lies within about [-1.5, 2].
inline constexpr float kLeaderFeatureScales[5] = {0.025f, 0.1f, 1.0f, 1.0f, 0.01f};

/// SAC / WCSAC: the single-frame features, multiplied by kSingleFrameScales when `scale_inputs`.
std::unique_ptr<StateEncoder> single_frame_encoder(bool scale_inputs = false);
/// GIN: a learned context encoder over `history` frames (a child of the agent's networks).
std::unique_ptr<StateEncoder> context_state_encoder(modules::ContextEncoder encoder, int history,
                                                    bool rl_grad_to_encoder);
/// The HMM ablation: the posterior of `hmm` over `history` frames (fixed, not saved).
std::unique_ptr<StateEncoder> hmm_state_encoder(GaussianHmm hmm, int history);

}  // namespace gin::algos
