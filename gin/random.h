#pragma once
/// Uniform doubles from a 64-bit engine, independent of the standard library's distribution
/// implementations (so that every platform draws the same sequence).
#include <random>

namespace gin {

/// Uniform in [0, 1): the top 53 bits of one draw.
inline double unit_uniform(std::mt19937_64& engine) {
  return static_cast<double>(engine() >> 11) * (1.0 / 9007199254740992.0);
}

}  // namespace gin
