#include "modules/detail/graph_block_kernel.h"

#include <algorithm>

#include "modules/detail/sgemm.h"

namespace gin::modules::detail {

namespace {

/// gathered[k] = A_k^T X for each hop: [K][N*T, C_in], one product [W, V] x [V, T*C_in] each.
void gather(const GraphBlockShape& s, const float* x, const float* adj, float* gathered) {
  const int64_t n = s.nodes, width = s.steps * s.cin;
  for (int64_t k = 0; k < s.hops; ++k)
    sgemm_tn(n, width, n, adj + k * n * n, n, x, width, gathered + k * n * width, width, false);
}

/// colsum[k, w] = sum_v A_k[v, w]: how much of each hop's bias node w receives.
__attribute__((target_clones("avx512f", "arch=haswell", "default"))) void column_sums(
    const GraphBlockShape& s, const float* __restrict adj, float* __restrict colsum) {
  const int64_t n = s.nodes;
  for (int64_t k = 0; k < s.hops; ++k)
    for (int64_t w = 0; w < n; ++w) {
      float sum = 0.0f;
      for (int64_t v = 0; v < n; ++v) sum += adj[(k * n + v) * n + w];
      colsum[k * n + w] = sum;
    }
}

__attribute__((target_clones("avx512f", "arch=haswell", "default"))) void zero_pad_rows(
    const GraphBlockShape& s, float* node_rows) {
  const int64_t pad = s.pad(), c = s.cout;
  std::fill(node_rows, node_rows + pad * c, 0.0f);
  std::fill(node_rows + (pad + s.steps) * c, node_rows + s.padded_steps() * c, 0.0f);
}

}  // namespace

GraphBlockGradLayout graph_block_grad_layout(const GraphBlockShape& s, bool projected) {
  GraphBlockGradLayout l;
  int64_t at = 0;
  auto next = [&at](int64_t size) {
    const int64_t here = at;
    at += size;
    return here;
  };
  l.graph_weight = next(s.hops * s.cin * s.cout);
  l.graph_bias = next(s.hops * s.cout);
  l.temporal_weight = next(s.taps * s.cout * s.cout);
  l.temporal_bias = next(s.cout);
  l.residual_weight = next(projected ? s.cout * s.cin : 0);
  l.residual_bias = next(projected ? s.cout : 0);
  l.total = at;
  return l;
}

int64_t graph_block_forward_scratch(const GraphBlockShape& s, bool padded_in_scratch) {
  const int64_t n = s.nodes, rows = n * s.steps;
  return rows * s.hops * s.cin + n * s.cout + s.hops * n +
         (padded_in_scratch ? n * s.padded_steps() * s.cout : 0);
}

int64_t graph_block_backward_scratch(const GraphBlockShape& s) {
  const int64_t n = s.nodes, rows = n * s.steps;
  return n * s.padded_steps() * s.cout + 2 * rows * s.cout + 2 * rows * s.hops * s.cin +
         s.hops * n + n * s.cout;
}

__attribute__((target_clones("avx512f", "arch=haswell", "default"))) void
graph_block_forward_sample(const GraphBlockShape& s, const GraphBlockParams& w, const float* x,
                           const float* adjacency, float* padded, float* out, float* scratch) {
  const int64_t n = s.nodes, t_len = s.steps, tp = s.padded_steps(), pad = s.pad();
  const int64_t cin = s.cin, cout = s.cout, g = s.hops * cin, window = s.taps * cout;
  float* gathered = scratch;                                         // [K][N*T, C_in]
  float* bias_term = gathered + n * t_len * g;                       // [N, C_out]
  float* colsum = bias_term + n * cout;                              // [K, N]
  float* buffer = padded != nullptr ? padded : colsum + s.hops * n;  // [N, T + 2p, C_out]
  gather(s, x, adjacency, gathered);
  column_sums(s, adjacency, colsum);
  for (int64_t v = 0; v < n; ++v)
    for (int64_t c = 0; c < cout; ++c) {
      float sum = 0.0f;
      for (int64_t k = 0; k < s.hops; ++k) sum += colsum[k * n + v] * w.graph_bias[k * cout + c];
      bias_term[v * cout + c] = sum;
    }
  // The graph part, ReLU(sum_k gathered_k W_k + bias term), into the middle of each node's
  // padded rows.
  for (int64_t v = 0; v < n; ++v) {
    float* rows = buffer + v * tp * cout;
    float* mid = rows + pad * cout;
    zero_pad_rows(s, rows);
    for (int64_t k = 0; k < s.hops; ++k) {
      const float* gk = gathered + (k * n + v) * t_len * cin;
      const float* wk = w.graph_weight + k * cin * cout;
      const bool last = k + 1 == s.hops;
      if (k == 0)
        sgemm_add(t_len, cout, cin, gk, cin, wk, cout, nullptr, mid, cout, bias_term + v * cout, 0,
                  last);
      else
        sgemm(t_len, cout, cin, gk, cin, wk, cout, nullptr, mid, cout, /*accumulate=*/true, last);
    }
  }
  // The temporal conv over each node's overlapping windows, with its bias, the residual and the
  // final ReLU.
  for (int64_t v = 0; v < n; ++v) {
    const float* windows = buffer + v * tp * cout;
    const float* xv = x + v * t_len * cin;
    float* ov = out + v * t_len * cout;
    if (w.residual_weight_t != nullptr) {
      sgemm(t_len, cout, cin, xv, cin, w.residual_weight_t, cout, w.residual_bias, ov, cout, false,
            false);
      sgemm_add(t_len, cout, window, windows, cout, w.temporal_weight, cout, w.temporal_bias, ov,
                cout, ov, cout, true);
    } else if (w.residual) {
      sgemm_add(t_len, cout, window, windows, cout, w.temporal_weight, cout, w.temporal_bias, ov,
                cout, xv, cin, true);
    } else {
      sgemm(t_len, cout, window, windows, cout, w.temporal_weight, cout, w.temporal_bias, ov, cout,
            false, true);
    }
  }
}

__attribute__((target_clones("avx512f", "arch=haswell", "default"))) void
graph_block_backward_sample(const GraphBlockShape& s, const GraphBlockParams& w, const float* x,
                            const float* adjacency, const float* padded, const float* out,
                            const float* d_out, float* dx, float* grads, float* scratch) {
  const int64_t n = s.nodes, t_len = s.steps, tp = s.padded_steps(), pad = s.pad();
  const int64_t cin = s.cin, cout = s.cout, g = s.hops * cin, window = s.taps * cout;
  const int64_t rows = n * t_len;
  const bool projected = w.residual_weight != nullptr;
  const GraphBlockGradLayout layout = graph_block_grad_layout(s, projected);
  float* d_padded = scratch;             // [N, T + 2p, C_out]
  float* ds = d_padded + n * tp * cout;  // [N*T, C_out] through the final ReLU
  float* du = ds + rows * cout;          // [N*T, C_out] through the graph ReLU
  float* gathered = du + rows * cout;    // [K][N*T, C_in]
  float* dg = gathered + rows * g;       // [K][N*T, C_in]
  float* colsum = dg + rows * g;         // [K, N]
  float* du_sum = colsum + s.hops * n;   // [N, C_out]

  // Through the final ReLU, into the padded layout of the forward's buffer.
  for (int64_t v = 0; v < n; ++v) {
    float* dp = d_padded + v * tp * cout;
    zero_pad_rows(s, dp);
    for (int64_t i = 0; i < t_len * cout; ++i) {
      const int64_t at = v * t_len * cout + i;
      const float d = out[at] > 0.0f ? d_out[at] : 0.0f;
      ds[at] = d;
      dp[pad * cout + i] = d;
    }
  }
  add_column_sums(grads + layout.temporal_bias, ds, rows, cout);
  if (projected) add_column_sums(grads + layout.residual_bias, ds, rows, cout);
  // Temporal weight: every padded row starts a window, whose output gradient sits p rows later
  // in d_padded (zero for the windows that straddle two nodes).
  sgemm_tn(window, cout, n * tp - 2 * pad, padded, cout, d_padded + pad * cout, cout,
           grads + layout.temporal_weight, cout, /*accumulate=*/true);
  // Temporal input: the windows of d_padded times the taps reversed and transposed, then
  // through the graph ReLU.
  for (int64_t v = 0; v < n; ++v)
    sgemm(t_len, cout, window, d_padded + v * tp * cout, cout, w.temporal_flipped, cout, nullptr,
          du + v * t_len * cout, cout, false, false);
  for (int64_t v = 0; v < n; ++v) {
    const float* mid = padded + (v * tp + pad) * cout;
    float* duv = du + v * t_len * cout;
    float* sum = du_sum + v * cout;
    std::fill(sum, sum + cout, 0.0f);
    for (int64_t t = 0; t < t_len; ++t)
      for (int64_t c = 0; c < cout; ++c) {
        const float d = mid[t * cout + c] > 0.0f ? duv[t * cout + c] : 0.0f;
        duv[t * cout + c] = d;
        sum[c] += d;
      }
  }
  // Graph bias (through the column sums) and the stacked hop weights.
  column_sums(s, adjacency, colsum);
  float* gb = grads + layout.graph_bias;
  for (int64_t k = 0; k < s.hops; ++k)
    for (int64_t v = 0; v < n; ++v) {
      const float cs = colsum[k * n + v];
      for (int64_t c = 0; c < cout; ++c) gb[k * cout + c] += cs * du_sum[v * cout + c];
    }
  gather(s, x, adjacency, gathered);
  for (int64_t k = 0; k < s.hops; ++k)
    sgemm_tn(cin, cout, rows, gathered + k * rows * cin, cin, du, cout,
             grads + layout.graph_weight + k * cin * cout, cout, true);
  if (projected)
    sgemm_tn(cout, cin, rows, ds, cout, x, cin, grads + layout.residual_weight, cin, true);
  if (dx == nullptr) return;
  // Input: the residual's part, then each hop's A_k (dU W_k^T).
  if (projected) {
    sgemm(rows, cin, cout, ds, cout, w.residual_weight, cin, nullptr, dx, cin, false, false);
  } else if (w.residual) {
    std::copy(ds, ds + rows * cout, dx);
  } else {
    std::fill(dx, dx + rows * cin, 0.0f);
  }
  for (int64_t k = 0; k < s.hops; ++k) {
    float* dgk = dg + k * rows * cin;
    sgemm(rows, cin, cout, du, cout, w.graph_weight_t + k * cout * cin, cin, nullptr, dgk, cin,
          false, false);
    // dx [V, T*C_in] += A_k [V, W] dg_k [W, T*C_in]
    sgemm(n, t_len * cin, n, adjacency + k * n * n, n, dgk, t_len * cin, nullptr, dx, t_len * cin,
          /*accumulate=*/true, false);
  }
}

}  // namespace gin::modules::detail
