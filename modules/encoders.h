#pragma once
/// Social-context encoders: the graph encoder of GIN and the V-GRU and random-noise baselines,
/// behind one module (ContextEncoder) that picks the kind by model.encoder.
#include <cstdint>
#include <string>

#include <ATen/core/Generator.h>
#include <torch/nn/cloneable.h>
#include <torch/nn/modules/container/modulelist.h>
#include <torch/nn/modules/rnn.h>
#include <torch/nn/pimpl.h>
#include <torch/types.h>

#include "gin/options/model.h"
#include "modules/graph_conv.h"

namespace gin::modules {

/// What every encoder returns.
struct EncoderOutput {
  /// Social context Z [B, N, Dz] (rows of masked nodes are defined but meaningless).
  torch::Tensor z;
  /// GRU hidden state [layers, B*N, Dz] (node n of batch b at row b*N + n), the decoder's
  /// initial state.
  torch::Tensor hidden;
};

/// Node mask helpers. mask is [B, N] or [B, H, N] (bool or 0/1 float, 1 = present).
/// Returns the per-frame mask as float [B, H, N] (a [B, N] mask is repeated over frames).
torch::Tensor frame_mask(const torch::Tensor& mask, int64_t history);
/// Returns the per-node mask as float [B, N] (a node is present when present in any frame).
torch::Tensor node_mask(const torch::Tensor& mask);

struct SocialEncoderOptions {
  explicit SocialEncoderOptions(int64_t in_channels) : in_channels_(in_channels) {}
  /// C: node feature channels (the social graph's layout).
  TORCH_ARG(int64_t, in_channels);
  /// Graph-conv channels of every block.
  TORCH_ARG(int64_t, channels) = 64;
  /// Number of graph-conv blocks.
  TORCH_ARG(int64_t, blocks) = 3;
  /// L: adjacency holds L+1 hop matrices.
  TORCH_ARG(int64_t, hops) = 2;
  /// Temporal conv kernel (odd).
  TORCH_ARG(int64_t, temporal_kernel) = 5;
  /// GRU layers.
  TORCH_ARG(int64_t, gru_layers) = 2;
  /// GRU hidden size = Dz.
  TORCH_ARG(int64_t, gru_hidden) = 64;
};

/// GIN's social encoder: graph-conv blocks in their node-major form (GraphConvBlock chooses its
/// implementation), then a GRU over time for each node.
/// Masked entries (mask 0) are zeroed at the input and masked nodes' rows of every hop matrix
/// are zeroed, so a masked node never influences another node. No parameter is tied to a slot.
class SocialEncoderImpl : public torch::nn::Cloneable<SocialEncoderImpl> {
 public:
  explicit SocialEncoderImpl(const SocialEncoderOptions& options);
  void reset() override;
  /// nodes [B, C, H, N], adjacency [B, L+1, N, N], mask [B, N] or [B, H, N] -> Z [B, N, Dz],
  /// hidden [layers, B*N, Dz].
  EncoderOutput forward(const torch::Tensor& nodes, const torch::Tensor& adjacency,
                        const torch::Tensor& mask);

  SocialEncoderOptions options;
  torch::nn::ModuleList blocks{nullptr};
  torch::nn::GRU gru{nullptr};
};
TORCH_MODULE(SocialEncoder);

struct VanillaGruEncoderOptions {
  explicit VanillaGruEncoderOptions(int64_t in_channels) : in_channels_(in_channels) {}
  /// C: node feature channels.
  TORCH_ARG(int64_t, in_channels);
  TORCH_ARG(int64_t, gru_layers) = 2;
  /// Dz.
  TORCH_ARG(int64_t, gru_hidden) = 64;
};

/// V-GRU baseline: the social encoder without the graph convolutions (a GRU per node).
class VanillaGruEncoderImpl : public torch::nn::Cloneable<VanillaGruEncoderImpl> {
 public:
  explicit VanillaGruEncoderImpl(const VanillaGruEncoderOptions& options);
  void reset() override;
  /// nodes [B, C, H, N], adjacency (ignored), mask [B, N] or [B, H, N] -> Z [B, N, Dz], hidden.
  EncoderOutput forward(const torch::Tensor& nodes, const torch::Tensor& adjacency,
                        const torch::Tensor& mask);

  VanillaGruEncoderOptions options;
  torch::nn::GRU gru{nullptr};
};
TORCH_MODULE(VanillaGruEncoder);

struct RandomNoiseEncoderOptions {
  TORCH_ARG(int64_t, gru_layers) = 2;
  /// Dz.
  TORCH_ARG(int64_t, gru_hidden) = 64;
  /// Seed of the encoder's own generator (derive it from the root seed).
  TORCH_ARG(uint64_t, seed) = 0;
};

/// RN baseline: Z and the hidden state drawn from N(0, 1), independent of the input. It owns
/// its generator (re-seeded by reset(), so a clone() restarts the stream from the seed).
class RandomNoiseEncoderImpl : public torch::nn::Cloneable<RandomNoiseEncoderImpl> {
 public:
  explicit RandomNoiseEncoderImpl(const RandomNoiseEncoderOptions& options);
  void reset() override;
  /// nodes [B, C, H, N] (only B and N are read) -> Z [B, N, Dz] ~ N(0, 1), hidden likewise.
  EncoderOutput forward(const torch::Tensor& nodes, const torch::Tensor& adjacency,
                        const torch::Tensor& mask);
  /// The generator (its state belongs in checkpoints).
  at::Generator& generator() { return generator_; }

  RandomNoiseEncoderOptions options;

 private:
  at::Generator generator_;
};
TORCH_MODULE(RandomNoiseEncoder);

struct ContextEncoderOptions {
  /// social | vgru | random_noise (gin::ModelOptions::encoder; hmm and none are not modules).
  TORCH_ARG(gin::EncoderKind, kind) = gin::EncoderKind::social;
  /// C: node feature channels.
  TORCH_ARG(int64_t, in_channels) = 10;
  TORCH_ARG(int64_t, channels) = 64;
  TORCH_ARG(int64_t, blocks) = 3;
  /// L: adjacency holds L+1 hop matrices.
  TORCH_ARG(int64_t, hops) = 2;
  TORCH_ARG(int64_t, temporal_kernel) = 5;
  TORCH_ARG(int64_t, gru_layers) = 2;
  /// Dz.
  TORCH_ARG(int64_t, gru_hidden) = 64;
  /// Seed of the random-noise encoder's generator.
  TORCH_ARG(uint64_t, seed) = 0;
  /// Append each vehicle's own motion to the relative node channels before the encoder
  /// (gin::features::with_own_motion): the inner encoder reads in_channels + 5 channels.
  TORCH_ARG(bool, own_motion) = false;
};

/// Encoder options from the model section; C and L come from the features (social graph).
/// own_motion is model.own_motion: a caller whose features are not relative turns it off.
ContextEncoderOptions context_encoder_options(const gin::ModelOptions& model, int64_t in_channels,
                                              int64_t hops, uint64_t seed = 0);

/// One of the encoders above, chosen by options.kind; the one type the algorithms hold.
/// Throws gin::Error for hmm or none, which are not torch modules.
class ContextEncoderImpl : public torch::nn::Cloneable<ContextEncoderImpl> {
 public:
  explicit ContextEncoderImpl(const ContextEncoderOptions& options);
  void reset() override;
  /// nodes [B, C, H, N], adjacency [B, L+1, N, N], mask [B, N] or [B, H, N] -> Z [B, N, Dz],
  /// hidden [layers, B*N, Dz].
  EncoderOutput forward(const torch::Tensor& nodes, const torch::Tensor& adjacency,
                        const torch::Tensor& mask);
  /// Dz.
  int64_t output_dim() const { return options.gru_hidden(); }

  ContextEncoderOptions options;
  SocialEncoder social{nullptr};
  VanillaGruEncoder vgru{nullptr};
  RandomNoiseEncoder random_noise{nullptr};
};
TORCH_MODULE(ContextEncoder);

}  // namespace gin::modules
