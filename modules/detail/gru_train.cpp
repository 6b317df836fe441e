#include "modules/detail/gru_train.h"

#include <torch/csrc/autograd/custom_function.h>

#include <algorithm>
#include <string>
#include <vector>

#include "gin/error.h"
#include "modules/detail/gru_gates.h"
#include "modules/detail/matmul.h"
#include "modules/detail/sgemm.h"

namespace gin::modules::detail {

namespace {

using torch::autograd::AutogradContext;

/// Rows per block of a decoder step (GruCell): whole 6-row tiles of the product kernel, small
/// enough for a block's product and gates to stay in cache.
constexpr int64_t kCellBlockRows = 96;
/// Rows per block of a whole sequence (GruSequence).
constexpr int64_t kSequenceBlockRows = 48;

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
    for_row_blocks(batch, kCellBlockRows, 0, [&](int64_t begin, int64_t rows, std::vector<float>&) {
      sgemm(rows, 3 * hidden, hidden, hp + begin * hidden, hidden, wp, 3 * hidden, nullptr,
            ghp + begin * 3 * hidden, 3 * hidden, false, false);
      gru_gates_train(gxp + begin * gx_stride, gx_stride, ghp + begin * 3 * hidden, bp,
                      hp + begin * hidden, outp + begin * hidden, sp + begin * 4 * hidden, rows,
                      hidden);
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
    for_row_blocks(batch, kCellBlockRows, 0, [&](int64_t begin, int64_t rows, std::vector<float>&) {
      gru_gates_backward(dhp + begin * hidden, sp + begin * 4 * hidden, hp + begin * hidden,
                         dgxp + begin * 3 * hidden, dghp + begin * 3 * hidden,
                         dhpp + begin * hidden, rows, hidden);
      sgemm(rows, hidden, 3 * hidden, dghp + begin * 3 * hidden, 3 * hidden, wp, hidden,
            nullptr, dhpp + begin * hidden, hidden, /*accumulate=*/true, false);
    });
    const torch::Tensor dw = torch::empty({3 * hidden, hidden}, hc.options());
    matmul_tn_into(dw, dgh, hc);  // dgh^T h
    return {dgx, dh_prev, dw, dgh.sum(0)};
  }
};

/// A whole layer over T steps as one node: gx [B, T, 3H] (the input projections, b_ih
/// included), h0 [B, H] -> {h_1..h_T as [B, T, H], h_T as [B, H]}. Blocks of rows run through
/// every step forward, and backward through time, each on its own thread; each thread sums its
/// share of the recurrent weight and bias gradients as it goes.
struct GruSequence : public torch::autograd::Function<GruSequence> {
  static tensor_list forward(AutogradContext* ctx, const torch::Tensor& gx,
                             const torch::Tensor& h0, const torch::Tensor& w_hh,
                             const torch::Tensor& b_hh) {
    const int64_t batch = gx.size(0), steps = gx.size(1), hidden = h0.size(1), g = 3 * hidden;
    const torch::Tensor gxc = gx.contiguous(), h0c = h0.contiguous(), bc = b_hh.contiguous();
    const torch::Tensor w_hh_t = w_hh.t().contiguous();  // [H, 3H]
    const torch::Tensor out = torch::empty({batch, steps, hidden}, h0.options());
    const torch::Tensor saved = torch::empty({batch, steps, 4 * hidden}, h0.options());
    const float *gxp = gxc.data_ptr<float>(), *h0p = h0c.data_ptr<float>();
    const float *wp = w_hh_t.data_ptr<float>(), *bp = bc.data_ptr<float>();
    float *outp = out.data_ptr<float>(), *sp = saved.data_ptr<float>();
    for_row_blocks(batch, kSequenceBlockRows, g, [&](int64_t r0, int64_t rows, std::vector<float>& gh) {
      for (int64_t t = 0; t < steps; ++t) {
        const float* h_prev = t == 0 ? h0p + r0 * hidden : outp + (r0 * steps + t - 1) * hidden;
        const int64_t prev_stride = t == 0 ? hidden : steps * hidden;
        sgemm(rows, g, hidden, h_prev, prev_stride, wp, g, nullptr, gh.data(), g, false, false);
        for (int64_t r = 0; r < rows; ++r) {
          const int64_t row = (r0 + r) * steps + t;
          gru_gates_train(gxp + row * g, 0, gh.data() + r * g, bp, h_prev + r * prev_stride,
                          outp + row * hidden, sp + row * 4 * hidden, 1, hidden);
        }
      }
    });
    ctx->save_for_backward({h0c, w_hh, out, saved});
    return {out, out.select(1, steps - 1).clone()};
  }

  static tensor_list backward(AutogradContext* ctx, tensor_list grads) {
    const auto v = ctx->get_saved_variables();
    const torch::Tensor &h0 = v[0], &out = v[2], &saved = v[3];
    const torch::Tensor w_hh = v[1].contiguous();
    const int64_t batch = out.size(0), steps = out.size(1), hidden = out.size(2), g = 3 * hidden;
    const torch::Tensor d_out = grads[0].defined() ? grads[0].contiguous()
                                                   : torch::zeros_like(out);
    const torch::Tensor d_last = grads[1].defined() ? grads[1].contiguous()
                                                    : torch::zeros({batch, hidden}, out.options());
    const torch::Tensor dgx = torch::empty({batch, steps, g}, out.options());
    const torch::Tensor dh0 = torch::empty({batch, hidden}, out.options());
    // The recurrent weight and bias gradients, one partial sum per thread (added in a fixed
    // order below, so a given thread count always gives the same values).
    const int threads = at::get_num_threads();
    const torch::Tensor dw_parts = torch::zeros({threads, g, hidden}, out.options());
    const torch::Tensor db_parts = torch::zeros({threads, g}, out.options());
    const float *dop = d_out.data_ptr<float>(), *dlp = d_last.data_ptr<float>();
    const float *sp = saved.data_ptr<float>(), *outp = out.data_ptr<float>();
    const float *h0p = h0.data_ptr<float>(), *wp = w_hh.data_ptr<float>();
    float *dgxp = dgx.data_ptr<float>(), *dh0p = dh0.data_ptr<float>();
    float *dwp = dw_parts.data_ptr<float>(), *dbp = db_parts.data_ptr<float>();
    for_row_blocks(batch, kSequenceBlockRows, hidden, [&](int64_t r0, int64_t rows, std::vector<float>& carry) {
      // carry: dL/dh_t from the later steps, [rows, H]; dgh: this step's dL/d(h W_hh^T + b_hh).
      std::vector<float> dh(rows * hidden), direct(rows * hidden), dgh(rows * g);
      float* dw_mine = dwp + at::get_thread_num() * g * hidden;
      float* db_mine = dbp + at::get_thread_num() * g;
      std::fill(carry.begin(), carry.begin() + rows * hidden, 0.0f);
      for (int64_t t = steps - 1; t >= 0; --t) {
        const float* h_prev = t == 0 ? h0p + r0 * hidden : outp + (r0 * steps + t - 1) * hidden;
        const int64_t prev_stride = t == 0 ? hidden : steps * hidden;
        for (int64_t r = 0; r < rows; ++r) {
          const int64_t row = (r0 + r) * steps + t;
          for (int64_t j = 0; j < hidden; ++j)
            dh[r * hidden + j] = dop[row * hidden + j] + carry[r * hidden + j] +
                                 (t == steps - 1 ? dlp[(r0 + r) * hidden + j] : 0.0f);
          gru_gates_backward(dh.data() + r * hidden, sp + row * 4 * hidden,
                             h_prev + r * prev_stride, dgxp + row * g, dgh.data() + r * g,
                             direct.data() + r * hidden, 1, hidden);
          for (int64_t j = 0; j < g; ++j) db_mine[j] += dgh[r * g + j];
        }
        // carry = direct + dgh W_hh; the thread's dW_hh += dgh^T h_{t-1}.
        std::copy(direct.begin(), direct.end(), carry.begin());
        sgemm(rows, hidden, g, dgh.data(), g, wp, hidden, nullptr, carry.data(), hidden,
              /*accumulate=*/true, false);
        sgemm_tn(g, hidden, rows, dgh.data(), g, h_prev, prev_stride, dw_mine, hidden,
                 /*accumulate=*/true);
      }
      std::copy(carry.begin(), carry.begin() + rows * hidden, dh0p + r0 * hidden);
    });
    return {dgx, dh0, dw_parts.sum(0), db_parts.sum(0)};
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
  return autograd_kernel_path(x) && gru.options.bias() && !gru.options.bidirectional() && gru.options.dropout() == 0.0 &&
         gru.options.batch_first();
}

std::tuple<torch::Tensor, torch::Tensor> gru_train_forward(torch::nn::GRUImpl& gru,
                                                           const torch::Tensor& x,
                                                           const torch::Tensor& h0) {
  const int64_t layers = gru.options.num_layers(), hidden = gru.options.hidden_size();
  GIN_CHECK(x.dim() == 3, "training GRU: x must be [B, T, In], got " << x.sizes());
  const int64_t batch = x.size(0);
  GIN_CHECK(x.size(1) > 0, "training GRU: x needs at least one step, got " << x.sizes());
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
    const tensor_list out = GruSequence::apply(gx, initial[l], w.w_hh, w.b_hh);
    sequence = out[0];
    finals.push_back(out[1]);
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
