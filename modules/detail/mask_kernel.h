#pragma once
/// The element loop of bernoulli_mask (random_mask.h), vectorised (no torch headers).
#include <cstdint>

namespace gin::modules::detail {

/// out[i] = value when hash(seed, first + i) < threshold (a 24-bit fraction times 2^24), else
/// 0, for i in [0, count). The hash: two rounds of a 32-bit integer finaliser keyed by the two
/// halves of the seed; the same values whatever the split into calls.
void fill_bernoulli(float* out, int64_t count, int64_t first, uint64_t seed, uint32_t threshold,
                    float value);

}  // namespace gin::modules::detail
