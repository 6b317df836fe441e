#include "modules/detail/matmul.h"

#include <ATen/Parallel.h>
#include <algorithm>
#include <torch/csrc/jit/frontend/tracer.h>

#include "gin/error.h"
#include "modules/detail/sgemm.h"

namespace gin::modules::detail {

bool kernel_path(const torch::Tensor& x) {
  return !torch::GradMode::is_enabled() && !torch::jit::tracer::isTracing() &&
         x.device().is_cpu() && x.scalar_type() == torch::kFloat;
}

namespace {
/// The torch fallback of both products: same results to float rounding.
void torch_product_into(const torch::Tensor& out, const torch::Tensor& a, const torch::Tensor& w,
                        const torch::Tensor& bias, bool accumulate, bool relu) {
  torch::Tensor y = torch::matmul(a, w);
  if (bias.defined()) y.add_(bias);
  if (accumulate) y.add_(out);
  if (relu) y.relu_();
  out.copy_(y);
}

/// Rows (or groups of `rows_each` rows) per task: about 2 M multiply-adds, whole 6-row tiles.
int64_t grain_for(int64_t k, int64_t n, int64_t rows_each) {
  const int64_t rows = std::max<int64_t>(6, 2000000 / std::max<int64_t>(1, k * n) / 6 * 6);
  return std::max<int64_t>(1, rows / std::max<int64_t>(1, rows_each));
}
}  // namespace

void matmul_into(const torch::Tensor& out, const torch::Tensor& a, const torch::Tensor& w,
                 const torch::Tensor& bias, bool accumulate, bool relu) {
  GIN_CHECK(a.dim() == 2 && w.dim() == 2 && out.dim() == 2 && a.size(1) == w.size(0) &&
                out.size(0) == a.size(0) && out.size(1) == w.size(1),
            "matmul: a [M, K], w [K, N], out [M, N] expected, got " << a.sizes() << ", "
                                                                    << w.sizes() << ", "
                                                                    << out.sizes());
  const int64_t m = a.size(0), k = a.size(1), n = w.size(1);
  const bool unit = (a.stride(1) == 1 || k == 1) && (out.stride(1) == 1 || n == 1);
  if (!sgemm_available() || !unit || !kernel_path(a)) {
    torch_product_into(out, a, w, bias, accumulate, relu);
    return;
  }
  const torch::Tensor wc = w.contiguous();
  const torch::Tensor bc = bias.defined() ? bias.contiguous() : torch::Tensor();
  const float* ap = a.data_ptr<float>();
  const float* wp = wc.data_ptr<float>();
  const float* bp = bc.defined() ? bc.data_ptr<float>() : nullptr;
  float* op = out.data_ptr<float>();
  const int64_t lda = a.stride(0), ldo = out.stride(0);
  at::parallel_for(0, m, grain_for(k, n, 1), [&](int64_t begin, int64_t end) {
    sgemm(end - begin, n, k, ap + begin * lda, lda, wp, n, bp, op + begin * ldo, ldo, accumulate,
          relu);
  });
}

void batched_matmul_into(const torch::Tensor& out, const torch::Tensor& a, const torch::Tensor& w,
                         const torch::Tensor& bias, bool accumulate, bool relu) {
  GIN_CHECK(a.dim() == 3 && w.dim() == 2 && out.dim() == 3 && a.size(2) == w.size(0) &&
                out.size(0) == a.size(0) && out.size(1) == a.size(1) && out.size(2) == w.size(1),
            "batched matmul: a [G, M, K], w [K, N], out [G, M, N] expected, got "
                << a.sizes() << ", " << w.sizes() << ", " << out.sizes());
  const int64_t groups = a.size(0), m = a.size(1), k = a.size(2), n = w.size(1);
  const bool unit = (a.stride(2) == 1 || k == 1) && (out.stride(2) == 1 || n == 1);
  if (!sgemm_available() || !unit || !kernel_path(a)) {
    torch_product_into(out, a, w, bias, accumulate, relu);
    return;
  }
  const torch::Tensor wc = w.contiguous();
  const torch::Tensor bc = bias.defined() ? bias.contiguous() : torch::Tensor();
  const float* ap = a.data_ptr<float>();
  const float* wp = wc.data_ptr<float>();
  const float* bp = bc.defined() ? bc.data_ptr<float>() : nullptr;
  float* op = out.data_ptr<float>();
  at::parallel_for(0, groups, grain_for(k, n, m), [&](int64_t begin, int64_t end) {
    for (int64_t g = begin; g < end; ++g)
      sgemm(m, n, k, ap + g * a.stride(0), a.stride(1), wp, n, bp, op + g * out.stride(0),
            out.stride(1), accumulate, relu);
  });
}

torch::Tensor matmul(const torch::Tensor& a, const torch::Tensor& w, const torch::Tensor& bias,
                     bool relu) {
  torch::Tensor out = torch::empty({a.size(0), w.size(1)}, a.options());
  matmul_into(out, a, w, bias, false, relu);
  return out;
}

}  // namespace gin::modules::detail
