#pragma once
/// Spatio-temporal graph-convolution block of the social encoder.
#include <cstdint>

#include <torch/nn/cloneable.h>
#include <torch/nn/modules/linear.h>
#include <torch/nn/pimpl.h>
#include <torch/types.h>

namespace gin::modules {

struct GraphConvBlockOptions {
  GraphConvBlockOptions(int64_t in_channels, int64_t out_channels)
      : in_channels_(in_channels), out_channels_(out_channels) {}
  /// C_in: channels of the input features.
  TORCH_ARG(int64_t, in_channels);
  /// C_out: channels of the output features.
  TORCH_ARG(int64_t, out_channels);
  /// L: the adjacency holds L+1 hop matrices (hop 0 = self loops).
  TORCH_ARG(int64_t, hops) = 2;
  /// Temporal kernel along time (odd, "same" padding).
  TORCH_ARG(int64_t, temporal_kernel) = 5;
  /// Residual connection (identity when C_in == C_out, else a 1x1 conv).
  TORCH_ARG(bool, residual) = true;
};

/// One block: 1x1 conv to (L+1)*C_out channels, product with the hop matrices (summed over
/// hops), ReLU, temporal conv (kernel, 1), residual, ReLU.
///
/// Two layouts of the same function (tested equal):
///  - forward: [B, C, T, N] with conv2d and einsum, the reference's formulation and layout (kept
///    as the readable reference; its einsum and NCHW convs copy layouts);
///  - forward_node_major: node-major [B, N, T, C], the layout the encoder's GRU reads, with every
///    step a matrix product: the graph product comes before the 1x1 conv (both linear, they
///    commute), and the temporal conv is one product over the temporal windows. This is the
///    form the encoder runs and export traces, and its one accelerated implementation is chosen
///    here: where the product kernels serve the input (detail::kernels_available) it runs as
///    detail::graph_block (our own products; one autograd node with its own backward when
///    training), else on torch's operators.
/// Hop matrices follow the ST-GCN convention: out_w = sum_k sum_v A[k, v, w] x_v (column w holds
/// what node w gathers).
class GraphConvBlockImpl : public torch::nn::Cloneable<GraphConvBlockImpl> {
 public:
  explicit GraphConvBlockImpl(const GraphConvBlockOptions& options);
  void reset() override;

  /// x [B, C_in, T, N], adjacency [B, L+1, N, N] -> [B, C_out, T, N].
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& adjacency);
  /// x [B, N, T, C_in], adjacency [B, L+1, N, N] -> [B, N, T, C_out].
  torch::Tensor forward_node_major(const torch::Tensor& x, const torch::Tensor& adjacency);

  GraphConvBlockOptions options;
  /// Graph 1x1 conv weights, [L+1, C_in, C_out] and bias [L+1, C_out].
  torch::Tensor graph_weight, graph_bias;
  /// Temporal conv weights [kernel, C_out, C_out] (tap j multiplies frame t + j - kernel/2), bias [C_out].
  torch::Tensor temporal_weight, temporal_bias;
  /// 1x1 residual projection when C_in != C_out (empty otherwise).
  torch::nn::Linear residual_projection{nullptr};
};
TORCH_MODULE(GraphConvBlock);

}  // namespace gin::modules
