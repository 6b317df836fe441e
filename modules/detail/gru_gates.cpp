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

__attribute__((target_clones("avx512f", "avx2", "default"))) void train_gates_row(
    const float* __restrict x, const float* __restrict g, const float* __restrict b,
    const float* __restrict h_prev, float* __restrict h, float* __restrict saved, int64_t hidden) {
  float* __restrict sr = saved;
  float* __restrict sz = saved + hidden;
  float* __restrict sn = saved + 2 * hidden;
  float* __restrict shn = saved + 3 * hidden;
  for (int64_t j = 0; j < hidden; ++j) {
    const float r = 1.0f / (1.0f + exp_poly(-(x[j] + g[j] + b[j])));
    const float z = 1.0f / (1.0f + exp_poly(-(x[hidden + j] + g[hidden + j] + b[hidden + j])));
    const float hn = g[2 * hidden + j] + b[2 * hidden + j];
    const float n = 1.0f - 2.0f / (1.0f + exp_poly(2.0f * (x[2 * hidden + j] + r * hn)));
    h[j] = n + z * (h_prev[j] - n);
    sr[j] = r;
    sz[j] = z;
    sn[j] = n;
    shn[j] = hn;
  }
}

__attribute__((target_clones("avx512f", "avx2", "default"))) void backward_row(
    const float* __restrict dh, const float* __restrict saved, const float* __restrict h_prev,
    float* __restrict dgx, float* __restrict dgh, float* __restrict dh_prev, int64_t hidden) {
  const float* __restrict sr = saved;
  const float* __restrict sz = saved + hidden;
  const float* __restrict sn = saved + 2 * hidden;
  const float* __restrict shn = saved + 3 * hidden;
  for (int64_t j = 0; j < hidden; ++j) {
    const float r = sr[j], z = sz[j], n = sn[j], hn = shn[j], d = dh[j];
    const float da = d * (1.0f - z) * (1.0f - n * n);  // through n = tanh(a)
    const float dr = da * hn * r * (1.0f - r);
    const float dz = d * (h_prev[j] - n) * z * (1.0f - z);
    dgx[j] = dr;
    dgx[hidden + j] = dz;
    dgx[2 * hidden + j] = da;
    dgh[j] = dr;
    dgh[hidden + j] = dz;
    dgh[2 * hidden + j] = da * r;
    dh_prev[j] = d * z;
  }
}

__attribute__((target_clones("avx512f", "avx2", "default"))) void tanh_mask_row(
    const float* __restrict x, const float* __restrict mask, float* __restrict y,
    float* __restrict f, int64_t n) {
  if (mask == nullptr) {
    for (int64_t j = 0; j < n; ++j) f[j] = y[j] = 1.0f - 2.0f / (1.0f + exp_poly(2.0f * x[j]));
    return;
  }
  for (int64_t j = 0; j < n; ++j) {
    const float v = 1.0f - 2.0f / (1.0f + exp_poly(2.0f * x[j]));
    y[j] = v;
    f[j] = v * mask[j];
  }
}

}  // namespace

void tanh_masked(const float* x, const float* mask, float* y, float* f, int64_t n) {
  tanh_mask_row(x, mask, y, f, n);
}

void gru_gates_train(const float* gx, int64_t gx_stride, const float* hh, const float* b_hh,
                     const float* h_prev, float* h, float* saved, int64_t batch, int64_t hidden) {
  for (int64_t row = 0; row < batch; ++row)
    train_gates_row(gx + row * gx_stride, hh + row * 3 * hidden, b_hh, h_prev + row * hidden,
                    h + row * hidden, saved + row * 4 * hidden, hidden);
}

void gru_gates_backward(const float* dh, const float* saved, const float* h_prev, float* dgx,
                        float* dgh, float* dh_prev, int64_t batch, int64_t hidden) {
  for (int64_t row = 0; row < batch; ++row)
    backward_row(dh + row * hidden, saved + row * 4 * hidden, h_prev + row * hidden,
                 dgx + row * 3 * hidden, dgh + row * 3 * hidden, dh_prev + row * hidden, hidden);
}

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
