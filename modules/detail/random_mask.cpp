#include "modules/detail/random_mask.h"

#include <ATen/CPUGeneratorImpl.h>
#include <ATen/Parallel.h>

#include <cmath>
#include <mutex>

#include "gin/error.h"

namespace gin::modules::detail {

namespace {
inline uint64_t splitmix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}
}  // namespace

torch::Tensor bernoulli_mask(torch::IntArrayRef sizes, double p, double value,
                             at::Generator& generator, const torch::TensorOptions& options) {
  GIN_CHECK(p >= 0.0 && p <= 1.0, "bernoulli_mask: p must be in [0, 1], got " << p);
  uint64_t seed;
  {
    std::lock_guard<std::mutex> lock(generator.mutex());
    seed = at::check_generator<at::CPUGeneratorImpl>(generator)->random64();
  }
  torch::Tensor mask = torch::empty(sizes, options.dtype(torch::kFloat).requires_grad(false));
  float* out = mask.data_ptr<float>();
  // Element i is kept when the top 24 bits of its hash, as a fraction, fall below p.
  const uint64_t threshold = static_cast<uint64_t>(std::llround(p * 16777216.0));
  const float v = static_cast<float>(value);
  at::parallel_for(0, mask.numel(), 65536, [&](int64_t begin, int64_t end) {
    for (int64_t i = begin; i < end; ++i)
      out[i] = (splitmix64(seed ^ (static_cast<uint64_t>(i) * 0xD1B54A32D192ED03ULL)) >> 40) <
                       threshold
                   ? v
                   : 0.0f;
  });
  return mask;
}

}  // namespace gin::modules::detail
