#include "modules/detail/gru_gates.h"

#include <algorithm>
#include <cstring>

namespace gin::modules::detail {

namespace {

inline float exp_poly(float x) {
  x = x < -87.0f ? -87.0f : x;
  x = x > 88.0f ? 88.0f : x;
  // x = n ln2 + r with n = round(x / ln2) (adding 1.5 * 2^23 rounds to an integer), |r| <= ln2/2.
  const float shifted = x * 1.44269504088896341f + 12582912.0f;
  const float n = shifted - 12582912.0f;
  std::int32_t k;
  std::memcpy(&k, &shifted, sizeof k);
  k -= 0x4B400000;
  const float r = (x - n * 0.693359375f) - n * -2.12194440e-4f;  // ln2 split in two parts
  float p = 1.9875691500e-4f;
  p = p * r + 1.3981999507e-3f;
  p = p * r + 8.3334519073e-3f;
  p = p * r + 4.1665795894e-2f;
  p = p * r + 1.6666665459e-1f;
  p = p * r + 5.0000001201e-1f;
  const float y = p * r * r + r + 1.0f;
  std::int32_t bits;  // y * 2^n by adding n to the exponent field
  std::memcpy(&bits, &y, sizeof bits);
  bits += k * (1 << 23);
  float e;
  std::memcpy(&e, &bits, sizeof e);
  return e;
}

__attribute__((target_clones("avx512f", "avx2", "default"))) void gates_row(
    const float* __restrict x, const float* __restrict g, const float* __restrict b,
    float* __restrict h, int64_t hidden) {
  for (int64_t j = 0; j < hidden; ++j) {
    const float r = 1.0f / (1.0f + exp_poly(-(x[j] + g[j] + b[j])));
    const float z = 1.0f / (1.0f + exp_poly(-(x[hidden + j] + g[hidden + j] + b[hidden + j])));
    const float a = x[2 * hidden + j] + r * (g[2 * hidden + j] + b[2 * hidden + j]);
    const float n = 1.0f - 2.0f / (1.0f + exp_poly(2.0f * a));  // tanh(a)
    h[j] = n + z * (h[j] - n);
  }
}

}  // namespace

void gru_gates(const float* gx, int64_t gx_stride, const float* hh, const float* b_hh, float* h,
               int64_t batch, int64_t hidden, float* out, int64_t out_stride) {
  for (int64_t row = 0; row < batch; ++row) {
    float* hr = h + row * hidden;
    gates_row(gx + row * gx_stride, hh + row * 3 * hidden, b_hh, hr, hidden);
    if (out != nullptr) std::copy(hr, hr + hidden, out + row * out_stride);
  }
}

float gru_gates_exp(float x) { return exp_poly(x); }

}  // namespace gin::modules::detail
