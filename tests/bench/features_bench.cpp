// Scene features per step: the social graph F_d (N 10, H 24) and the Eq. 8 hazard (10 other
// vehicles, 24-point polylines). Targets (issue 4): graph build under 50 us, hazard under
// 20 us. Run: ./build/<dir>/tests/bench/bench_features
#include <benchmark/benchmark.h>
#include <torch/torch.h>

#include <cmath>
#include <random>
#include <vector>

#include "gin/features/social_graph.h"
#include "gin/geometry/hazard.h"

namespace {
constexpr double kDt = 0.05;  // s: the paper's 20 Hz

/// A straight multi-lane road along +x: the ego in lane 0 at 10 m/s and `count` others spread
/// over +-40 m in 4 lanes with their own speeds, `frames` frames long. Vehicles beyond 40 m of
/// the ego are dropped from a frame (the sensor range), so some ids enter and leave.
std::vector<gin::Frame> road_scene(int count, int frames, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> pos(-40.0, 40.0), speed(5.0, 15.0);
  std::vector<double> x0(count), v(count), lane(count);
  for (int i = 0; i < count; ++i) {
    x0[i] = pos(rng);
    v[i] = speed(rng);
    lane[i] = 3.5 * (i % 4) - 3.5;
  }
  std::vector<gin::Frame> out(frames);
  for (int t = 0; t < frames; ++t) {
    gin::Frame& f = out[t];
    f.time = t * kDt;
    f.ego.id = 0;
    f.ego.x = 10.0 * f.time;
    f.ego.vx = 10.0;
    for (int i = 0; i < count; ++i) {
      gin::AgentState a;
      a.id = i + 1;
      a.x = x0[i] + v[i] * f.time;
      a.y = lane[i] + 0.2 * std::sin(f.time + i);
      a.yaw = 0.02 * std::cos(f.time + i);
      a.vx = v[i];
      a.vy = 0.2 * std::cos(f.time + i);
      a.yaw_rate = -0.02 * std::sin(f.time + i);
      if (std::hypot(a.x - f.ego.x, a.y - f.ego.y) <= 40.0) f.agents.push_back(a);
    }
  }
  return out;
}

gin::FeatureOptions paper_features() {
  gin::FeatureOptions o;
  o.nodes = 10;
  o.history = 24;
  o.horizon = 24;
  return o;
}
}  // namespace

/// One acting step: a graph from the last H frames, tensors allocated.
static void BM_SocialGraphBuild(benchmark::State& state) {
  torch::set_num_threads(1);
  const auto frames = road_scene(static_cast<int>(state.range(0)), 24, 1);
  std::vector<const gin::Frame*> w;
  for (const auto& f : frames) w.push_back(&f);
  const gin::features::SocialGraphBuilder builder(paper_features());
  for (auto _ : state) {
    auto g = builder.build(gin::features::FrameWindow::of(w));
    benchmark::DoNotOptimize(g.nodes.data_ptr<float>());
  }
  state.counters["agents_per_frame"] = static_cast<double>(frames.back().agents.size());
}
BENCHMARK(BM_SocialGraphBuild)->Arg(30)->Arg(60)->Unit(benchmark::kMicrosecond);

/// The same into preallocated raw buffers (what the batched form does per element).
static void BM_SocialGraphBuildInto(benchmark::State& state) {
  const auto frames = road_scene(static_cast<int>(state.range(0)), 24, 1);
  std::vector<const gin::Frame*> w;
  for (const auto& f : frames) w.push_back(&f);
  const gin::features::SocialGraphBuilder builder(paper_features());
  std::vector<float> nodes(10 * 24 * 10), mask(24 * 10), adj(3 * 10 * 10), pos(20), valid(10);
  std::vector<std::int64_t> ids(10);
  gin::features::GraphBuffers b;
  b.nodes = nodes.data();
  b.mask = mask.data();
  b.adjacency = adj.data();
  b.positions = pos.data();
  b.valid = valid.data();
  b.ids = ids.data();
  for (auto _ : state) {
    builder.build_into(gin::features::FrameWindow::of(w), b);
    benchmark::DoNotOptimize(nodes.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_SocialGraphBuildInto)->Arg(30)->Arg(60)->Unit(benchmark::kMicrosecond);

/// Replay sampling: B prediction windows (2H frames, reference H-1, futures) filled in place.
static void BM_SocialGraphBatchPrediction(benchmark::State& state) {
  torch::set_num_threads(1);
  const int batch = static_cast<int>(state.range(0));
  const auto frames = road_scene(30, 48 + batch, 2);
  std::vector<const gin::Frame*> all;
  for (const auto& f : frames) all.push_back(&f);
  const gin::features::SocialGraphBuilder builder(paper_features());
  std::vector<gin::features::FrameWindow> windows;
  for (int b = 0; b < batch; ++b) {
    gin::features::FrameWindow fw;
    fw.frames = all.data() + b;
    fw.size = 48;
    fw.reference = 23;
    windows.push_back(fw);
  }
  auto out = builder.allocate_batch(batch, true);
  for (auto _ : state) {
    builder.build_batch_into(windows, out);
    benchmark::DoNotOptimize(out.nodes.data_ptr<float>());
  }
  state.SetItemsProcessed(state.iterations() * batch);  // items = windows
}
BENCHMARK(BM_SocialGraphBatchPrediction)->Arg(256)->Arg(500)->Unit(benchmark::kMillisecond);

namespace {
/// Ego and `n` others with `points`-point predicted polylines (straight motion over 1.2 s).
/// Road: others spread over 40 m on a multi-lane road along +x. Dense: everyone heads along
/// the diagonal within 6 m of the ego, in lanes 3.5 m and 7 m to either side, so every
/// polyline's bounding box overlaps the ego path's while nothing intersects: no test is
/// rejected early by the whole-polyline bounds and no hazard fires.
struct HazardScene {
  gin::geometry::OrientedBox ego_box;
  gin::Polyline ego_path;
  std::vector<gin::geometry::OrientedBox> boxes;
  std::vector<gin::Polyline> paths;
};

gin::Polyline predicted(double x, double y, double yaw, double v, int points) {
  gin::Polyline p;
  const double step = 1.2 / (points - 1);
  for (int k = 0; k < points; ++k)
    p.push_back({x + v * step * k * std::cos(yaw), y + v * step * k * std::sin(yaw)});
  return p;
}

HazardScene hazard_scene(int n, int points, bool dense, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double yaw = dense ? M_PI / 4 : 0.0;
  const double c = std::cos(yaw), s = std::sin(yaw);
  HazardScene scene;
  gin::AgentState ego;
  ego.yaw = yaw;
  ego.vx = 10.0 * c;
  ego.vy = 10.0 * s;
  scene.ego_box = gin::geometry::hazard_box(ego, 0.8, 0.2, 5.0);
  scene.ego_path = predicted(0, 0, yaw, 10.0, points);
  for (int i = 0; i < n; ++i) {
    const double lateral = (dense ? 3.5 * (1 + i % 2) : 3.5 * (1 + i % 3)) * (i % 4 < 2 ? 1 : -1);
    const double along = dense ? 6.0 * u(rng) : 40.0 * u(rng);
    gin::AgentState a;
    a.x = along * c - lateral * s;
    a.y = along * s + lateral * c;
    a.yaw = yaw;
    const double v = 10.0 + 3.0 * u(rng);
    a.vx = v * c;
    a.vy = v * s;
    scene.boxes.push_back(gin::geometry::hazard_box(a, 0.8, 0.2, 5.0));
    scene.paths.push_back(predicted(a.x, a.y, yaw, v, points));
  }
  return scene;
}

void run_hazard(benchmark::State& state, bool dense) {
  const auto s = hazard_scene(10, static_cast<int>(state.range(0)), dense, 3);
  gin::geometry::HazardResult out;
  int fired = 0;
  for (auto _ : state) {
    gin::geometry::hazard_into(s.ego_box, s.ego_path, s.boxes, s.paths, out);
    benchmark::DoNotOptimize(out.hazard);
  }
  for (const auto& v : out.vehicles) fired += v.any();
  state.counters["vehicles_with_hazard"] = fired;
}
}  // namespace

static void BM_HazardRoad(benchmark::State& state) { run_hazard(state, false); }
BENCHMARK(BM_HazardRoad)->Arg(24)->Unit(benchmark::kMicrosecond);
static void BM_HazardDense(benchmark::State& state) { run_hazard(state, true); }
BENCHMARK(BM_HazardDense)->Arg(24)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
