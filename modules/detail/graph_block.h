#pragma once
/// The graph-conv block (graph_conv.h) in node-major layout on detail::matmul's products, with
/// its own backward: the form the encoder takes wherever the AVX-512 kernel is available.
///
/// Forward, per sample: the hop products A_k^T X (each [W, V] x [V, T*C_in]), their 1x1 convs
/// summed into one buffer, ReLU(+ the bias term) written into the middle of a zero-padded
/// sequence buffer, the temporal conv read as overlapping windows of that buffer (row stride C,
/// kt*C wide) with the residual and the final ReLU fused into its product. Backward reuses the
/// same window trick twice: the temporal weight gradient is one transposed product over all
/// padded rows, and the input gradient of the temporal conv is the forward conv of the padded
/// output gradient with the taps reversed and transposed. Tested equal to the torch form in
/// values and in every gradient (tests/modules/encoder_test.cpp).
#include <torch/types.h>

namespace gin::modules::detail {

/// The block's parameters as the module stores them (graph_conv.h).
struct GraphBlockWeights {
  torch::Tensor graph_weight;     ///< [K, C_in, C_out]
  torch::Tensor graph_bias;       ///< [K, C_out]
  torch::Tensor temporal_weight;  ///< [kt, C_out, C_out]
  torch::Tensor temporal_bias;    ///< [C_out]
  torch::Tensor residual_weight;  ///< [C_out, C_in], undefined for an identity residual
  torch::Tensor residual_bias;    ///< [C_out], undefined with residual_weight
  bool residual = true;
};

/// x [B, N, T, C_in] contiguous, adjacency [B, K, N, N] -> [B, N, T, C_out] (no autograd).
torch::Tensor graph_block_forward(const torch::Tensor& x, const torch::Tensor& adjacency,
                                  const GraphBlockWeights& w);

/// The same function as one autograd node (gradients for x and every weight; the adjacency
/// gets none). Requires sgemm_available() for speed, but is correct without it.
torch::Tensor graph_block_autograd(const torch::Tensor& x, const torch::Tensor& adjacency,
                                   const GraphBlockWeights& w);

}  // namespace gin::modules::detail
