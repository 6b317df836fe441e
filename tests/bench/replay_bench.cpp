// Replay checkpoint cost: saving and loading a full paper-size replay (50 000 transitions,
// H 24, prediction window 48, 10 sensed vehicles per frame), as every checkpoint of a run with
// train.save_replay (the default) does. Run: ./build/<dir>/tests/bench/bench_replay
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>

#include "gin/replay/frame_store.h"

namespace {

constexpr long kTransitions = 50000;
constexpr int kSensed = 10;
constexpr int kEpisodeSteps = 500;

/// A store filled with kTransitions steps of synthetic traffic (episodes of kEpisodeSteps).
gin::replay::FrameStore& filled_store() {
  static gin::replay::FrameStore store(
      {kTransitions + kTransitions / kEpisodeSteps + 1, 24, 48, 1});
  if (store.transitions() > 0) return store;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-40.0, 40.0);
  gin::Frame frame;
  for (long t = 0; t < kTransitions; ++t) {
    const int step = static_cast<int>(t % kEpisodeSteps);
    if (step == 0) {
      frame = gin::Frame{};
      for (int i = 0; i < kSensed; ++i) {
        gin::AgentState a;
        a.id = i + 1;
        a.x = u(rng);
        a.y = 3.5 * (i % 3);
        a.vx = 8.0;
        frame.agents.push_back(a);
      }
    }
    gin::Frame next = frame;
    next.time += 0.05;
    next.ego.x += 0.5;
    for (auto& a : next.agents) a.x += a.vx * 0.05;
    const gin::replay::PathFeatures path{5, 0, 0, 0, 0};
    store.add(frame, path, {0.1, 0.0}, 1.0, 0.0, false, step == kEpisodeSteps - 1, next, path);
    frame = next;
  }
  return store;
}

std::string temp_file() {
  return (std::filesystem::temp_directory_path() / "gin_bench_replay.bin").string();
}

void BM_ReplaySave(benchmark::State& state) {
  auto& store = filled_store();
  for (auto _ : state) store.save(temp_file());
  state.counters["MB"] = static_cast<double>(std::filesystem::file_size(temp_file())) / 1e6;
  state.counters["transitions"] = static_cast<double>(store.transitions());
}
BENCHMARK(BM_ReplaySave)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_ReplayLoad(benchmark::State& state) {
  auto& store = filled_store();
  store.save(temp_file());
  gin::replay::FrameStore loaded(store.options());
  for (auto _ : state) loaded.load(temp_file());
  state.counters["transitions"] = static_cast<double>(loaded.transitions());
  std::filesystem::remove(temp_file());
}
BENCHMARK(BM_ReplayLoad)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
