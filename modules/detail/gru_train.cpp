#include "modules/detail/gru_train.h"

#include <ATen/Parallel.h>
#include <torch/csrc/autograd/custom_function.h>
#include <torch/csrc/jit/frontend/tracer.h>

#include <string>
#include <vector>

#include "gin/error.h"
#include "modules/detail/gru_gates.h"
#include "modules/detail/matmul.h"
#include "modules/detail/sgemm.h"

namespace gin::modules::detail {

namespace {

using torch::autograd::AutogradContext;

/// Rows per parallel task of a step (whole 6-row tiles of the product kernel).
constexpr int64_t kRowsPerTask = 96;
using torch::autograd::tensor_list;

/// One GRU step h' = cell(gx, h) with gx the step's input projection (b_ih included).
struct GruCell : public torch::autograd::Function<GruCell> {
  static torch::Tensor forward(AutogradContext* ctx, const torch::Tensor& gx,
                               const torch::Tensor& h, const torch::Tensor& w_hh,
                               const torch::Tensor& b_hh) {
    const int64_t batch = h.size(0), hidden = h.size(1);
    const torch::Tensor gxc = gx.stride(1) == 1 ? gx : gx.contiguous();
    const torch::Tensor hc = h.contiguous();
    const torch::Tensor bc = b_hh.contiguous();
    const torch::Tensor w_hh_t = w_hh.t().contiguous();  // [H, 3H]
    const torch::Tensor gh = torch::empty({batch, 3 * hidden}, h.options());  // h W_hh^T
    const torch::Tensor out = torch::empty({batch, hidden}, h.options());
    const torch::Tensor saved = torch::empty({batch, 4 * hidden}, h.options());
    const float *gxp = gxc.data_ptr<float>(), *hp = hc.data_ptr<float>();
    const float *wp = w_hh_t.data_ptr<float>(), *bp = bc.data_ptr<float>();
    float *ghp = gh.data_ptr<float>(), *outp = out.data_ptr<float>(), *sp = saved.data_ptr<float>();
    const int64_t gx_stride = gxc.stride(0);
    // Each task: the recurrent product of its rows, then their gates while still in cache.
    at::parallel_for(0, batch, kRowsPerTask, [&](int64_t begin, int64_t end) {
      sgemm(end - begin, 3 * hidden, hidden, hp + begin * hidden, hidden, wp, 3 * hidden, nullptr,
            ghp + begin * 3 * hidden, 3 * hidden, false, false);
      gru_gates_train(gxp + begin * gx_stride, gx_stride, ghp + begin * 3 * hidden, bp,
                      hp + begin * hidden, outp + begin * hidden, sp + begin * 4 * hidden,
                      end - begin, hidden);
    });
    ctx->save_for_backward({hc, w_hh, saved});
    return out;
  }

  static tensor_list backward(AutogradContext* ctx, tensor_list grads) {
    const auto saved_tensors = ctx->get_saved_variables();
    const torch::Tensor& hc = saved_tensors[0];
    const torch::Tensor w_hh = saved_tensors[1].contiguous();
    const torch::Tensor& saved = saved_tensors[2];
    const int64_t batch = hc.size(0), hidden = hc.size(1);
    if (!grads[0].defined()) return {torch::Tensor(), torch::Tensor(), torch::Tensor(), torch::Tensor()};
    const torch::Tensor dh = grads[0].contiguous();
    const torch::Tensor dgx = torch::empty({batch, 3 * hidden}, hc.options());
    const torch::Tensor dgh = torch::empty({batch, 3 * hidden}, hc.options());
    const torch::Tensor dh_prev = torch::empty({batch, hidden}, hc.options());
    const float *dhp = dh.data_ptr<float>(), *sp = saved.data_ptr<float>();
    const float *hp = hc.data_ptr<float>(), *wp = w_hh.data_ptr<float>();
    float *dgxp = dgx.data_ptr<float>(), *dghp = dgh.data_ptr<float>();
    float* dhpp = dh_prev.data_ptr<float>();
    // Each task: its rows' gate gradients, then dh_prev = dh * z + dgh W_hh for them.
    at::parallel_for(0, batch, kRowsPerTask, [&](int64_t begin, int64_t end) {
      gru_gates_backward(dhp + begin * hidden, sp + begin * 4 * hidden, hp + begin * hidden,
                         dgxp + begin * 3 * hidden, dghp + begin * 3 * hidden,
                         dhpp + begin * hidden, end - begin, hidden);
      sgemm(end - begin, hidden, 3 * hidden, dghp + begin * 3 * hidden, 3 * hidden, wp, hidden,
            nullptr, dhpp + begin * hidden, hidden, /*accumulate=*/true, false);
    });
    const torch::Tensor dw = torch::empty({3 * hidden, hidden}, hc.options());
    matmul_tn_into(dw, dgh, hc);  // dgh^T h
    return {dgx, dh_prev, dw, dgh.sum(0)};
  }
};

struct LayerWeights {
  torch::Tensor w_ih, w_hh, b_ih, b_hh;
};

LayerWeights layer_weights(torch::nn::GRUImpl& gru, int64_t layer) {
  const std::string l = std::to_string(layer);
  const auto params = gru.named_parameters(/*recurse=*/false);
  auto get = [&params](const std::string& name) {
    const torch::Tensor* p = params.find(name);
    GIN_CHECK(p != nullptr, "training GRU: no parameter " << name);
    return *p;
  };
  return {get("weight_ih_l" + l), get("weight_hh_l" + l), get("bias_ih_l" + l),
          get("bias_hh_l" + l)};
}

}  // namespace

bool can_use_training_gru(const torch::nn::GRUImpl& gru, const torch::Tensor& x) {
  return torch::GradMode::is_enabled() && !torch::jit::tracer::isTracing() &&
         x.device().is_cpu() && x.scalar_type() == torch::kFloat && sgemm_available() &&
         gru.options.bias() && !gru.options.bidirectional() && gru.options.dropout() == 0.0 &&
         gru.options.batch_first();
}

std::tuple<torch::Tensor, torch::Tensor> gru_train_forward(torch::nn::GRUImpl& gru,
                                                           const torch::Tensor& x,
                                                           const torch::Tensor& h0) {
  const int64_t layers = gru.options.num_layers(), hidden = gru.options.hidden_size();
  GIN_CHECK(x.dim() == 3, "training GRU: x must be [B, T, In], got " << x.sizes());
  const int64_t batch = x.size(0), steps = x.size(1);
  GIN_CHECK(!h0.defined() || (h0.dim() == 3 && h0.size(0) == layers && h0.size(1) == batch &&
                              h0.size(2) == hidden),
            "training GRU: h0 must be [" << layers << ", " << batch << ", " << hidden << "], got "
                                         << h0.sizes());
  std::vector<torch::Tensor> initial =
      h0.defined() ? h0.unbind(0)
                   : std::vector<torch::Tensor>(layers, torch::zeros({batch, hidden}, x.options()));
  torch::Tensor sequence = x;
  std::vector<torch::Tensor> finals;
  finals.reserve(layers);
  for (int64_t l = 0; l < layers; ++l) {
    const LayerWeights w = layer_weights(gru, l);
    const torch::Tensor gx = linear(sequence, w.w_ih, w.b_ih);  // [B, T, 3H]
    const std::vector<torch::Tensor> gx_steps = gx.unbind(1);
    std::vector<torch::Tensor> outputs;
    outputs.reserve(steps);
    torch::Tensor h = initial[l];
    for (int64_t t = 0; t < steps; ++t) {
      h = GruCell::apply(gx_steps[t], h, w.w_hh, w.b_hh);
      outputs.push_back(h);
    }
    finals.push_back(h);
    sequence = torch::stack(outputs, 1);
  }
  return {sequence, torch::stack(finals, 0)};
}

torch::Tensor gru_train_step(torch::nn::GRUImpl& gru, const torch::Tensor& input,
                             std::vector<torch::Tensor>& states) {
  const int64_t layers = gru.options.num_layers();
  GIN_CHECK(input.dim() == 2 && static_cast<int64_t>(states.size()) == layers,
            "training GRU step: input [B, In] and " << layers << " states expected, got "
                                                    << input.sizes() << " and " << states.size());
  torch::Tensor layer_input = input;
  for (int64_t l = 0; l < layers; ++l) {
    const LayerWeights w = layer_weights(gru, l);
    states[l] = GruCell::apply(linear(layer_input, w.w_ih, w.b_ih), states[l], w.w_hh, w.b_hh);
    layer_input = states[l];
  }
  return layer_input;
}

}  // namespace gin::modules::detail
