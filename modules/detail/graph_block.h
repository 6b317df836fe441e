#pragma once
/// The graph-conv block (graph_conv.h) in node-major layout on the product kernel (sgemm.h), with
/// its own backward: the form the encoder takes wherever that kernel is available.
///
/// Each sample runs through the whole block in a per-thread scratch that stays in cache
/// (graph_block_kernel.h): the hop products A_k^T X (one product per hop), their 1x1 convs
/// summed, ReLU(+ the bias term) into the middle of a
/// zero-padded sequence buffer, the temporal conv read as overlapping windows of that buffer
/// (row stride C, kt*C wide) with the residual and the final ReLU fused into its product.
/// Backward, per sample: the temporal weight gradient is one transposed product over all the
/// sample's padded rows, the temporal conv's input gradient is the forward conv of the padded
/// output gradient with the taps reversed and transposed, and the hop products are recomputed
/// rather than stored. Weight gradients are summed per thread, in a fixed order. Tested equal
/// to the torch form in values and in every gradient (tests/modules/encoder_test.cpp).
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
/// gets none). Both require sgemm_available() (gin::Error otherwise).
torch::Tensor graph_block_autograd(const torch::Tensor& x, const torch::Tensor& adjacency,
                                   const GraphBlockWeights& w);

}  // namespace gin::modules::detail
