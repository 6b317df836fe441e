#include "modules/detail/graph_block.h"

#include <torch/csrc/autograd/custom_function.h>

#include <vector>

#include "gin/error.h"
#include "modules/detail/graph_block_kernel.h"
#include "modules/detail/matmul.h"
#include "modules/detail/sgemm.h"

namespace gin::modules::detail {

namespace {

/// The kernel's view of a block call: shapes, and the weights made contiguous in its layouts
/// (held here for the call's duration).
struct Prepared {
  GraphBlockShape shape;
  GraphBlockParams params;
  std::vector<torch::Tensor> hold;

  const float* keep(const torch::Tensor& t) {
    hold.push_back(t.contiguous());
    return hold.back().data_ptr<float>();
  }
};

Prepared prepare(const torch::Tensor& x, const torch::Tensor& adjacency,
                 const torch::Tensor& graph_weight, const torch::Tensor& graph_bias,
                 const torch::Tensor& temporal_weight, const torch::Tensor& temporal_bias,
                 const torch::Tensor& residual_weight, const torch::Tensor& residual_bias,
                 bool residual, bool backward) {
  GIN_CHECK(sgemm_available(),
            "graph block kernel: the product kernels are off here (see kernels_available)");
  Prepared p;
  auto& s = p.shape;
  s.nodes = x.size(1);
  s.steps = x.size(2);
  s.cin = x.size(3);
  s.hops = graph_weight.size(0);
  s.cout = graph_weight.size(2);
  s.taps = temporal_weight.size(0);
  GIN_CHECK(
      adjacency.dim() == 4 && adjacency.size(0) == x.size(0) && adjacency.size(1) == s.hops &&
          adjacency.size(2) == s.nodes && adjacency.size(3) == s.nodes,
      "graph block kernel: adjacency " << adjacency.sizes() << " does not match x " << x.sizes());
  const bool projected = residual_weight.defined() && residual_weight.numel() > 0;
  GIN_CHECK(!residual || projected || s.cin == s.cout,
            "graph block kernel: an identity residual needs C_in == C_out");
  auto& w = p.params;
  w.graph_weight = p.keep(graph_weight);
  w.graph_bias = p.keep(graph_bias);
  w.temporal_weight = p.keep(temporal_weight);
  w.temporal_bias = p.keep(temporal_bias);
  w.residual = residual;
  if (projected) {
    w.residual_weight_t = p.keep(residual_weight.t());
    w.residual_bias = p.keep(residual_bias);
  }
  if (backward) {
    w.graph_weight_t = p.keep(graph_weight.transpose(1, 2));
    w.temporal_flipped = p.keep(temporal_weight.flip({0}).transpose(1, 2));
    if (projected) w.residual_weight = p.keep(residual_weight);
  }
  return p;
}

/// x [B, N, T, C_in] and adjacency [B, K, N, N], both contiguous -> [B, N, T, C_out]; fills
/// padded [B*N, T + 2p, C_out] when defined (the backward's tape).
torch::Tensor forward_impl(const Prepared& p, const torch::Tensor& x,
                           const torch::Tensor& adjacency, const torch::Tensor& padded) {
  const GraphBlockShape& s = p.shape;
  const int64_t b = x.size(0);
  const torch::Tensor out = torch::empty({b, s.nodes, s.steps, s.cout}, x.options());
  const float *xp = x.data_ptr<float>(), *ap = adjacency.data_ptr<float>();
  float* op = out.data_ptr<float>();
  float* pp = padded.defined() ? padded.data_ptr<float>() : nullptr;
  const int64_t x_size = s.nodes * s.steps * s.cin, out_size = s.nodes * s.steps * s.cout;
  const int64_t a_size = s.hops * s.nodes * s.nodes, p_size = s.nodes * s.padded_steps() * s.cout;
  // One sample per block: its whole block pass runs in the thread's scratch.
  for_row_blocks(b, 1, graph_block_forward_scratch(s, pp == nullptr),
                 [&](int64_t i, int64_t, std::vector<float>& scratch) {
                   graph_block_forward_sample(s, p.params, xp + i * x_size, ap + i * a_size,
                                              pp == nullptr ? nullptr : pp + i * p_size,
                                              op + i * out_size, scratch.data());
                 });
  return out;
}

using torch::autograd::AutogradContext;
using torch::autograd::tensor_list;

struct GraphBlockFunction : public torch::autograd::Function<GraphBlockFunction> {
  static torch::Tensor forward(AutogradContext* ctx, const torch::Tensor& x,
                               const torch::Tensor& adjacency, const torch::Tensor& graph_weight,
                               const torch::Tensor& graph_bias,
                               const torch::Tensor& temporal_weight,
                               const torch::Tensor& temporal_bias,
                               const torch::Tensor& residual_weight,
                               const torch::Tensor& residual_bias, bool residual) {
    const torch::Tensor xc = x.contiguous(), ac = adjacency.contiguous();
    const Prepared p = prepare(xc, ac, graph_weight, graph_bias, temporal_weight, temporal_bias,
                               residual_weight, residual_bias, residual, /*backward=*/false);
    const torch::Tensor padded = torch::empty(
        {xc.size(0) * p.shape.nodes, p.shape.padded_steps(), p.shape.cout}, x.options());
    const torch::Tensor out = forward_impl(p, xc, ac, padded);
    ctx->save_for_backward({xc, ac, graph_weight, graph_bias, temporal_weight, temporal_bias,
                            residual_weight, residual_bias, padded, out});
    ctx->saved_data["residual"] = residual;
    return out;
  }

  static tensor_list backward(AutogradContext* ctx, tensor_list grads) {
    const auto v = ctx->get_saved_variables();
    const torch::Tensor &x = v[0], &adjacency = v[1], &padded = v[8], &out = v[9];
    const bool residual = ctx->saved_data["residual"].toBool();
    const Prepared p = prepare(x, adjacency, v[2], v[3], v[4], v[5], v[6], v[7], residual,
                               /*backward=*/true);
    const GraphBlockShape& s = p.shape;
    const bool projected = p.params.residual_weight != nullptr;
    const GraphBlockGradLayout layout = graph_block_grad_layout(s, projected);
    const int64_t b = x.size(0);
    if (!grads[0].defined()) return tensor_list(9);
    const torch::Tensor d_out = grads[0].contiguous();
    // One partial sum of the weight gradients per thread, added in a fixed order below (a given
    // thread count always gives the same values).
    const int threads = at::get_num_threads();
    const torch::Tensor parts = torch::zeros({threads, layout.total}, x.options());
    const torch::Tensor dx = ctx->needs_input_grad(0) ? torch::empty_like(x) : torch::Tensor();
    const float *xp = x.data_ptr<float>(), *ap = adjacency.data_ptr<float>();
    const float *pp = padded.data_ptr<float>(), *op = out.data_ptr<float>();
    const float* dop = d_out.data_ptr<float>();
    float* dxp = dx.defined() ? dx.data_ptr<float>() : nullptr;
    float* partp = parts.data_ptr<float>();
    const int64_t x_size = s.nodes * s.steps * s.cin, out_size = s.nodes * s.steps * s.cout;
    const int64_t a_size = s.hops * s.nodes * s.nodes, p_size = s.nodes * s.padded_steps() * s.cout;
    for_row_blocks(b, 1, graph_block_backward_scratch(s),
                   [&](int64_t i, int64_t, std::vector<float>& scratch) {
                     graph_block_backward_sample(
                         s, p.params, xp + i * x_size, ap + i * a_size, pp + i * p_size,
                         op + i * out_size, dop + i * out_size,
                         dxp == nullptr ? nullptr : dxp + i * x_size,
                         partp + at::get_thread_num() * layout.total, scratch.data());
                   });
    const torch::Tensor total = parts.sum(0);
    auto slice = [&](int64_t offset, torch::IntArrayRef sizes) {
      int64_t count = 1;
      for (int64_t d : sizes) count *= d;
      return total.narrow(0, offset, count).view(sizes);
    };
    return {dx,
            torch::Tensor(),
            slice(layout.graph_weight, {s.hops, s.cin, s.cout}),
            slice(layout.graph_bias, {s.hops, s.cout}),
            slice(layout.temporal_weight, {s.taps, s.cout, s.cout}),
            slice(layout.temporal_bias, {s.cout}),
            projected ? slice(layout.residual_weight, {s.cout, s.cin}) : torch::Tensor(),
            projected ? slice(layout.residual_bias, {s.cout}) : torch::Tensor(),
            torch::Tensor()};
  }
};

}  // namespace

torch::Tensor graph_block_forward(const torch::Tensor& x, const torch::Tensor& adjacency,
                                  const GraphBlockWeights& w) {
  const torch::Tensor xc = x.contiguous(), ac = adjacency.contiguous();
  const Prepared p = prepare(xc, ac, w.graph_weight, w.graph_bias, w.temporal_weight,
                             w.temporal_bias, w.residual_weight, w.residual_bias, w.residual,
                             /*backward=*/false);
  return forward_impl(p, xc, ac, torch::Tensor());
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
