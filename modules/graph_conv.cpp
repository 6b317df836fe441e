#include "modules/graph_conv.h"

#include <cmath>

#include "gin/error.h"
#include "modules/detail/graph_block.h"
#include "modules/detail/matmul.h"

namespace gin::modules {

namespace {
/// PyTorch's default conv/linear initialisation: U(-1/sqrt(fan_in), 1/sqrt(fan_in)).
torch::Tensor uniform_fan_in(torch::IntArrayRef shape, int64_t fan_in) {
  const double bound = 1.0 / std::sqrt(static_cast<double>(fan_in));
  return torch::empty(shape).uniform_(-bound, bound);
}
}  // namespace

GraphConvBlockImpl::GraphConvBlockImpl(const GraphConvBlockOptions& options_) : options(options_) {
  reset();
}

void GraphConvBlockImpl::reset() {
  const int64_t cin = options.in_channels(), cout = options.out_channels();
  const int64_t k = options.hops() + 1, kt = options.temporal_kernel();
  GIN_CHECK(cin > 0 && cout > 0,
            "GraphConvBlock: channels must be positive, got " << cin << " -> " << cout);
  GIN_CHECK(options.hops() >= 0, "GraphConvBlock: hops must be >= 0, got " << options.hops());
  GIN_CHECK(kt > 0 && kt % 2 == 1, "GraphConvBlock: temporal_kernel must be odd, got " << kt);
  // The reference's 1x1 conv has fan-in C_in for each of its (L+1)*C_out outputs.
  graph_weight = register_parameter("graph_weight", uniform_fan_in({k, cin, cout}, cin));
  graph_bias = register_parameter("graph_bias", uniform_fan_in({k, cout}, cin));
  temporal_weight =
      register_parameter("temporal_weight", uniform_fan_in({kt, cout, cout}, kt * cout));
  temporal_bias = register_parameter("temporal_bias", uniform_fan_in({cout}, kt * cout));
  residual_projection = nullptr;
  if (options.residual() && cin != cout)
    residual_projection = register_module("residual_projection", torch::nn::Linear(cin, cout));
}

namespace {
/// The block's parameters for detail::graph_block_* (the kernel form of forward_node_major).
detail::GraphBlockWeights kernel_weights(const GraphConvBlockImpl& block) {
  detail::GraphBlockWeights w;
  w.graph_weight = block.graph_weight;
  w.graph_bias = block.graph_bias;
  w.temporal_weight = block.temporal_weight;
  w.temporal_bias = block.temporal_bias;
  if (block.residual_projection) {
    w.residual_weight = block.residual_projection->weight;
    w.residual_bias = block.residual_projection->bias;
  }
  w.residual = block.options.residual();
  return w;
}

void check_adjacency(const torch::Tensor& adjacency, int64_t b, int64_t k, int64_t n) {
  GIN_CHECK(adjacency.dim() == 4 && adjacency.size(0) == b && adjacency.size(1) == k &&
                adjacency.size(2) == n && adjacency.size(3) == n,
            "GraphConvBlock: adjacency must be [" << b << ", " << k << ", " << n << ", " << n
                                                  << "], got " << adjacency.sizes());
}
}  // namespace

torch::Tensor GraphConvBlockImpl::forward(const torch::Tensor& x, const torch::Tensor& adjacency) {
  const int64_t cin = options.in_channels(), cout = options.out_channels();
  const int64_t k = options.hops() + 1, kt = options.temporal_kernel(), pad = kt / 2;
  GIN_CHECK(x.dim() == 4 && x.size(1) == cin,
            "GraphConvBlock: x must be [B, " << cin << ", T, N], got " << x.sizes());
  const int64_t b = x.size(0), t = x.size(2), n = x.size(3);
  check_adjacency(adjacency, b, k, n);
  // The parameters are stored for the matrix-product form; conv2d wants [out, in, kh, kw].
  const torch::Tensor w1 = graph_weight.permute({0, 2, 1}).reshape({k * cout, cin, 1, 1});
  const torch::Tensor y = torch::conv2d(x, w1, graph_bias.reshape({k * cout}));
  const torch::Tensor g =
      torch::relu(torch::einsum("bkctv,bkvw->bctw", {y.view({b, k, cout, t, n}), adjacency}));
  const torch::Tensor wt = temporal_weight.permute({2, 1, 0}).unsqueeze(3);  // [out, in, kt, 1]
  const torch::Tensor temporal = torch::conv2d(g, wt, temporal_bias, 1, {pad, 0});
  if (!options.residual()) return torch::relu(temporal);
  if (!residual_projection) return torch::relu(temporal + x);
  const torch::Tensor residual = torch::conv2d(
      x, residual_projection->weight.view({cout, cin, 1, 1}), residual_projection->bias);
  return torch::relu(temporal + residual);
}

torch::Tensor GraphConvBlockImpl::forward_node_major(const torch::Tensor& x,
                                                     const torch::Tensor& adjacency) {
  const int64_t cin = options.in_channels(), cout = options.out_channels();
  const int64_t k = options.hops() + 1, kt = options.temporal_kernel(), pad = kt / 2;
  GIN_CHECK(x.dim() == 4 && x.size(3) == cin,
            "GraphConvBlock: x must be [B, N, T, " << cin << "], got " << x.sizes());
  const int64_t b = x.size(0), n = x.size(1), t = x.size(2);
  check_adjacency(adjacency, b, k, n);
  const torch::Tensor xc = x.contiguous();
  // The accelerated implementation where the kernels serve x: plain without autograd, else one
  // autograd node. Elsewhere (no kernels, a TorchScript trace) the torch operators below.
  if (detail::kernels_available(xc)) {
    if (!torch::GradMode::is_enabled())
      return detail::graph_block_forward(xc, adjacency, kernel_weights(*this));
    return detail::graph_block_autograd(xc, adjacency.contiguous(), kernel_weights(*this));
  }
  const torch::Tensor x_nodes = xc.view({b, n, t * cin});
  const torch::Tensor a_t = adjacency.transpose(2, 3);  // [B, K, W, V]

  // Graph product first (on C_in channels), then the per-hop 1x1 conv, summed over hops:
  // out_w = sum_k W_k^T (sum_v A_k[v, w] x_v) + sum_k b_k colsum_k(w).
  torch::Tensor graph;
  for (int64_t hop = 0; hop < k; ++hop) {
    const torch::Tensor gathered = torch::bmm(a_t.select(1, hop), x_nodes);  // [B, W, T*C_in]
    const torch::Tensor flat = gathered.view({b * n * t, cin});
    if (hop == 0)
      graph = torch::mm(flat, graph_weight[0]);
    else
      graph = graph.addmm(flat, graph_weight[hop]);
  }
  const torch::Tensor colsum = adjacency.sum(2).transpose(1, 2);            // [B, W, K]
  const torch::Tensor graph_bias_term = torch::matmul(colsum, graph_bias);  // [B, W, C_out]
  graph = torch::relu(graph.view({b, n, t, cout}) + graph_bias_term.unsqueeze(2));

  // Temporal conv as one product with the kt frames of each window side by side: the padded
  // [B*N, T+2p, C] buffer unfolded to [B*N*T, kt*C] (a small copy at the batch sizes this form
  // is used for) times [kt*C, C_out]. Measured at batch 1, 64 channels: 120 us against 148 us
  // for kt shifted products.
  const torch::Tensor padded =
      torch::constant_pad_nd(graph.view({b * n, t, cout}), {0, 0, pad, pad});
  const torch::Tensor windows =
      padded.unfold(1, kt, 1).transpose(2, 3).reshape({b * n * t, kt * cout});  // [rows, kt*C]
  const torch::Tensor temporal_valid =
      torch::addmm(temporal_bias, windows, temporal_weight.reshape({kt * cout, cout}))
          .view({b, n, t, cout});
  if (!options.residual()) return torch::relu(temporal_valid).contiguous();
  const torch::Tensor residual = residual_projection ? residual_projection->forward(xc) : xc;
  return torch::relu(temporal_valid + residual).contiguous();
}

}  // namespace gin::modules
