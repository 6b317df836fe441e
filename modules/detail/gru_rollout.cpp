#include "modules/detail/gru_rollout.h"

#include <torch/csrc/autograd/custom_function.h>

#include <vector>

#include "gin/error.h"
#include "modules/detail/gru_inference.h"
#include "modules/detail/gru_rollout_kernel.h"
#include "modules/detail/matmul.h"

namespace gin::modules::detail {

namespace {

using torch::autograd::AutogradContext;
using torch::autograd::tensor_list;

/// Rows per block: whole 6-row tiles of the product kernel; a block's states, gates and scratch
/// for one step stay in the first-level cache.
constexpr int64_t kBlockRows = 48;

/// The GRU's parameters in the nodes' order: per layer w_ih, w_hh, b_ih, b_hh.
std::vector<torch::Tensor> gru_weights(torch::nn::GRUImpl& gru) {
  std::vector<torch::Tensor> w;
  for (int64_t l = 0; l < gru.options.num_layers(); ++l) {
    const GruLayerWeights layer = gru_layer_weights(gru, l);
    w.insert(w.end(), {layer.w_ih, layer.w_hh, layer.b_ih, layer.b_hh});
  }
  return w;
}

const float* optional_data(const torch::Tensor& t) {
  return t.defined() && t.numel() > 0 ? t.data_ptr<float>() : nullptr;
}

/// The tensors behind a GruRollout: inputs made contiguous, weights and their transposes, and
/// the tapes (allocated by the forward, saved for the backward). Decoder mode when `given` is
/// undefined.
struct RolloutTensors {
  int64_t steps = 0;
  torch::Tensor initial, given, first, teacher, use_truth, dropout;
  std::vector<torch::Tensor> weights;     // contiguous: per layer 4, then (decoder) 2
  std::vector<torch::Tensor> transposed;  // per layer w_ih^T, w_hh^T
  torch::Tensor inputs, features, out;    // decoder mode
  std::vector<torch::Tensor> states, gates;

  int64_t layers() const { return initial.size(0); }

  void prepare_weights(torch::TensorList w) {
    for (const torch::Tensor& t : w) weights.push_back(t.contiguous());
    for (int64_t l = 0; l < layers(); ++l) {
      transposed.push_back(weights[4 * l].t().contiguous());
      transposed.push_back(weights[4 * l + 1].t().contiguous());
    }
  }

  void allocate_tapes() {
    const int64_t rows = initial.size(1), h = initial.size(2);
    const auto opts = initial.options();
    for (int64_t l = 0; l < layers(); ++l) {
      states.push_back(torch::empty({rows, steps, h}, opts));
      gates.push_back(torch::empty({rows, steps, 4 * h}, opts));
    }
    if (!given.defined()) {
      const int64_t dim = first.size(1);
      inputs = torch::empty({rows, steps, dim}, opts);
      features = torch::empty({rows, steps, h}, opts);
      out = torch::empty({rows, steps, dim}, opts);
    }
  }

  /// What the backward needs, in a fixed order (restore() reads it back).
  std::vector<torch::Tensor> to_save() const {
    std::vector<torch::Tensor> s = {initial,   given,   first,  teacher,
                                    use_truth, dropout, inputs, features};
    for (const auto* list : {&weights, &transposed, &states, &gates})
      s.insert(s.end(), list->begin(), list->end());
    return s;
  }

  static RolloutTensors restore(const std::vector<torch::Tensor>& s, int64_t steps,
                                int64_t weight_count) {
    RolloutTensors t;
    t.steps = steps;
    t.initial = s[0];
    t.given = s[1].defined() && s[1].numel() > 0 ? s[1] : torch::Tensor();
    t.first = s[2];
    t.teacher = s[3];
    t.use_truth = s[4];
    t.dropout = s[5];
    t.inputs = s[6];
    t.features = s[7];
    size_t i = 8;
    const int64_t layers = t.layers();
    for (int64_t k = 0; k < weight_count; ++k) t.weights.push_back(s[i++]);
    for (int64_t k = 0; k < 2 * layers; ++k) t.transposed.push_back(s[i++]);
    for (int64_t k = 0; k < layers; ++k) t.states.push_back(s[i++]);
    for (int64_t k = 0; k < layers; ++k) t.gates.push_back(s[i++]);
    return t;
  }

  GruRollout view() const {
    GruRollout r;
    r.rows = initial.size(1);
    r.steps = steps;
    r.hidden = initial.size(2);
    r.dim = weights[0].size(1);
    for (int64_t l = 0; l < layers(); ++l) {
      GruRolloutLayer layer;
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
    r.initial = initial.data_ptr<float>();
    r.given = optional_data(given);
    if (r.given == nullptr) {
      r.w_out = weights[4 * layers()].data_ptr<float>();
      r.b_out = weights[4 * layers() + 1].data_ptr<float>();
      r.first_input = first.data_ptr<float>();
      r.teacher = optional_data(teacher);
      r.use_truth = optional_data(use_truth);
      r.dropout = optional_data(dropout);
      r.inputs = inputs.data_ptr<float>();
      r.features = features.data_ptr<float>();
      r.out = out.defined() ? out.data_ptr<float>() : nullptr;
    }
    return r;
  }
};

void run_forward(const GruRollout& r) {
  for_row_blocks(r.rows, kBlockRows, gru_rollout_scratch_floats(r, 1),
                 [&](int64_t r0, int64_t n, std::vector<float>& scratch) {
                   gru_rollout_forward_rows(r, r0, n, scratch.data());
                 });
}

/// The backward over all blocks; returns the parameter gradients shaped as `weights`. One
/// partial sum per thread, added in a fixed order (a given thread count always gives the same
/// values).
std::vector<torch::Tensor> run_backward(const GruRollout& r, GruRolloutGrads g,
                                        const std::vector<torch::Tensor>& weights) {
  const GruRolloutGradLayout layout = gru_rollout_grad_layout(r);
  const torch::Tensor parts =
      torch::zeros({at::get_num_threads(), layout.total}, weights[0].options());
  float* partp = parts.data_ptr<float>();
  for_row_blocks(r.rows, kBlockRows, gru_rollout_scratch_floats(r, 1),
                 [&](int64_t r0, int64_t n, std::vector<float>& scratch) {
                   GruRolloutGrads mine = g;
                   mine.params = partp + at::get_thread_num() * layout.total;
                   gru_rollout_backward_rows(r, mine, r0, n, scratch.data());
                 });
  const torch::Tensor total = parts.sum(0);
  std::vector<torch::Tensor> out;
  for (size_t k = 0; k < weights.size(); ++k)
    out.push_back(total.narrow(0, layout.offset[k], weights[k].numel()).view(weights[k].sizes()));
  return out;
}

/// The encoders' GRU: x [R, T, In], h0 [L, R, H] -> final states [L, R, H].
struct StackFunction : public torch::autograd::Function<StackFunction> {
  static torch::Tensor forward(AutogradContext* ctx, const torch::Tensor& x,
                               const torch::Tensor& h0, torch::TensorList weights) {
    RolloutTensors t;
    t.steps = x.size(1);
    t.initial = h0.contiguous();
    t.given = x.contiguous();
    t.prepare_weights(weights);
    t.allocate_tapes();
    run_forward(t.view());
    std::vector<torch::Tensor> finals;
    for (const torch::Tensor& s : t.states) finals.push_back(s.select(1, t.steps - 1));
    ctx->save_for_backward(t.to_save());
    ctx->saved_data["steps"] = t.steps;
    ctx->saved_data["weights"] = static_cast<int64_t>(weights.size());
    return torch::stack(finals, 0);
  }

  static tensor_list backward(AutogradContext* ctx, tensor_list grads) {
    const int64_t nw = ctx->saved_data["weights"].toInt();
    tensor_list result(2 + nw);
    if (!grads[0].defined()) return result;
    const RolloutTensors t =
        RolloutTensors::restore(ctx->get_saved_variables(), ctx->saved_data["steps"].toInt(), nw);
    const torch::Tensor d_final = grads[0].contiguous();
    const torch::Tensor d_initial = torch::empty_like(t.initial);
    const torch::Tensor d_given =
        ctx->needs_input_grad(0) ? torch::empty_like(t.given) : torch::Tensor();
    GruRolloutGrads g;
    g.d_final = d_final.data_ptr<float>();
    g.d_initial = d_initial.data_ptr<float>();
    g.d_given = optional_data(d_given) == nullptr ? nullptr : d_given.data_ptr<float>();
    const auto dw = run_backward(t.view(), g, t.weights);
    result[0] = d_given;
    result[1] = d_initial;
    for (int64_t k = 0; k < nw; ++k) result[2 + k] = dw[k];
    return result;
  }
};

/// The decoder's rollout: see decoder_rollout.
struct DecoderFunction : public torch::autograd::Function<DecoderFunction> {
  static torch::Tensor forward(AutogradContext* ctx, const torch::Tensor& hidden,
                               const torch::Tensor& first, const torch::Tensor& teacher,
                               const torch::Tensor& use_truth, const torch::Tensor& dropout,
                               torch::TensorList weights, int64_t steps) {
    RolloutTensors t;
    t.steps = steps;
    t.initial = hidden.contiguous();
    t.first = first.contiguous();
    t.teacher = teacher.contiguous();
    t.use_truth = use_truth.contiguous();
    t.dropout = dropout.contiguous();
    t.prepare_weights(weights);
    t.allocate_tapes();
    run_forward(t.view());
    ctx->save_for_backward(t.to_save());
    ctx->saved_data["steps"] = steps;
    ctx->saved_data["weights"] = static_cast<int64_t>(weights.size());
    return t.out;
  }

  static tensor_list backward(AutogradContext* ctx, tensor_list grads) {
    const int64_t nw = ctx->saved_data["weights"].toInt();
    tensor_list result(5 + nw + 1);
    if (!grads[0].defined()) return result;
    const RolloutTensors t =
        RolloutTensors::restore(ctx->get_saved_variables(), ctx->saved_data["steps"].toInt(), nw);
    const torch::Tensor d_out = grads[0].contiguous();
    const torch::Tensor d_initial = torch::empty_like(t.initial);
    const torch::Tensor d_first = torch::empty_like(t.first);
    const bool teacher_grad = t.teacher.numel() > 0 && ctx->needs_input_grad(2);
    const torch::Tensor d_teacher = teacher_grad ? torch::empty_like(t.teacher) : torch::Tensor();
    GruRolloutGrads g;
    g.d_out = d_out.data_ptr<float>();
    g.d_initial = d_initial.data_ptr<float>();
    g.d_first = d_first.data_ptr<float>();
    g.d_teacher = teacher_grad ? d_teacher.data_ptr<float>() : nullptr;
    const auto dw = run_backward(t.view(), g, t.weights);
    result[0] = d_initial;
    result[1] = d_first;
    result[2] = d_teacher;
    for (int64_t k = 0; k < nw; ++k) result[5 + k] = dw[k];
    return result;
  }
};

}  // namespace

bool gru_kernel_supports(const torch::nn::GRUImpl& gru, const torch::Tensor& x) {
  return kernels_available(x) && gru.options.bias() && !gru.options.bidirectional() &&
         gru.options.dropout() == 0.0 && gru.options.batch_first();
}

torch::Tensor gru_rollout_final_states(torch::nn::GRUImpl& gru, const torch::Tensor& x,
                                       const torch::Tensor& h0) {
  const int64_t layers = gru.options.num_layers(), h = gru.options.hidden_size();
  GIN_CHECK(
      x.dim() == 3 && x.size(1) > 0 && x.size(2) == gru.options.input_size(),
      "GRU rollout: x must be [B, T > 0, " << gru.options.input_size() << "], got " << x.sizes());
  const int64_t rows = x.size(0);
  GIN_CHECK(!h0.defined() || h0.sizes() == torch::IntArrayRef({layers, rows, h}),
            "GRU rollout: h0 must be [" << layers << ", " << rows << ", " << h << "], got "
                                        << h0.sizes());
  const torch::Tensor initial = h0.defined() ? h0 : torch::zeros({layers, rows, h}, x.options());
  const std::vector<torch::Tensor> weights = gru_weights(gru);
  return StackFunction::apply(x, initial, torch::TensorList(weights));
}

bool decoder_kernel_supports(const torch::nn::GRUImpl& gru, const torch::nn::LinearImpl& output,
                             const torch::Tensor& x) {
  return gru_kernel_supports(gru, x) && output.options.bias() &&
         output.options.in_features() == gru.options.hidden_size() &&
         output.options.out_features() == gru.options.input_size();
}

torch::Tensor decoder_rollout(torch::nn::GRUImpl& gru, torch::nn::LinearImpl& output,
                              const torch::Tensor& hidden, const torch::Tensor& first_input,
                              int64_t horizon, const torch::Tensor& teacher,
                              const torch::Tensor& use_truth, const torch::Tensor& dropout) {
  const int64_t layers = gru.options.num_layers(), h = gru.options.hidden_size();
  const int64_t dim = gru.options.input_size();
  GIN_CHECK(
      hidden.dim() == 3 && hidden.size(0) == layers && hidden.size(2) == h,
      "decoder rollout: hidden must be [" << layers << ", R, " << h << "], got " << hidden.sizes());
  const int64_t rows = hidden.size(1);
  GIN_CHECK(horizon > 0, "decoder rollout: horizon must be positive, got " << horizon);
  GIN_CHECK(first_input.sizes() == torch::IntArrayRef({rows, dim}),
            "decoder rollout: first_input must be [" << rows << ", " << dim << "], got "
                                                     << first_input.sizes());
  GIN_CHECK(!teacher.defined() || teacher.sizes() == torch::IntArrayRef({rows, horizon, dim}),
            "decoder rollout: teacher must be [" << rows << ", " << horizon << ", " << dim
                                                 << "], got " << teacher.sizes());
  GIN_CHECK(
      !use_truth.defined() ||
          (teacher.defined() && use_truth.sizes() == torch::IntArrayRef({horizon, rows})),
      "decoder rollout: use_truth must be [" << horizon << ", " << rows << "] and needs a teacher");
  GIN_CHECK(!dropout.defined() || dropout.sizes() == torch::IntArrayRef({horizon, rows, h}),
            "decoder rollout: dropout must be [" << horizon << ", " << rows << ", " << h
                                                 << "], got " << dropout.sizes());
  // LibTorch 1.13's custom functions take no undefined tensor: an empty one stands for "none".
  const torch::Tensor none = torch::empty({0}, hidden.options());
  std::vector<torch::Tensor> weights = gru_weights(gru);
  weights.push_back(output.weight);
  weights.push_back(output.bias);
  return DecoderFunction::apply(hidden, first_input, teacher.defined() ? teacher : none,
                                use_truth.defined() ? use_truth : none,
                                dropout.defined() ? dropout : none, torch::TensorList(weights),
                                horizon);
}

}  // namespace gin::modules::detail
