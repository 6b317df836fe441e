#include "modules/detail/gru_inference.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "gin/error.h"
#include "modules/detail/gru_gates.h"
#include "modules/detail/matmul.h"
#include "modules/detail/sgemm.h"

namespace gin::modules::detail {

GruLayerWeights gru_layer_weights(torch::nn::GRUImpl& gru, int64_t layer) {
  GIN_CHECK(gru.options.bias() && !gru.options.bidirectional(),
            "GRU kernels: need biases and one direction");
  const std::string l = std::to_string(layer);
  // The dict must outlive the lookups: find() points into it.
  const auto params = gru.named_parameters(/*recurse=*/false);
  auto get = [&params](const std::string& name) {
    const torch::Tensor* p = params.find(name);
    GIN_CHECK(p != nullptr, "GRU kernels: no parameter " << name);
    return *p;
  };
  return {get("weight_ih_l" + l), get("weight_hh_l" + l), get("bias_ih_l" + l),
          get("bias_hh_l" + l)};
}

namespace {
/// The kernel form (sgemm.h, AVX-512 or AVX2): rows are independent sequences, so blocks of kBlockRows rows run through
/// every step and every layer in turn, the input projection computed step by step. Each
/// block's states and gate buffers stay in the first-level caches, no [B*T, 3H] projection is
/// ever stored, and there is one parallel region for the whole GRU.
void final_hidden_blocked(torch::nn::GRUImpl& gru, const torch::Tensor& x,
                          torch::Tensor& final_state) {
  constexpr int64_t kBlockRows = 48;
  const int64_t layers = gru.options.num_layers(), hidden = gru.options.hidden_size();
  const int64_t batch = x.size(0), steps = x.size(1), in = x.size(2);
  std::vector<torch::Tensor> w_ih_t, w_hh_t, b_ih, b_hh;
  for (int64_t l = 0; l < layers; ++l) {
    const GruLayerWeights w = gru_layer_weights(gru, l);
    w_ih_t.push_back(w.w_ih.t().contiguous());  // [In_l, 3H]
    w_hh_t.push_back(w.w_hh.t().contiguous());  // [H, 3H]
    b_ih.push_back(w.b_ih.contiguous());
    b_hh.push_back(w.b_hh.contiguous());
  }
  const float* xp = x.data_ptr<float>();
  float* state = final_state.data_ptr<float>();
  const int64_t g = 3 * hidden;
  // scratch: the block's gx then gh, [rows, 3H] each.
  for_row_blocks(batch, kBlockRows, 2 * g,
                 [&](int64_t r0, int64_t rows, std::vector<float>& scratch) {
                   float* gx = scratch.data();
                   float* gh = scratch.data() + kBlockRows * g;
                   for (int64_t t = 0; t < steps; ++t) {
                     const float* input = xp + (r0 * steps + t) * in;
                     int64_t input_width = in, input_stride = steps * in;
                     for (int64_t l = 0; l < layers; ++l) {
                       float* h = state + (l * batch + r0) * hidden;
                       sgemm(rows, g, input_width, input, input_stride, w_ih_t[l].data_ptr<float>(),
                             g, b_ih[l].data_ptr<float>(), gx, g, false, false);
                       sgemm(rows, g, hidden, h, hidden, w_hh_t[l].data_ptr<float>(), g, nullptr,
                             gh, g, false, false);
                       gru_gates(gx, g, gh, b_hh[l].data_ptr<float>(), h, rows, hidden, nullptr, 0);
                       input = h;
                       input_width = hidden;
                       input_stride = hidden;
                     }
                   }
                 });
}
}  // namespace

torch::Tensor gru_final_hidden(torch::nn::GRUImpl& gru, const torch::Tensor& x) {
  GIN_CHECK(x.dim() == 3 && gru.options.batch_first(), "inference GRU: x must be [B, T, In]");
  const int64_t layers = gru.options.num_layers(), hidden = gru.options.hidden_size();
  torch::Tensor final_state = torch::zeros({layers, x.size(0), hidden}, x.options());
  GIN_CHECK(sgemm_available(), "inference GRU: the product kernels are off (GIN_KERNELS)");
  final_hidden_blocked(gru, x.contiguous(), final_state);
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
    const GruLayerWeights w = gru_layer_weights(gru, l);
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
