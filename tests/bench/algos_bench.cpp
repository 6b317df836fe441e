// Update timings of the agents (ms per update), with where the time goes, and acting at batch 1
// (us per act(), the learner's own cost of one environment step).
//   ./build/release/tests/bench/bench_algos       (OpenBLAS at 1 thread, gin's malloc settings)
//   GIN_BENCH_MALLOPT=0 ./build/release/tests/bench/bench_algos   (glibc's default malloc)
//   GIN_BENCH_PROFILE=trace.json ./build/release/tests/bench/bench_algos  (one profiled update)
// Cases: GIN full update (prediction + WCSAC) at the paper sizes (batch 500, N 10, H 24, T 24,
// 64 channels, 3 blocks, GRU 2 x 64, H_g 256, MLPs 256) and at the CPU preset
// (experiments/configs/gin.yaml: batch 128, H 12, T 12); SAC and WCSAC at batch 256. Each at 1
// and 2 torch threads; the CPU preset also with algo.prediction_every 4. The replay is filled from the synthetic interacting-traffic toy (every
// node slot filled most of the time). Counters: sample/graph/encode/prediction/rl ms per update and
// minor page faults per update. Prints figures only.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cstdlib>
#include <memory>

#include "algos/agent.h"
#include "algos/wcsac.h"
#include "tests/fixtures/toy_envs.h"
#include "experiments/cli.h"
#include "gin/process.h"
#include "gin/config.h"

namespace {

using namespace gin::algos;

long minor_faults() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}

gin::Config gin_config(bool paper) {
  gin::Config c;  // defaults are the paper's network sizes
  c.algo.name = gin::AlgoKind::gin;
  c.model.encoder = gin::EncoderKind::social;
  c.model.head = gin::HeadKind::dap;
  c.algo.batch_size = paper ? 500 : 128;
  c.features.history = paper ? 24 : 12;
  c.features.horizon = paper ? 24 : 12;
  c.train.replay_size = 5000;
  return c;
}

gin::Config mlp_config(const std::string& name) {
  gin::Config c;
  c.algo.name = gin::config::named<gin::AlgoKind>(name);
  c.model.encoder = gin::EncoderKind::none;
  c.model.head = gin::HeadKind::maxpool;
  c.algo.batch_size = 256;
  c.train.replay_size = 5000;
  return c;
}

std::unique_ptr<Wcsac> filled_agent(const gin::Config& config, long steps) {
  auto agent = make_agent(config);
  toy::InteractingTrafficToy env(24);
  std::uint64_t episode = 0;
  auto obs = env.reset(episode);
  gin::algos::ActingState acting;
  for (long t = 0; t < steps; ++t) {
    const auto act = agent->act(acting, obs.frame, obs.path, ActMode::kUniform);
    const auto r = env.step(act.action);
    agent->observe({obs.frame, obs.path, act.action, r.reward, r.cost, act.aux_cost, r.terminated,
                    r.truncated, r.observation.frame, r.observation.path});
    if (r.truncated || r.terminated) {
      obs = env.reset(++episode);
      acting.reset();
    } else {
      obs = r.observation;
    }
  }
  return agent;
}

void run_updates(benchmark::State& state, const gin::Config& config) {
  torch::set_num_threads(static_cast<int>(state.range(0)));
  auto agent = filled_agent(config, 1200);
  // Warm-up, untimed: until two updates in a row take no new pages (at most 12). The heap grows
  // to its working size over the first updates (the allocator's free lists settle on a
  // layout), a one-off cost of ~25k page faults that a training run pays once, not per update.
  int warmup = 0, quiet = 0;
  while (warmup < 12 && quiet < 2) {
    const long before = minor_faults();
    agent->update();
    ++warmup;
    quiet = minor_faults() == before ? quiet + 1 : 0;
  }
  double sample = 0, graph = 0, encode = 0, prediction = 0, rl = 0;
  long faults = 0, n = 0;
  for (auto _ : state) {
    const long f0 = minor_faults();
    const UpdateStats s = agent->update();
    faults += minor_faults() - f0;
    sample += s.sample_ms;
    graph += s.graph_ms;
    encode += s.encode_ms;
    prediction += s.prediction_ms;
    rl += s.rl_ms;
    ++n;
  }
  state.counters["sample_ms"] = sample / n;
  state.counters["graph_ms"] = graph / n;
  state.counters["encode_ms"] = encode / n;
  state.counters["prediction_ms"] = prediction / n;
  state.counters["rl_ms"] = rl / n;
  state.counters["page_faults"] = static_cast<double>(faults) / n;
  state.counters["threads"] = static_cast<double>(state.range(0));
  state.counters["warmup"] = warmup;
}

/// One act() at batch 1 per iteration, as a training step acts (kSample) or an evaluation
/// (kDeterministic), on the toy's frames; for GIN with the hazard cost on (aux_cost_start 0:
/// the predictor's rollout runs at every step, as it does in training after aux_cost_start).
void run_acting(benchmark::State& state, gin::Config config, ActMode mode) {
  torch::set_num_threads(1);
  config.algo.aux_cost_start = 0;
  auto agent = make_agent(config);
  toy::InteractingTrafficToy env(24);
  std::uint64_t episode = 0;
  auto obs = env.reset(episode);
  ActingState acting;
  long steps = 0;
  for (auto _ : state) {
    const ActResult act = agent->act(acting, obs.frame, obs.path, mode);
    state.PauseTiming();
    const auto r = env.step(act.action);
    if (r.truncated || r.terminated) {
      obs = env.reset(++episode);
      acting.reset();
    } else {
      obs = r.observation;
    }
    ++steps;
    state.ResumeTiming();
  }
  state.counters["acts"] = static_cast<double>(steps);
}

void BM_GinActSampleCpuPreset(benchmark::State& state) {
  run_acting(state, gin_config(false), ActMode::kSample);
}
void BM_GinActDeterministicCpuPreset(benchmark::State& state) {
  run_acting(state, gin_config(false), ActMode::kDeterministic);
}
void BM_GinActSamplePaper(benchmark::State& state) {
  run_acting(state, gin_config(true), ActMode::kSample);
}
void BM_SacActSample(benchmark::State& state) {
  run_acting(state, mlp_config("sac"), ActMode::kSample);
}

void BM_GinUpdatePaper(benchmark::State& state) { run_updates(state, gin_config(true)); }
void BM_GinUpdateCpuPreset(benchmark::State& state) { run_updates(state, gin_config(false)); }
/// The CPU preset with one prediction step every 4 updates (algo.prediction_every), averaged
/// over whole cycles of 4.
void BM_GinUpdateCpuPresetPredictionEvery4(benchmark::State& state) {
  gin::Config c = gin_config(false);
  c.algo.prediction_every = 4;
  run_updates(state, c);
}
void BM_SacUpdate256(benchmark::State& state) { run_updates(state, mlp_config("sac")); }
void BM_WcsacUpdate256(benchmark::State& state) { run_updates(state, mlp_config("wcsac")); }

BENCHMARK(BM_GinActSampleCpuPreset)->Iterations(2000)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_GinActDeterministicCpuPreset)
    ->Iterations(2000)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();
BENCHMARK(BM_GinActSamplePaper)->Iterations(1000)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_SacActSample)->Iterations(5000)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_GinUpdatePaper)
    ->Arg(1)
    ->Arg(2)
    ->Iterations(5)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_GinUpdateCpuPreset)
    ->Arg(1)
    ->Arg(2)
    ->Iterations(20)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_GinUpdateCpuPresetPredictionEvery4)
    ->Arg(1)
    ->Arg(2)
    ->Iterations(20)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_SacUpdate256)
    ->Arg(1)
    ->Arg(2)
    ->Iterations(50)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_WcsacUpdate256)
    ->Arg(1)
    ->Arg(2)
    ->Iterations(50)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

/// GIN_BENCH_PROFILE=FILE.json [GIN_BENCH_PROFILE_PAPER=1]: writes a chrome trace of one GIN
/// update (after a warm-up) instead of running the benchmarks.
int profile_one_update(const char* path) {
  const char* paper = std::getenv("GIN_BENCH_PROFILE_PAPER");
  torch::set_num_threads(1);
  auto agent = filled_agent(gin_config(paper && std::string(paper) == "1"), 1200);
  agent->update();
  {
    torch::autograd::profiler::RecordProfile profile(path);
    agent->update();
  }
  return 0;
}

int main(int argc, char** argv) {
  gin::limit_blas_threads();
  // The gin executable's allocator settings, unless GIN_BENCH_MALLOPT=0 asks for glibc's.
  if (const char* m = std::getenv("GIN_BENCH_MALLOPT"); !m || std::string(m) != "0")
    gin::tune_allocator();
  if (const char* p = std::getenv("GIN_BENCH_PROFILE")) return profile_one_update(p);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
