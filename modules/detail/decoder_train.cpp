#include "modules/detail/decoder_train.h"

#include <torch/csrc/autograd/custom_function.h>

#include <string>
#include <vector>

#include "gin/error.h"
#include "modules/detail/decoder_kernel.h"
#include "modules/detail/gru_train.h"
#include "modules/detail/matmul.h"

namespace gin::modules::detail {

namespace {

using torch::autograd::AutogradContext;
using torch::autograd::tensor_list;

/// Rows per block: whole 6-row tiles of the product kernel; a block's states, gates and scratch
/// for one step stay in the first-level cache.
constexpr int64_t kBlockRows = 48;

/// The weights in the node's order: per layer w_ih, w_hh, b_ih, b_hh; then the output layer's.
std::vector<torch::Tensor> rollout_weights(torch::nn::GRUImpl& gru, torch::nn::LinearImpl& output) {
  const auto params = gru.named_parameters(/*recurse=*/false);
  std::vector<torch::Tensor> w;
  for (int64_t l = 0; l < gru.options.num_layers(); ++l) {
    const std::string s = std::to_string(l);
    for (const char* name : {"weight_ih_l", "weight_hh_l", "bias_ih_l", "bias_hh_l"}) {
      const torch::Tensor* p = params.find(name + s);
      GIN_CHECK(p != nullptr, "training decoder: no GRU parameter " << name << s);
      w.push_back(*p);
    }
  }
  w.push_back(output.weight);
  w.push_back(output.bias);
  return w;
}

const float* optional_data(const torch::Tensor& t) {
  return t.numel() == 0 ? nullptr : t.data_ptr<float>();
}

/// The tensors behind a DecoderRollout: inputs made contiguous, weights and their transposes,
/// and the tapes (allocated by the forward, saved for the backward).
struct RolloutTensors {
  torch::Tensor hidden, first, teacher, use_truth, dropout;
  std::vector<torch::Tensor> weights;     // contiguous, node order
  std::vector<torch::Tensor> transposed;  // per layer w_ih^T, w_hh^T
  torch::Tensor inputs, features, out;
  std::vector<torch::Tensor> states, gates;  // per layer

  DecoderRollout view(int64_t steps) const {
    DecoderRollout r;
    r.rows = hidden.size(1);
    r.steps = steps;
    r.hidden = hidden.size(2);
    r.dim = first.size(1);
    const int64_t layers = hidden.size(0);
    for (int64_t l = 0; l < layers; ++l) {
      DecoderLayer layer;
      layer.in = weights[4 * l].size(1);
      layer.w_ih = weights[4 * l].data_ptr<float>();
      layer.w_hh = weights[4 * l + 1].data_ptr<float>();
      layer.b_ih = weights[4 * l + 2].data_ptr<float>();
      layer.b_hh = weights[4 * l + 3].data_ptr<float>();
      layer.w_ih_t = transposed[2 * l].data_ptr<float>();
      layer.w_hh_t = transposed[2 * l + 1].data_ptr<float>();
      layer.states = states[l].data_ptr<float>();
      layer.gates = gates[l].data_ptr<float>();
      r.layers.push_back(layer);
    }
    r.w_out = weights[4 * layers].data_ptr<float>();
    r.b_out = weights[4 * layers + 1].data_ptr<float>();
    r.initial = hidden.data_ptr<float>();
    r.first_input = first.data_ptr<float>();
    r.teacher = optional_data(teacher);
    r.use_truth = optional_data(use_truth);
    r.dropout = optional_data(dropout);
    r.inputs = inputs.data_ptr<float>();
    r.features = features.data_ptr<float>();
    r.out = out.data_ptr<float>();
    return r;
  }
};

RolloutTensors prepare(const torch::Tensor& hidden, const torch::Tensor& first,
                       const torch::Tensor& teacher, const torch::Tensor& use_truth,
                       const torch::Tensor& dropout, torch::TensorList weights) {
  RolloutTensors t;
  t.hidden = hidden.contiguous();
  t.first = first.contiguous();
  t.teacher = teacher.contiguous();
  t.use_truth = use_truth.contiguous();
  t.dropout = dropout.contiguous();
  const int64_t layers = hidden.size(0);
  for (const torch::Tensor& w : weights) t.weights.push_back(w.contiguous());
  for (int64_t l = 0; l < layers; ++l) {
    t.transposed.push_back(t.weights[4 * l].t().contiguous());
    t.transposed.push_back(t.weights[4 * l + 1].t().contiguous());
  }
  return t;
}

struct DecoderFunction : public torch::autograd::Function<DecoderFunction> {
  static torch::Tensor forward(AutogradContext* ctx, const torch::Tensor& hidden,
                               const torch::Tensor& first, const torch::Tensor& teacher,
                               const torch::Tensor& use_truth, const torch::Tensor& dropout,
                               torch::TensorList weights, int64_t steps) {
    RolloutTensors t = prepare(hidden, first, teacher, use_truth, dropout, weights);
    const int64_t rows = hidden.size(1), h = hidden.size(2), dim = first.size(1);
    const auto opts = hidden.options();
    t.inputs = torch::empty({rows, steps, dim}, opts);
    t.features = torch::empty({rows, steps, h}, opts);
    t.out = torch::empty({rows, steps, dim}, opts);
    for (int64_t l = 0; l < hidden.size(0); ++l) {
      t.states.push_back(torch::empty({rows, steps, h}, opts));
      t.gates.push_back(torch::empty({rows, steps, 4 * h}, opts));
    }
    const DecoderRollout r = t.view(steps);
    for_row_blocks(rows, kBlockRows, decoder_scratch_floats(r, 1),
                   [&](int64_t r0, int64_t n, std::vector<float>& scratch) {
                     decoder_forward_rows(r, r0, n, scratch.data());
                   });
    std::vector<torch::Tensor> saved = {t.hidden, t.first, t.teacher, t.use_truth, t.dropout,
                                        t.inputs, t.features};
    saved.insert(saved.end(), t.weights.begin(), t.weights.end());
    saved.insert(saved.end(), t.transposed.begin(), t.transposed.end());
    saved.insert(saved.end(), t.states.begin(), t.states.end());
    saved.insert(saved.end(), t.gates.begin(), t.gates.end());
    ctx->save_for_backward(saved);
    ctx->saved_data["steps"] = steps;
    ctx->saved_data["weights"] = static_cast<int64_t>(weights.size());
    return t.out;
  }

  static tensor_list backward(AutogradContext* ctx, tensor_list grads) {
    const auto s = ctx->get_saved_variables();
    const int64_t steps = ctx->saved_data["steps"].toInt();
    const int64_t nw = ctx->saved_data["weights"].toInt();
    RolloutTensors t;
    t.hidden = s[0];
    t.first = s[1];
    t.teacher = s[2];
    t.use_truth = s[3];
    t.dropout = s[4];
    t.inputs = s[5];
    t.features = s[6];
    const int64_t layers = t.hidden.size(0);
    size_t i = 7;
    for (int64_t k = 0; k < nw; ++k) t.weights.push_back(s[i++]);
    for (int64_t k = 0; k < 2 * layers; ++k) t.transposed.push_back(s[i++]);
    for (int64_t k = 0; k < layers; ++k) t.states.push_back(s[i++]);
    for (int64_t k = 0; k < layers; ++k) t.gates.push_back(s[i++]);
    t.out = t.inputs;  // not read backward
    const DecoderRollout r = t.view(steps);
    const auto opts = t.hidden.options();
    tensor_list result(5 + nw + 1);
    if (!grads[0].defined()) return result;
    const torch::Tensor d_out = grads[0].contiguous();
    const DecoderGradLayout layout = decoder_grad_layout(r);
    // One partial sum of the parameter gradients per thread, added in a fixed order below (a
    // given thread count always gives the same values).
    const int threads = at::get_num_threads();
    const torch::Tensor parts = torch::zeros({threads, layout.total}, opts);
    const torch::Tensor d_initial = torch::empty_like(t.hidden);
    const torch::Tensor d_first = torch::empty_like(t.first);
    const bool teacher_grad = t.teacher.numel() > 0 && ctx->needs_input_grad(2);
    const torch::Tensor d_teacher = teacher_grad ? torch::empty_like(t.teacher) : torch::Tensor();
    const float* dop = d_out.data_ptr<float>();
    float* partp = parts.data_ptr<float>();
    float* dip = d_initial.data_ptr<float>();
    float* dfp = d_first.data_ptr<float>();
    float* dtp = teacher_grad ? d_teacher.data_ptr<float>() : nullptr;
    for_row_blocks(r.rows, kBlockRows, decoder_scratch_floats(r, 1),
                   [&](int64_t r0, int64_t n, std::vector<float>& scratch) {
                     decoder_backward_rows(r, dop, r0, n,
                                           partp + at::get_thread_num() * layout.total, dip, dfp,
                                           dtp, scratch.data());
                   });
    const torch::Tensor total = parts.sum(0);
    result[0] = d_initial;
    result[1] = d_first;
    result[2] = d_teacher;
    for (int64_t k = 0; k < nw; ++k)
      result[5 + k] = total.narrow(0, layout.offset[k], t.weights[k].numel())
                          .view(t.weights[k].sizes());
    return result;
  }
};

}  // namespace

bool can_use_training_decoder(const torch::nn::GRUImpl& gru, const torch::nn::LinearImpl& output,
                              const torch::Tensor& x) {
  return can_use_training_gru(gru, x) && output.options.bias() &&
         output.options.in_features() == gru.options.hidden_size() &&
         output.options.out_features() == gru.options.input_size();
}

torch::Tensor decoder_rollout(torch::nn::GRUImpl& gru, torch::nn::LinearImpl& output,
                              const torch::Tensor& hidden, const torch::Tensor& first_input,
                              int64_t horizon, const torch::Tensor& teacher,
                              const torch::Tensor& use_truth, const torch::Tensor& dropout) {
  const int64_t layers = gru.options.num_layers(), h = gru.options.hidden_size();
  const int64_t dim = gru.options.input_size();
  GIN_CHECK(hidden.dim() == 3 && hidden.size(0) == layers && hidden.size(2) == h,
            "training decoder: hidden must be [" << layers << ", R, " << h << "], got "
                                                 << hidden.sizes());
  const int64_t rows = hidden.size(1);
  GIN_CHECK(horizon > 0, "training decoder: horizon must be positive, got " << horizon);
  GIN_CHECK(first_input.sizes() == torch::IntArrayRef({rows, dim}),
            "training decoder: first_input must be [" << rows << ", " << dim << "], got "
                                                      << first_input.sizes());
  GIN_CHECK(!teacher.defined() || teacher.sizes() == torch::IntArrayRef({rows, horizon, dim}),
            "training decoder: teacher must be [" << rows << ", " << horizon << ", " << dim
                                                  << "], got " << teacher.sizes());
  GIN_CHECK(!use_truth.defined() || (teacher.defined() &&
                                     use_truth.sizes() == torch::IntArrayRef({horizon, rows})),
            "training decoder: use_truth must be [" << horizon << ", " << rows
                                                    << "] and needs a teacher");
  GIN_CHECK(!dropout.defined() || dropout.sizes() == torch::IntArrayRef({horizon, rows, h}),
            "training decoder: dropout must be [" << horizon << ", " << rows << ", " << h
                                                  << "], got " << dropout.sizes());
  // LibTorch 1.13's custom functions take no undefined tensor: an empty one stands for "none".
  const torch::Tensor none = torch::empty({0}, hidden.options());
  const std::vector<torch::Tensor> weights = rollout_weights(gru, output);
  return DecoderFunction::apply(hidden, first_input, teacher.defined() ? teacher : none,
                                use_truth.defined() ? use_truth : none,
                                dropout.defined() ? dropout : none, torch::TensorList(weights),
                                horizon);
}

}  // namespace gin::modules::detail
