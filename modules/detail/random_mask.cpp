#include "modules/detail/random_mask.h"

#include <ATen/CPUGeneratorImpl.h>
#include <ATen/Parallel.h>

#include <cmath>
#include <mutex>

#include "gin/error.h"
#include "modules/detail/mask_kernel.h"

namespace gin::modules::detail {

void bernoulli_fill(const torch::Tensor& mask, double p, double value, at::Generator& generator) {
  GIN_CHECK(p >= 0.0 && p <= 1.0, "bernoulli_mask: p must be in [0, 1], got " << p);
  GIN_CHECK(mask.scalar_type() == torch::kFloat && mask.is_contiguous(),
            "bernoulli_fill: the mask must be a contiguous float tensor");
  GIN_CHECK(mask.numel() < (int64_t{1} << 32), "bernoulli_mask: at most 2^32 elements");
  uint64_t seed;
  {
    std::lock_guard<std::mutex> lock(generator.mutex());
    seed = at::check_generator<at::CPUGeneratorImpl>(generator)->random64();
  }
  float* out = mask.data_ptr<float>();
  // Element i is kept when the top 24 bits of its hash, as a fraction, fall below p.
  const auto threshold = static_cast<uint32_t>(std::llround(p * 16777216.0));
  const float v = static_cast<float>(value);
  at::parallel_for(0, mask.numel(), 65536, [&](int64_t begin, int64_t end) {
    fill_bernoulli(out + begin, end - begin, begin, seed, threshold, v);
  });
}

torch::Tensor bernoulli_mask(torch::IntArrayRef sizes, double p, double value,
                             at::Generator& generator, const torch::TensorOptions& options) {
  torch::Tensor mask = torch::empty(sizes, options.dtype(torch::kFloat).requires_grad(false));
  bernoulli_fill(mask, p, value, generator);
  return mask;
}

}  // namespace gin::modules::detail
