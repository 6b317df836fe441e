#pragma once
/// Bernoulli masks for dropout and teacher forcing, drawn in parallel and reproducibly.
///
/// torch's bernoulli_ on this build draws element by element from the generator's Mersenne
/// twister on one thread (about 5 ns an element: 40 ms of each paper-size prediction update).
/// Here one 64-bit seed is drawn from the caller's generator per mask, and element i is decided
/// by a 32-bit integer hash of (seed, i) (mask_kernel.h, vectorised): the same values for any thread count, a generator that
/// advances by one draw per mask (so checkpoints and seeds behave as before).
#include <ATen/core/Generator.h>
#include <torch/types.h>

namespace gin::modules::detail {

/// A float tensor of `sizes` whose elements are `value` with probability p, else 0.
torch::Tensor bernoulli_mask(torch::IntArrayRef sizes, double p, double value,
                             at::Generator& generator, const torch::TensorOptions& options);

/// bernoulli_mask into an existing contiguous float tensor: the same values as
/// bernoulli_mask(out.sizes(), ...) from the same generator state, one draw.
void bernoulli_fill(const torch::Tensor& out, double p, double value, at::Generator& generator);

}  // namespace gin::modules::detail
