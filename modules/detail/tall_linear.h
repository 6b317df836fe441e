#pragma once
/// y = x W^T + b for tall inputs (many rows, few columns), through oneDNN.
///
/// Debian's OpenBLAS runs these shapes far below its peak: [240000, 64] x [64, 192] took 226 to
/// 550 ms on one thread here (11-26 GFLOP/s), the same product as a 1x1 channels-last
/// convolution in oneDNN about 35 ms, and a GRU step [10000, 64] x [64, 192] 1.3 ms instead of
/// 2.9. Small or wide inputs keep torch::linear (OpenBLAS is the faster one for the 256-wide
/// MLPs). Differentiable; results equal torch::linear to float rounding.
#include <torch/types.h>

namespace gin::modules::detail {

/// The oneDNN path is taken from this many rows, for inputs at most kTallLinearMaxIn wide, when
/// M has a divisor in [16, 256] (the rows per image).
constexpr int64_t kTallLinearMinRows = 4096;
constexpr int64_t kTallLinearMaxIn = 128;

/// True when tall_linear takes the oneDNN path for x [rows, in].
bool uses_tall_linear(int64_t rows, int64_t in);

/// x [M, In] (any strides), weight [Out, In], bias [Out] or undefined -> [M, Out] contiguous.
torch::Tensor tall_linear(const torch::Tensor& x, const torch::Tensor& weight,
                          const torch::Tensor& bias);

}  // namespace gin::modules::detail
