// Matrix products through Debian's libtorch, which calls the system BLAS chosen by
// update-alternatives (libblas.so.3). Used to pick the BLAS the set-up installs.
#include <benchmark/benchmark.h>
#include <torch/torch.h>

static void BM_Matmul(benchmark::State& state) {
  torch::set_num_threads(1);
  const int64_t n = state.range(0);
  auto a = torch::randn({n, n});
  auto b = torch::randn({n, n});
  for (auto _ : state) {
    auto c = torch::mm(a, b);
    benchmark::DoNotOptimize(c.data_ptr<float>());
  }
  state.counters["GFLOP/s"] =
      benchmark::Counter(2.0 * n * n * n * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Matmul)->Arg(64)->Arg(256)->Arg(512)->Unit(benchmark::kMicrosecond);

// The shape of a critic layer at batch 256: [256, 261] x [261, 256].
static void BM_CriticLayer(benchmark::State& state) {
  torch::set_num_threads(1);
  auto x = torch::randn({256, 261});
  auto w = torch::randn({256, 261});
  for (auto _ : state) {
    auto y = torch::nn::functional::linear(x, w);
    benchmark::DoNotOptimize(y.data_ptr<float>());
  }
}
BENCHMARK(BM_CriticLayer)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
