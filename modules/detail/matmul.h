#pragma once
/// Matrix products on the product kernel (sgemm.h, AVX-512 or AVX2) where it serves the input,
/// torch's products otherwise, and the one condition every accelerated module form asks
/// (kernels_available). matmul_into, matmul_tn_into and matmul are not differentiable: with
/// gradients on they take torch's products; linear is.
#include <ATen/Parallel.h>
#include <torch/types.h>

#include <algorithm>
#include <vector>

namespace gin::modules::detail {

/// True when the product kernel serves x: it runs here (sgemm_available), float32 CPU, no
/// TorchScript trace (export records torch's operators). Every module asks this and its own
/// options (gru_rollout.h) before taking its accelerated form, and grad mode to choose between
/// that form's plain forward and its autograd node.
bool kernels_available(const torch::Tensor& x);

/// out[M, N] (=|+=) a[M, K] w[K, N] + bias[N] (bias may be undefined), then ReLU if asked.
/// a and out need unit column stride (any row stride, overlapping rows allowed for a); w is
/// made contiguous. Rows are split over the intra-op threads when there are many.
void matmul_into(const torch::Tensor& out, const torch::Tensor& a, const torch::Tensor& w,
                 const torch::Tensor& bias, bool accumulate = false, bool relu = false);

/// out[M, N] (=|+=) a^T b with a [K, M] and b [K, N] (unit column strides): the weight
/// gradient of a product, a reduction over K rows that is split over the intra-op threads
/// (each sums its share of the rows, then the shares are added).
void matmul_tn_into(const torch::Tensor& out, const torch::Tensor& a, const torch::Tensor& b,
                    bool accumulate = false);

/// torch::linear (x [..., In], weight [Out, In], bias [Out] or undefined -> [..., Out]) on the
/// kernel products where kernels_available: plain without autograd, else one autograd node
/// whose backward is one product for the input and one transposed product for the weight.
/// Elsewhere torch::linear itself.
torch::Tensor linear(const torch::Tensor& x, const torch::Tensor& weight,
                     const torch::Tensor& bias);

/// fn(first row, rows, scratch) over blocks of `block` rows of a batch, the blocks split over the
/// intra-op threads; scratch holds block x width floats, reused across one thread's blocks.
/// For row-independent work (GRU steps) whose product and gates should stay in cache.
template <class Fn>
void for_row_blocks(int64_t batch, int64_t block, int64_t width, const Fn& fn) {
  const int64_t blocks = (batch + block - 1) / block;
  at::parallel_for(0, blocks, 1, [&](int64_t first, int64_t last) {
    std::vector<float> scratch(static_cast<size_t>(block * width));
    for (int64_t b = first; b < last; ++b) {
      const int64_t r0 = b * block;
      fn(r0, std::min(block, batch - r0), scratch);
    }
  });
}

/// a[M, K] w[K, N] + bias[N] -> a new contiguous [M, N].
torch::Tensor matmul(const torch::Tensor& a, const torch::Tensor& w, const torch::Tensor& bias,
                     bool relu = false);

}  // namespace gin::modules::detail
