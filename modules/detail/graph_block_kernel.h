#pragma once
/// The graph-conv block (graph_block.h) for one sample on raw float rows (no torch headers),
/// forward and backward, every intermediate in a per-thread scratch that stays in the
/// second-level cache: only the sample's input, output and (training) padded graph output touch
/// memory. Requires sgemm_available().
///
/// Layouts (row-major): x [N, T, C_in]; adjacency [K, N, N] (A_k[v, w]: v sends to w); padded
/// [N, T + 2p, C_out] (the graph output ReLU(sum_k (A_k^T X) W_k + bias term) between p zero
/// rows each side); out [N, T, C_out]. The hop products A_k^T X are gathered hop-major,
/// [K][N*T, C_in], each one product of the hop matrix with the sample's [N, T*C_in] input.
#include <cstdint>

namespace gin::modules::detail {

struct GraphBlockShape {
  int64_t nodes = 0, steps = 0, cin = 0, cout = 0, hops = 0, taps = 0;
  int64_t pad() const { return taps / 2; }
  int64_t padded_steps() const { return steps + 2 * pad(); }
};

/// The block's weights in the kernel's layouts.
struct GraphBlockParams {
  const float* graph_weight = nullptr;    ///< [K * C_in, C_out] (the module's [K, C_in, C_out])
  const float* graph_weight_t = nullptr;  ///< [K, C_out, C_in]: each hop's transposed (backward)
  const float* graph_bias = nullptr;      ///< [K, C_out]
  const float* temporal_weight =
      nullptr;  ///< [kt * C_out, C_out] (the module's [kt, C_out, C_out])
  const float* temporal_flipped = nullptr;   ///< taps reversed, each transposed (backward)
  const float* temporal_bias = nullptr;      ///< [C_out]
  const float* residual_weight = nullptr;    ///< [C_out, C_in] projection (backward), or null
  const float* residual_weight_t = nullptr;  ///< [C_in, C_out] (forward), or null
  const float* residual_bias = nullptr;      ///< [C_out], with the projection
  bool residual = true;                      ///< identity residual when there is no projection
};

/// Offsets in one flat gradient buffer: graph weight, graph bias, temporal weight, temporal
/// bias, residual weight, residual bias (the last two empty without a projection).
struct GraphBlockGradLayout {
  int64_t graph_weight = 0, graph_bias = 0, temporal_weight = 0, temporal_bias = 0;
  int64_t residual_weight = 0, residual_bias = 0, total = 0;
};
GraphBlockGradLayout graph_block_grad_layout(const GraphBlockShape& s, bool projected);

/// Scratch floats of graph_block_forward_sample (with padded supplied by the caller or not)
/// and of graph_block_backward_sample.
int64_t graph_block_forward_scratch(const GraphBlockShape& s, bool padded_in_scratch);
int64_t graph_block_backward_scratch(const GraphBlockShape& s);

/// One sample forward: writes out and, when padded is not null, the padded graph output (the
/// backward's tape); else that buffer lives in the scratch.
void graph_block_forward_sample(const GraphBlockShape& s, const GraphBlockParams& w, const float* x,
                                const float* adjacency, float* padded, float* out, float* scratch);

/// One sample backward from d_out [N, T, C_out]: adds the weight gradients into grads
/// (graph_block_grad_layout) and, when dx is not null, writes the input gradient [N, T, C_in].
void graph_block_backward_sample(const GraphBlockShape& s, const GraphBlockParams& w,
                                 const float* x, const float* adjacency, const float* padded,
                                 const float* out, const float* d_out, float* dx, float* grads,
                                 float* scratch);

}  // namespace gin::modules::detail
