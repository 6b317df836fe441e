// Environment throughput: env steps per second on the default map with 40 NPCs at dt 0.1 s,
// Frame and F_k extraction included (they are part of every step). Prints figures only.
//   ./build/<dir>/tests/bench/bench_env
// BM_EnvStepRandom      random policy, resets excluded from the timing (paused)
// BM_EnvStepRandomWithResets  random policy, resets included (random episodes are short)
// BM_EnvStepRule        rule driver (long episodes, NPCs re-inserted around the ego)
// BM_EnvReset           one reset: SUMO reload, route planning, NPC insertion
// BM_Env*/worker        NavigationEnv: the simulator in its gin-env-worker process (what the
//                       project runs), one message exchange per step
// BM_Env*/in_process    InProcessEnv: libsumo in this process (what the worker runs; the
//                       ceiling, and the figure before the simulator moved out)
// BM_Pool*/K            EnvPool of K environments (K simulator processes) stepped as one
//                       batch (send to all, then receive from all); steps_per_s is the
//                       aggregate over the K environments, per_env_steps_per_s its K-th part.
//                       Resets excluded (paused), as in BM_EnvStepRandom and BM_EnvStepRule
#include <benchmark/benchmark.h>

#include <memory>
#include <random>
#include <vector>

#include "envs/env_pool.h"
#include "envs/navigation_env.h"
#include "envs/rule_driver.h"
#include "envs/sumo/in_process_env.h"
#include "gin/options/env.h"
#include "gin/random.h"

namespace {

constexpr int kNpcs = 40;
constexpr double kDt = 0.1;

gin::EnvOptions bench_options() {
  gin::EnvOptions o;
  o.npc_count = kNpcs;
  o.dt = kDt;
  return o;
}

/// One environment of each kind, shared by the benchmarks (libsumo: one InProcessEnv per
/// process).
template <class Env>
Env& env() {
  static Env instance(bench_options(), 1);
  return instance;
}

double uniform(std::mt19937_64& rng) { return -1.0 + 2.0 * gin::unit_uniform(rng); }

template <class Env>
void run_random(benchmark::State& state, bool time_resets) {
  auto& e = env<Env>();
  std::mt19937_64 rng(7);
  std::uint64_t seed = 0;
  e.reset(seed++);
  long long steps = 0, episodes = 0, agents = 0;
  for (auto _ : state) {
    const auto r = e.step({uniform(rng), uniform(rng)});
    benchmark::DoNotOptimize(r.observation.path_features);
    agents += static_cast<long long>(r.observation.frame.agents.size());
    ++steps;
    if (r.terminated || r.truncated) {
      ++episodes;
      if (!time_resets) state.PauseTiming();
      e.reset(seed++);
      if (!time_resets) state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(steps);
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["mean_episode_steps"] =
      episodes > 0 ? static_cast<double>(steps) / episodes : static_cast<double>(steps);
  state.counters["mean_agents_in_frame"] = static_cast<double>(agents) / std::max(1LL, steps);
  state.counters["live_npcs"] = e.live_npc_count();
}

template <class Env>
void BM_EnvStepRandom(benchmark::State& state) {
  run_random<Env>(state, false);
}
template <class Env>
void BM_EnvStepRandomWithResets(benchmark::State& state) {
  run_random<Env>(state, true);
}

template <class Env>
void BM_EnvStepRule(benchmark::State& state) {
  auto& e = env<Env>();
  gin::envs::RuleDriver driver(e.options(), e.network());
  std::uint64_t seed = 1000;
  auto obs = e.reset(seed++);
  long long steps = 0, agents = 0, npcs = 0;
  for (auto _ : state) {
    const auto r = e.step(driver.act(obs, e.route()));
    obs = r.observation;
    agents += static_cast<long long>(obs.frame.agents.size());
    npcs += e.live_npc_count();
    ++steps;
    if (r.terminated || r.truncated) {
      state.PauseTiming();
      obs = e.reset(seed++);
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(steps);
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["mean_agents_in_frame"] = static_cast<double>(agents) / std::max(1LL, steps);
  state.counters["mean_live_npcs"] = static_cast<double>(npcs) / std::max(1LL, steps);
}

template <class Env>
void BM_EnvReset(benchmark::State& state) {
  auto& e = env<Env>();
  std::uint64_t seed = 5000;
  for (auto _ : state) benchmark::DoNotOptimize(e.reset(seed++));
  state.counters["live_npcs_after_reset"] = e.live_npc_count();
}

/// K environments stepped together, random or rule policy; `policy_rule` picks.
void run_pool(benchmark::State& state, bool policy_rule) {
  const int k = static_cast<int>(state.range(0));
  gin::envs::EnvPool pool(bench_options(), 1, k);
  std::vector<gin::envs::RuleDriver> drivers(
      static_cast<std::size_t>(k), gin::envs::RuleDriver(bench_options(), pool.env(0).network()));
  std::vector<std::mt19937_64> rngs;
  std::vector<gin::envs::Observation> obs(static_cast<std::size_t>(k));
  std::uint64_t seed = policy_rule ? 1000 : 0;
  std::vector<gin::envs::EnvPool::ResetRequest> resets;
  for (int e = 0; e < k; ++e) {
    rngs.emplace_back(7 + e);
    resets.push_back({e, seed++});
  }
  auto first = pool.reset(resets);
  for (int e = 0; e < k; ++e)
    obs[static_cast<std::size_t>(e)] = first[static_cast<std::size_t>(e)].observation;
  long long steps = 0;
  std::vector<gin::envs::EnvPool::StepRequest> batch(static_cast<std::size_t>(k));
  for (auto _ : state) {
    for (int e = 0; e < k; ++e) {
      const auto i = static_cast<std::size_t>(e);
      batch[i].env = e;
      batch[i].action = policy_rule ? drivers[i].act(obs[i], pool.env(e).route())
                                    : std::array<double, 2>{uniform(rngs[i]), uniform(rngs[i])};
    }
    auto out = pool.step(batch);
    steps += k;
    resets.clear();
    for (int e = 0; e < k; ++e) {
      const auto i = static_cast<std::size_t>(e);
      if (!out[i].ok()) state.SkipWithError(out[i].error.c_str());
      obs[i] = std::move(out[i].result.observation);
      if (out[i].result.terminated || out[i].result.truncated || !out[i].ok())
        resets.push_back({e, seed++});
    }
    if (!resets.empty()) {
      state.PauseTiming();
      const auto again = pool.reset(resets);
      for (std::size_t j = 0; j < resets.size(); ++j)
        obs[static_cast<std::size_t>(resets[j].env)] = again[j].observation;
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(steps);
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["per_env_steps_per_s"] =
      benchmark::Counter(static_cast<double>(steps) / k, benchmark::Counter::kIsRate);
}

void BM_PoolStepRandom(benchmark::State& state) { run_pool(state, false); }
void BM_PoolStepRule(benchmark::State& state) { run_pool(state, true); }

using Worker = gin::envs::NavigationEnv;
using InProcess = gin::envs::InProcessEnv;
// Interleaved (worker, in-process) so that both see the same machine load; real time, since
// the worker's CPU time is not this process's.
BENCHMARK_TEMPLATE(BM_EnvStepRandom, Worker)
    ->Name("BM_EnvStepRandom/worker")
    ->MinTime(3.0)
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_EnvStepRandom, InProcess)
    ->Name("BM_EnvStepRandom/in_process")
    ->MinTime(3.0)
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_EnvStepRandomWithResets, Worker)
    ->Name("BM_EnvStepRandomWithResets/worker")
    ->MinTime(3.0)
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_EnvStepRandomWithResets, InProcess)
    ->Name("BM_EnvStepRandomWithResets/in_process")
    ->MinTime(3.0)
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_EnvStepRule, Worker)
    ->Name("BM_EnvStepRule/worker")
    ->MinTime(3.0)
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_EnvStepRule, InProcess)
    ->Name("BM_EnvStepRule/in_process")
    ->MinTime(3.0)
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_EnvReset, Worker)
    ->Name("BM_EnvReset/worker")
    ->MinTime(2.0)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_EnvReset, InProcess)
    ->Name("BM_EnvReset/in_process")
    ->MinTime(2.0)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PoolStepRandom)
    ->Name("BM_PoolStepRandom")
    ->Arg(1)
    ->Arg(2)
    ->MinTime(3.0)
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PoolStepRule)
    ->Name("BM_PoolStepRule")
    ->Arg(1)
    ->Arg(2)
    ->MinTime(3.0)
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
