#pragma once
/// The GRU cell's gate arithmetic on raw float rows, vectorised (no torch headers).
///
/// Compiled with -O3 -fno-trapping-math and cloned for AVX-512, AVX2 and baseline x86-64
/// (chosen at load time), with an exp built from a range reduction and a degree-6 polynomial
/// (Cephes' expf coefficients, relative error about 1e-7) that the compiler can vectorise;
/// glibc's expf is a scalar call. Used by the inference GRU (gru_inference.h) and the training
/// rollout (gru_rollout_kernel.h).
#include <cstdint>

namespace gin::modules::detail {

/// For each of `batch` rows: with gx the input projection [3H] (b_ih included), hh the
/// recurrent product h W_hh^T [3H] (no bias) and b_hh [3H], in PyTorch's gate order (r, z, n):
///   r = sigmoid(gx_r + hh_r + b_r), z = sigmoid(gx_z + hh_z + b_z),
///   n = tanh(gx_n + r * (hh_n + b_n)), h <- n + z * (h - n).
/// Row strides: gx_stride for gx, 3H for hh, H for h; when out is given, h is also copied to
/// out (row stride out_stride).
void gru_gates(const float* gx, int64_t gx_stride, const float* hh, const float* b_hh, float* h,
               int64_t batch, int64_t hidden, float* out, int64_t out_stride);

/// The training form of gru_gates: h_prev [batch, H] -> h [batch, H] (distinct buffers), and
/// per row saved = [r, z, n, hh_n + b_n] ([batch, 4H]) for gru_gates_backward.
void gru_gates_train(const float* gx, int64_t gx_stride, const float* hh, const float* b_hh,
                     const float* h_prev, float* h, float* saved, int64_t batch, int64_t hidden);

/// Backward of one GRU step from dL/dh [batch, H]: dgx = dL/d(gx) [batch, 3H] (also the b_ih
/// gradient), dgh = dL/d(hh + b_hh) [batch, 3H] (the product's and b_hh's), and the direct part
/// of dL/dh_prev, dh * z [batch, H] (the caller adds dgh W_hh).
void gru_gates_backward(const float* dh, const float* saved, const float* h_prev, float* dgx,
                        float* dgh, float* dh_prev, int64_t batch, int64_t hidden);

/// y = tanh(x) and f = y * mask (f = y when mask is null) for n elements: the decoder's output
/// features and their dropout (gru_rollout_kernel.h).
void tanh_masked(const float* x, const float* mask, float* y, float* f, int64_t n);

/// exp(x) as used by gru_gates, for tests (inputs clamped to [-87, 88]).
float gru_gates_exp(float x);

}  // namespace gin::modules::detail
