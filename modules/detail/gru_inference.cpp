#include "modules/detail/gru_inference.h"

#include <torch/csrc/jit/frontend/tracer.h>

#include <ATen/Parallel.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "gin/error.h"
#include "modules/detail/gru_gates.h"
#include "modules/detail/matmul.h"
#include "modules/detail/sgemm.h"

namespace gin::modules::detail {

namespace {
struct LayerWeights {
  torch::Tensor w_ih, w_hh, b_ih, b_hh;  // [3H, In], [3H, H], [3H], [3H]
};

LayerWeights layer_weights(torch::nn::GRUImpl& gru, int64_t layer) {
  GIN_CHECK(gru.options.bias() && !gru.options.bidirectional(),
            "inference GRU: needs biases and one direction");
  const std::string l = std::to_string(layer);
  auto get = [&gru](const std::string& name) {
    const torch::Tensor* p = gru.named_parameters(/*recurse=*/false).find(name);
    GIN_CHECK(p != nullptr, "inference GRU: no parameter " << name);
    return *p;
  };
  return {get("weight_ih_l" + l), get("weight_hh_l" + l), get("bias_ih_l" + l),
          get("bias_hh_l" + l)};
}

}  // namespace

bool can_use_inference_gru(const torch::Tensor& input) {
  return !torch::GradMode::is_enabled() && !torch::jit::tracer::isTracing() &&
         input.device().is_cpu() && input.scalar_type() == torch::kFloat;
}

torch::Tensor gru_final_hidden(torch::nn::GRUImpl& gru, const torch::Tensor& x) {
  GIN_CHECK(x.dim() == 3 && gru.options.batch_first(), "inference GRU: x must be [B, T, In]");
  const int64_t layers = gru.options.num_layers(), hidden = gru.options.hidden_size();
  const int64_t batch = x.size(0), steps = x.size(1);
  torch::Tensor final_state = torch::zeros({layers, batch, hidden}, x.options());
  torch::Tensor sequence = x.contiguous();
  for (int64_t l = 0; l < layers; ++l) {
    const LayerWeights w = layer_weights(gru, l);
    // Input projections of every step in one product: [B*T, 3H].
    const torch::Tensor gx =
        matmul(sequence.view({batch * steps, sequence.size(2)}), w.w_ih.t(), w.b_ih);
    torch::Tensor h = final_state[l];  // a view: updated in place
    const bool last = l + 1 == layers;
    torch::Tensor out = last ? torch::Tensor() : torch::empty({batch, steps, hidden}, x.options());
    const torch::Tensor b_hh = w.b_hh.contiguous();
    // Recurrent product per step into one reused buffer (at batch 1 a torch::linear call costs
    // about 4x the product itself).
    const torch::Tensor w_hh_t = w.w_hh.t().contiguous();
    const torch::Tensor gh = torch::empty({batch, 3 * hidden}, x.options());
    const float* gxp = gx.data_ptr<float>();
    float* ghp = gh.data_ptr<float>();
    float* hp = h.data_ptr<float>();
    float* outp = last ? nullptr : out.data_ptr<float>();
    if (sgemm_available()) {
      // Rows are independent sequences: each task runs a block of rows through every step, so
      // its h and gh rows stay in cache and there is one parallel region per layer.
      const int64_t grain = std::max<int64_t>(6, 96 / std::max<int64_t>(1, hidden / 32) / 6 * 6);
      at::parallel_for(0, batch, grain, [&](int64_t begin, int64_t end) {
        const int64_t rows = end - begin;
        for (int64_t t = 0; t < steps; ++t) {
          sgemm(rows, 3 * hidden, hidden, hp + begin * hidden, hidden, w_hh_t.data_ptr<float>(),
                3 * hidden, nullptr, ghp + begin * 3 * hidden, 3 * hidden, false, false);
          gru_gates(gxp + (begin * steps + t) * 3 * hidden, steps * 3 * hidden,
                    ghp + begin * 3 * hidden, b_hh.data_ptr<float>(), hp + begin * hidden, rows,
                    hidden, outp == nullptr ? nullptr : outp + begin * steps * hidden + t * hidden,
                    steps * hidden);
        }
      });
    } else {
      for (int64_t t = 0; t < steps; ++t) {
        matmul_into(gh, h, w_hh_t, torch::Tensor());
        gru_gates(gxp + t * 3 * hidden, steps * 3 * hidden, ghp, b_hh.data_ptr<float>(), hp,
                  batch, hidden, outp == nullptr ? nullptr : outp + t * hidden, steps * hidden);
      }
    }
    if (!last) sequence = out;
  }
  return final_state;
}

torch::Tensor gru_step(torch::nn::GRUImpl& gru, const torch::Tensor& input,
                       const torch::Tensor& state) {
  const int64_t layers = gru.options.num_layers(), hidden = gru.options.hidden_size();
  GIN_CHECK(input.dim() == 2 && state.dim() == 3 && state.size(0) == layers &&
                state.size(1) == input.size(0) && state.size(2) == hidden,
            "inference GRU step: input [B, In] and state [layers, B, H] expected, got "
                << input.sizes() << " and " << state.sizes());
  const int64_t batch = input.size(0);
  torch::Tensor next = state.clone();
  torch::Tensor gh = torch::empty({batch, 3 * hidden}, input.options());
  torch::Tensor layer_input = input.contiguous();
  for (int64_t l = 0; l < layers; ++l) {
    const LayerWeights w = layer_weights(gru, l);
    const torch::Tensor gx = matmul(layer_input, w.w_ih.t(), w.b_ih);
    torch::Tensor h = next[l];
    const torch::Tensor b_hh = w.b_hh.contiguous();
    matmul_into(gh, h, w.w_hh.t(), torch::Tensor());
    gru_gates(gx.data_ptr<float>(), 3 * hidden, gh.data_ptr<float>(), b_hh.data_ptr<float>(),
                h.data_ptr<float>(), batch, hidden, nullptr, 0);
    layer_input = h;
  }
  return next;
}

}  // namespace gin::modules::detail
