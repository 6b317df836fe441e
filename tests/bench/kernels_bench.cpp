// The product kernel (modules/detail/sgemm.h) on the shapes the encoder, the GRUs and their
// backward passes use, one thread, in GFLOP/s (counter gflops), in the instruction set
// kernel_isa() picks (GIN_KERNELS=avx2 runs the AVX2 form on an AVX-512 processor):
//   ./build/release/tests/bench/bench_kernels
// Prints figures only; where the kernels are off it reports that and skips.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "modules/detail/sgemm.h"

namespace gd = gin::modules::detail;

namespace {

std::vector<float> random_floats(int64_t n) {
  std::mt19937 gen(1);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<float> v(static_cast<size_t>(n));
  for (float& x : v) x = u(gen);
  return v;
}

/// Times product(a, b, c) for the shape (M, N, K) in the benchmark's arguments, A holding M*K
/// floats and B K*N, and reports GFLOP/s.
template <class Product>
void time_product(benchmark::State& state, const Product& product) {
  if (!gd::sgemm_available()) {
    state.SkipWithError(
        "the product kernels are off here (GIN_KERNELS, or neither AVX-512F nor AVX2)");
    return;
  }
  const int64_t m = state.range(0), n = state.range(1), k = state.range(2);
  const auto a = random_floats(m * k), b = random_floats(k * n);
  std::vector<float> c(static_cast<size_t>(m * n));
  for (auto _ : state) {
    product(m, n, k, a.data(), b.data(), c.data());
    benchmark::DoNotOptimize(c.data());
  }
  state.SetLabel(gd::kernel_isa_name(gd::kernel_isa()));
  state.counters["gflops"] =
      benchmark::Counter(2.0 * m * n * k * state.iterations() * 1e-9, benchmark::Counter::kIsRate);
}

/// C[M, N] = A[M, K] B[K, N].
void BM_Sgemm(benchmark::State& state) {
  time_product(state,
               [](int64_t m, int64_t n, int64_t k, const float* a, const float* b, float* c) {
                 gd::sgemm(m, n, k, a, k, b, n, nullptr, c, n, false, false);
               });
}
// Temporal conv (K = 5 x 64), 1x1 hop conv (K 64), GRU input / recurrent products (N 192), the
// recurrent products' backward (K 192), a 48-row GRU block step.
BENCHMARK(BM_Sgemm)
    ->Args({6000, 64, 320})
    ->Args({6000, 64, 64})
    ->Args({6000, 192, 64})
    ->Args({6000, 64, 192})
    ->Args({48, 192, 64})
    ->Args({48, 64, 192});

/// C[M, N] = A^T B with A [K, M], B [K, N]: the weight gradients (K = rows).
void BM_SgemmTn(benchmark::State& state) {
  time_product(state, [](int64_t m, int64_t n, int64_t k, const float* a, const float* b,
                         float* c) { gd::sgemm_tn(m, n, k, a, m, b, n, c, n, false); });
}
BENCHMARK(BM_SgemmTn)
    ->Args({320, 64, 6000})
    ->Args({64, 64, 6000})
    ->Args({192, 64, 48})
    ->Args({192, 64, 6000});

}  // namespace

BENCHMARK_MAIN();
