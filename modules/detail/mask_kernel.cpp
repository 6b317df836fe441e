#include "modules/detail/mask_kernel.h"

namespace gin::modules::detail {

namespace {
inline uint32_t mix32(uint32_t x) {  // a 32-bit integer finaliser (xorshift-multiply rounds)
  x ^= x >> 16;
  x *= 0x7FEB352DU;
  x ^= x >> 15;
  x *= 0x846CA68BU;
  x ^= x >> 16;
  return x;
}
}  // namespace

__attribute__((target_clones("avx512f", "avx2", "default"))) void fill_bernoulli(
    float* out, int64_t count, int64_t first, uint64_t seed, uint32_t threshold, float value) {
  const uint32_t lo = static_cast<uint32_t>(seed), hi = static_cast<uint32_t>(seed >> 32);
  const uint32_t base = static_cast<uint32_t>(first);
  for (int64_t i = 0; i < count; ++i) {
    const uint32_t h = mix32(mix32((base + static_cast<uint32_t>(i)) ^ lo) ^ hi);
    out[i] = (h >> 8) < threshold ? value : 0.0f;
  }
}

}  // namespace gin::modules::detail
