#include "modules/detail/graph_block.h"

#include <torch/csrc/autograd/custom_function.h>

#include "modules/detail/matmul.h"

namespace gin::modules::detail {

namespace {

/// What the backward needs from the forward.
struct Tape {
  torch::Tensor gathered;  ///< [K, B, N*T, C_in]: A_k^T X per hop, rows (w, t)
  torch::Tensor colsum;    ///< [B*N, K]: column sums of the hop matrices (the bias term)
  torch::Tensor padded;    ///< [B*N, T + 2p, C_out]: ReLU(graph) with p zero rows each side
  torch::Tensor out;       ///< [B, N, T, C_out]
};

/// The overlapping temporal windows of a padded [G, T + 2p, C] buffer: [G, T, kt*C].
torch::Tensor windows_of(const torch::Tensor& padded, int64_t t, int64_t kt) {
  const int64_t c = padded.size(2);
  return padded.as_strided({padded.size(0), t, kt * c}, {padded.size(1) * c, c, 1},
                           padded.storage_offset());
}

torch::Tensor forward_impl(const torch::Tensor& x, const torch::Tensor& adjacency,
                           const GraphBlockWeights& w, Tape* tape) {
  const int64_t b = x.size(0), n = x.size(1), t = x.size(2), cin = x.size(3);
  const int64_t k = w.graph_weight.size(0), cout = w.graph_weight.size(2);
  const int64_t kt = w.temporal_weight.size(0), pad = kt / 2, rows = b * n * t;
  const torch::Tensor a_t = adjacency.transpose(2, 3).contiguous();  // [B, K, W, V]
  const torch::Tensor x_nodes = x.view({b, n, t * cin});
  // Hop products into a hop-major buffer, so that each hop's rows form one [rows, C_in] matrix.
  const torch::Tensor gathered = torch::empty({k, b, n * t, cin}, x.options());
  for (int64_t hop = 0; hop < k; ++hop)
    bmm_into(gathered[hop].view({b, n, t * cin}), a_t.select(1, hop), x_nodes);
  const torch::Tensor colsum = adjacency.sum(2).transpose(1, 2).reshape({b * n, k});
  const torch::Tensor bias_term = torch::mm(colsum, w.graph_bias);  // [B*N, C_out]
  // The per-hop 1x1 convs summed straight into the middle of the zero-padded sequence buffer:
  // the first adds the bias term (one row per node), the last applies the ReLU.
  torch::Tensor padded = torch::empty({b * n, t + 2 * pad, cout}, x.options());
  if (pad > 0) {
    padded.narrow(1, 0, pad).zero_();
    padded.narrow(1, pad + t, pad).zero_();
  }
  const torch::Tensor middle = padded.narrow(1, pad, t);
  for (int64_t hop = 0; hop < k; ++hop)
    batched_matmul_into(middle, gathered[hop].view({b * n, t, cin}), w.graph_weight[hop],
                        torch::Tensor(), /*accumulate=*/hop > 0, /*relu=*/hop + 1 == k,
                        hop == 0 ? bias_term.view({b * n, 1, cout}).expand({b * n, t, cout})
                                 : torch::Tensor());
  // The temporal conv over the windows of the padded buffer, with its bias, the residual (the
  // input itself, or its projection computed first into out) and the final ReLU.
  const torch::Tensor out = torch::empty({b, n, t, cout}, x.options());
  const torch::Tensor out_groups = out.view({b * n, t, cout});
  const bool projected = w.residual && w.residual_weight.defined();
  if (projected)
    matmul_into(out.view({rows, cout}), x.view({rows, cin}), w.residual_weight.t(),
                w.residual_bias);
  batched_matmul_into(out_groups, windows_of(padded, t, kt),
                      w.temporal_weight.view({kt * cout, cout}), w.temporal_bias,
                      /*accumulate=*/projected, /*relu=*/true,
                      w.residual && !projected ? x.view({b * n, t, cin}) : torch::Tensor());
  if (tape != nullptr) *tape = {gathered, colsum, padded, out};
  return out;
}

using torch::autograd::AutogradContext;
using torch::autograd::tensor_list;

/// The residual projection's weight gradient dS^T X, [C_out, C_in].
torch::Tensor residual_gradients(const torch::Tensor& ds_rows, const torch::Tensor& x_rows) {
  const torch::Tensor dw = torch::empty({ds_rows.size(1), x_rows.size(1)}, ds_rows.options());
  matmul_tn_into(dw, ds_rows, x_rows);
  return dw;
}

struct GraphBlockFunction : public torch::autograd::Function<GraphBlockFunction> {
  static torch::Tensor forward(AutogradContext* ctx, const torch::Tensor& x,
                               const torch::Tensor& adjacency, const torch::Tensor& graph_weight,
                               const torch::Tensor& graph_bias,
                               const torch::Tensor& temporal_weight,
                               const torch::Tensor& temporal_bias,
                               const torch::Tensor& residual_weight,
                               const torch::Tensor& residual_bias, bool residual) {
    const bool projected = residual_weight.numel() > 0;
    const GraphBlockWeights w{graph_weight,
                              graph_bias,
                              temporal_weight,
                              temporal_bias,
                              projected ? residual_weight : torch::Tensor(),
                              projected ? residual_bias : torch::Tensor(),
                              residual};
    Tape tape;
    const torch::Tensor out = forward_impl(x, adjacency, w, &tape);
    ctx->save_for_backward({x, adjacency, graph_weight, temporal_weight, residual_weight,
                            tape.gathered, tape.colsum, tape.padded, out});
    ctx->saved_data["residual"] = residual;
    ctx->saved_data["projected"] = projected;
    return out;
  }

  static tensor_list backward(AutogradContext* ctx, tensor_list grads) {
    const auto s = ctx->get_saved_variables();
    const torch::Tensor &x = s[0], &adjacency = s[1], &graph_weight = s[2];
    const torch::Tensor &temporal_weight = s[3], &residual_weight = s[4];
    const torch::Tensor &gathered = s[5], &colsum = s[6], &padded = s[7], &out = s[8];
    const bool residual = ctx->saved_data["residual"].toBool();
    const bool projected = ctx->saved_data["projected"].toBool();
    const int64_t b = x.size(0), n = x.size(1), t = x.size(2), cin = x.size(3);
    const int64_t k = graph_weight.size(0), cout = graph_weight.size(2);
    const int64_t kt = temporal_weight.size(0), pad = kt / 2, rows = b * n * t;
    const int64_t padded_rows = b * n * (t + 2 * pad);

    // Through the final ReLU, into a zero-padded buffer laid out as the forward's.
    torch::Tensor d_padded = torch::empty({b * n, t + 2 * pad, cout}, x.options());
    if (pad > 0) {
      d_padded.narrow(1, 0, pad).zero_();
      d_padded.narrow(1, pad + t, pad).zero_();
    }
    torch::Tensor ds = d_padded.narrow(1, pad, t);
    torch::threshold_backward_out(ds, grads[0].contiguous().view({b * n, t, cout}),
                                  out.view({b * n, t, cout}), 0.0);
    const torch::Tensor d_temporal_bias = ds.sum(torch::IntArrayRef{0, 1});
    // Row-major [rows, C_out] copy only for the residual projection's products.
    const torch::Tensor ds_rows =
        projected ? ds.contiguous().view({rows, cout}) : torch::Tensor();

    // Temporal weight: every padded row r of the forward buffer starts a window; its output
    // gradient sits p rows later in d_padded (zero for the rows between sequences).
    const torch::Tensor all_windows =
        padded.as_strided({padded_rows - 2 * pad, kt * cout}, {cout, 1});
    const torch::Tensor shifted_ds =
        d_padded.as_strided({padded_rows - 2 * pad, cout}, {cout, 1}, pad * cout);
    const torch::Tensor d_temporal_weight = torch::empty({kt * cout, cout}, x.options());
    matmul_tn_into(d_temporal_weight, all_windows, shifted_ds);

    // Temporal input: the windows of d_padded times the taps reversed and transposed, then
    // through the graph ReLU.
    const torch::Tensor flipped =
        temporal_weight.flip({0}).transpose(1, 2).reshape({kt * cout, cout});
    torch::Tensor du = torch::empty({b * n, t, cout}, x.options());
    batched_matmul_into(du, windows_of(d_padded, t, kt), flipped, torch::Tensor());
    torch::threshold_backward_out(du, du, padded.narrow(1, pad, t), 0.0);
    const torch::Tensor du_rows = du.view({rows, cout});

    // Graph bias (through the column sums) and the per-hop 1x1 weights.
    const torch::Tensor d_graph_bias = torch::mm(colsum.t(), du.sum(1));  // [K, C_out]
    const torch::Tensor d_graph_weight = torch::empty({k, cin, cout}, x.options());
    for (int64_t hop = 0; hop < k; ++hop)
      matmul_tn_into(d_graph_weight[hop], gathered[hop].view({rows, cin}), du_rows);

    // Input (unless it needs none, as the first block's features): residual part, then each
    // hop's A_k (dU W_k^T) added per sample.
    torch::Tensor dx;
    if (!ctx->needs_input_grad(0))
      return {dx, torch::Tensor(), d_graph_weight, d_graph_bias,
              d_temporal_weight.view({kt, cout, cout}), d_temporal_bias,
              projected ? residual_gradients(ds_rows, x.view({rows, cin})) : torch::Tensor(),
              projected ? d_temporal_bias.clone() : torch::Tensor(), torch::Tensor()};
    dx = torch::empty({b, n, t, cin}, x.options());
    const torch::Tensor dx_rows = dx.view({rows, cin});
    torch::Tensor d_residual_weight, d_residual_bias;
    if (residual && projected) {
      matmul_into(dx_rows, ds_rows, residual_weight, torch::Tensor());
      d_residual_weight = residual_gradients(ds_rows, x.view({rows, cin}));
      d_residual_bias = d_temporal_bias.clone();
    } else if (residual) {
      dx.view({b * n, t, cin}).copy_(ds);
    } else {
      dx_rows.zero_();
    }
    const torch::Tensor dg = torch::empty({rows, cin}, x.options());
    for (int64_t hop = 0; hop < k; ++hop) {
      matmul_into(dg, du_rows, graph_weight[hop].t(), torch::Tensor());
      bmm_into(dx.view({b, n, t * cin}), adjacency.select(1, hop), dg.view({b, n, t * cin}),
               /*accumulate=*/true);
    }
    return {dx,
            torch::Tensor(),
            d_graph_weight,
            d_graph_bias,
            d_temporal_weight.view({kt, cout, cout}),
            d_temporal_bias,
            d_residual_weight,
            d_residual_bias,
            torch::Tensor()};
  }
};

}  // namespace

torch::Tensor graph_block_forward(const torch::Tensor& x, const torch::Tensor& adjacency,
                                  const GraphBlockWeights& w) {
  return forward_impl(x, adjacency, w, nullptr);
}

torch::Tensor graph_block_autograd(const torch::Tensor& x, const torch::Tensor& adjacency,
                                   const GraphBlockWeights& w) {
  // LibTorch 1.13's custom functions take no undefined tensor: an empty one stands for "none".
  const torch::Tensor none = torch::empty({0}, x.options());
  const bool projected = w.residual_weight.defined();
  return GraphBlockFunction::apply(x, adjacency, w.graph_weight, w.graph_bias, w.temporal_weight,
                                   w.temporal_bias, projected ? w.residual_weight : none,
                                   projected ? w.residual_bias : none, w.residual);
}

}  // namespace gin::modules::detail
