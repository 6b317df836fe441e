#include "modules/detail/matmul.h"

#include <ATen/Parallel.h>
#include <algorithm>
#include <vector>
#include <torch/csrc/autograd/custom_function.h>
#include <torch/csrc/jit/frontend/tracer.h>

#include "gin/error.h"
#include "modules/detail/sgemm.h"

namespace gin::modules::detail {

bool kernels_available(const torch::Tensor& x) {
  return !torch::jit::tracer::isTracing() && x.device().is_cpu() &&
         x.scalar_type() == torch::kFloat && sgemm_available();
}

namespace {
/// The plain (not differentiable) products may run on the kernel for x.
bool plain_kernel(const torch::Tensor& x) {
  return !torch::GradMode::is_enabled() && kernels_available(x);
}

/// The torch fallback of the products: same results to float rounding.
void torch_product_into(const torch::Tensor& out, const torch::Tensor& a, const torch::Tensor& w,
                        const torch::Tensor& bias, bool accumulate, bool relu) {
  torch::Tensor y = torch::matmul(a, w);
  if (bias.defined()) y.add_(bias);
  if (accumulate) y.add_(out);
  if (relu) y.relu_();
  out.copy_(y);
}

/// w [K, N] and bias [N] (or undefined) made contiguous, with their raw pointers.
struct Weights {
  Weights(const torch::Tensor& weight, const torch::Tensor& bias_)
      : w(weight.contiguous()), bias(bias_.defined() ? bias_.contiguous() : torch::Tensor()) {}
  const float* wp() const { return w.data_ptr<float>(); }
  const float* bp() const { return bias.defined() ? bias.data_ptr<float>() : nullptr; }
  torch::Tensor w, bias;
};

/// Rows per task: about 2 M multiply-adds, whole 6-row tiles.
int64_t grain_for(int64_t k, int64_t n) {
  return std::max<int64_t>(6, 2000000 / std::max<int64_t>(1, k * n) / 6 * 6);
}
}  // namespace

void matmul_into(const torch::Tensor& out, const torch::Tensor& a, const torch::Tensor& w,
                 const torch::Tensor& bias, bool accumulate, bool relu) {
  GIN_CHECK(a.dim() == 2 && w.dim() == 2 && out.dim() == 2 && a.size(1) == w.size(0) &&
                out.size(0) == a.size(0) && out.size(1) == w.size(1),
            "matmul: a [M, K], w [K, N], out [M, N] expected, got "
                << a.sizes() << ", " << w.sizes() << ", " << out.sizes());
  const int64_t m = a.size(0), k = a.size(1), n = w.size(1);
  const bool unit = (a.stride(1) == 1 || k == 1) && (out.stride(1) == 1 || n == 1);
  if (!unit || !plain_kernel(a)) {
    torch_product_into(out, a, w, bias, accumulate, relu);
    return;
  }
  const Weights prepared(w, bias);
  const float *ap = a.data_ptr<float>(), *wp = prepared.wp(), *bp = prepared.bp();
  float* op = out.data_ptr<float>();
  const int64_t lda = a.stride(0), ldo = out.stride(0);
  at::parallel_for(0, m, grain_for(k, n), [&](int64_t begin, int64_t end) {
    sgemm(end - begin, n, k, ap + begin * lda, lda, wp, n, bp, op + begin * ldo, ldo, accumulate,
          relu);
  });
}

void matmul_tn_into(const torch::Tensor& out, const torch::Tensor& a, const torch::Tensor& b,
                    bool accumulate) {
  GIN_CHECK(a.dim() == 2 && b.dim() == 2 && out.dim() == 2 && a.size(0) == b.size(0) &&
                out.size(0) == a.size(1) && out.size(1) == b.size(1),
            "matmul_tn: a [K, M], b [K, N], out [M, N] expected, got "
                << a.sizes() << ", " << b.sizes() << ", " << out.sizes());
  const int64_t k = a.size(0), m = a.size(1), n = b.size(1);
  const bool unit =
      (a.stride(1) == 1 || m == 1) && (b.stride(1) == 1 || n == 1) && out.is_contiguous();
  if (!unit || !plain_kernel(a)) {
    torch_product_into(out, a.t(), b, torch::Tensor(), accumulate, false);
    return;
  }
  const float* ap = a.data_ptr<float>();
  const float* bp = b.data_ptr<float>();
  const int64_t lda = a.stride(0), ldb = b.stride(0);
  const int threads = at::get_num_threads();
  const int64_t per_thread = (k + threads - 1) / threads;
  if (threads == 1 || k * m * n < 4000000 || per_thread < 256) {
    sgemm_tn(m, n, k, ap, lda, bp, ldb, out.data_ptr<float>(), n, accumulate);
    return;
  }
  // One partial sum per thread over its share of the K rows, then added in a fixed order.
  const torch::Tensor partial = torch::empty({threads, m, n}, out.options());
  at::parallel_for(0, threads, 1, [&](int64_t begin, int64_t end) {
    for (int64_t t = begin; t < end; ++t) {
      const int64_t p0 = t * per_thread, len = std::min(k, p0 + per_thread) - p0;
      float* dst = partial[t].data_ptr<float>();
      if (len <= 0) {
        std::fill(dst, dst + m * n, 0.0f);
        continue;
      }
      sgemm_tn(m, n, len, ap + p0 * lda, lda, bp + p0 * ldb, ldb, dst, n, false);
    }
  });
  const torch::Tensor total = partial.sum(0);
  if (accumulate)
    out.add_(total);
  else
    out.copy_(total);
}

torch::Tensor matmul(const torch::Tensor& a, const torch::Tensor& w, const torch::Tensor& bias,
                     bool relu) {
  torch::Tensor out = torch::empty({a.size(0), w.size(1)}, a.options());
  matmul_into(out, a, w, bias, false, relu);
  return out;
}

namespace {
struct LinearFunction : public torch::autograd::Function<LinearFunction> {
  static torch::Tensor forward(torch::autograd::AutogradContext* ctx, const torch::Tensor& x2d,
                               const torch::Tensor& weight, const torch::Tensor& bias) {
    ctx->save_for_backward({x2d, weight});
    ctx->saved_data["bias"] = bias.numel() > 0;
    return matmul(x2d, weight.t(), bias.numel() > 0 ? bias : torch::Tensor());
  }
  static torch::autograd::tensor_list backward(torch::autograd::AutogradContext* ctx,
                                               torch::autograd::tensor_list grads) {
    const auto saved = ctx->get_saved_variables();
    const torch::Tensor& x2d = saved[0];
    const torch::Tensor weight = saved[1].contiguous();
    const torch::Tensor dy = grads[0].contiguous();
    const torch::Tensor dx = matmul(dy, weight, torch::Tensor());  // [M, In]
    const torch::Tensor dw = torch::empty_like(weight);
    matmul_tn_into(dw, dy, x2d);  // dy^T x: [Out, In]
    const torch::Tensor db = ctx->saved_data["bias"].toBool() ? dy.sum(0) : torch::Tensor();
    return {dx, dw, db};
  }
};
}  // namespace

torch::Tensor linear(const torch::Tensor& x, const torch::Tensor& weight,
                     const torch::Tensor& bias) {
  // A few rows (acting): OpenBLAS reads the weight transposed in place, where the kernel would
  // first copy it (a 256 x 256 copy costs more than a product of one row).
  constexpr int64_t kMinRows = 32;
  if (!kernels_available(x) || x.dim() < 1 || x.size(-1) != weight.size(1) ||
      x.numel() < kMinRows * x.size(-1))
    return torch::linear(x, weight, bias);
  std::vector<int64_t> shape = x.sizes().vec();
  shape.back() = weight.size(0);
  const torch::Tensor x2d = x.reshape({-1, x.size(-1)});
  const torch::Tensor x_rows = x2d.stride(1) == 1 ? x2d : x2d.contiguous();
  if (!torch::GradMode::is_enabled()) return matmul(x_rows, weight.t(), bias).view(shape);
  // LibTorch 1.13's custom functions take no undefined tensor: an empty one stands for "none".
  const torch::Tensor b = bias.defined() ? bias : torch::empty({0}, x.options());
  return LinearFunction::apply(x_rows, weight, b).view(shape);
}

}  // namespace gin::modules::detail
