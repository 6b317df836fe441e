#include "modules/detail/tall_linear.h"

#include "gin/error.h"

namespace gin::modules::detail {

namespace {
/// Rows per image: a divisor of m in [16, 256], largest first; 0 when there is none.
int64_t rows_per_image(int64_t m) {
  for (int64_t r = 256; r >= 16; --r)
    if (m % r == 0) return r;
  return 0;
}
}  // namespace

bool uses_tall_linear(int64_t rows, int64_t in) {
  return rows >= kTallLinearMinRows && in <= kTallLinearMaxIn && rows_per_image(rows) > 0;
}

torch::Tensor tall_linear(const torch::Tensor& x, const torch::Tensor& weight,
                          const torch::Tensor& bias) {
  GIN_CHECK(x.dim() == 2 && weight.dim() == 2 && x.size(1) == weight.size(1),
            "tall_linear: x [M, " << weight.size(1) << "] expected, got " << x.sizes());
  const int64_t m = x.size(0), in = x.size(1), out = weight.size(0);
  if (!uses_tall_linear(m, in) || !x.device().is_cpu() || x.scalar_type() != torch::kFloat)
    return torch::linear(x, weight, bias);
  const int64_t r = rows_per_image(m);
  // [M, In] rows are the memory of a channels-last [M / r, In, r, 1] batch of images: a 1x1
  // convolution. oneDNN is fastest with a few hundred positions per image (measured: one image
  // of M positions or M images of one position are about 10x slower).
  const torch::Tensor images = x.contiguous().view({m / r, r, 1, in}).permute({0, 3, 1, 2});
  const torch::Tensor y = torch::conv2d(images, weight.reshape({out, in, 1, 1}), bias);
  // Channels-last [M / r, Out, r, 1] is [M, Out] row-major memory: contiguous() is a no-op then.
  return y.permute({0, 2, 3, 1}).reshape({m, out}).contiguous();
}

}  // namespace gin::modules::detail
