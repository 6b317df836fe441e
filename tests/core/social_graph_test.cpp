// SocialGraphBuilder against hand-computed expectations: slot selection, rotation into the ego
// frame, padding and masking, adjacency and hop matrices on a 4-vehicle scene, Wedge weights,
// both normalisations, window reference frames, and the batched form.
#include "gin/features/social_graph.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "gin/error.h"
#include "tests/fixtures/scene_builders.h"

using gin::AgentState;
using gin::FeatureOptions;
using gin::Frame;
using gin::features::FrameWindow;
using gin::features::SocialGraphBuilder;
namespace gf = gin::features;

namespace {
constexpr double kPi = 3.14159265358979323846;

AgentState agent(std::int64_t id, double x, double y, double yaw = 0.0) {
  AgentState a = gin_test::vehicle_at(id, x, y);
  a.yaw = yaw;
  return a;
}

Frame frame_with(AgentState ego, std::vector<AgentState> agents, double time = 0.0) {
  Frame f;
  f.time = time;
  f.ego = ego;
  f.agents = std::move(agents);
  return f;
}

FeatureOptions options(int nodes, int history, int hops = 2, bool wedge = false,
                       gin::NormalizationKind norm = gin::NormalizationKind::column) {
  FeatureOptions o;
  o.nodes = nodes;
  o.history = history;
  o.horizon = history;
  o.hops = hops;
  o.wedge = wedge;
  o.normalization = norm;
  o.d_close = 15.0;
  o.edge_tau = 5.0;
  return o;
}

/// The 4-vehicle scene: ego (0,0); A id 7 at (10,0); B id 3 at (22,0); C id 9 at (22,-14).
/// Distances: ego-A 10, ego-B 22, ego-C sqrt(680) = 26.08, A-B 12, A-C sqrt(340) = 18.44,
/// B-C 14. Edges (<= 15 m): ego-A, A-B, B-C. Hops: ego-B 2, A-C 2, ego-C 3 (> L = 2, none).
/// Slots by distance: 0 ego, 1 A, 2 B, 3 C, 4 and 5 empty.
Frame four_vehicle_scene() {
  return frame_with(agent(0, 0, 0), {agent(9, 22, -14), agent(3, 22, 0), agent(7, 10, 0)});
}

float at3(const torch::Tensor& t, int64_t a, int64_t b, int64_t c) {
  return t.index({a, b, c}).item<float>();
}
}  // namespace

TEST(SocialGraph, SlotsEgoFirstThenNearestWithIdTies) {
  std::vector<AgentState> others;
  // Twelve vehicles; two at the same distance 5 (ids 21 and 20), the rest farther.
  others.push_back(agent(21, 0, 5));
  others.push_back(agent(20, 5, 0));
  for (int k = 0; k < 10; ++k) others.push_back(agent(100 + k, 10.0 + k, 1.0));
  const Frame f = frame_with(agent(0, 0, 0), others);
  const SocialGraphBuilder builder(options(4, 1));
  const std::vector<const Frame*> w{&f};
  const auto g = builder.build(FrameWindow::of(w));
  ASSERT_EQ(g.ids.sizes(), (std::vector<int64_t>{4}));
  EXPECT_EQ(g.ids[0].item<int64_t>(), 0);
  EXPECT_EQ(g.ids[1].item<int64_t>(), 20);
  EXPECT_EQ(g.ids[2].item<int64_t>(), 21);
  EXPECT_EQ(g.ids[3].item<int64_t>(), 100);
  EXPECT_TRUE(torch::equal(g.valid, torch::ones({4})));
  EXPECT_FLOAT_EQ(g.positions[3][0].item<float>(), 10.0f);
  EXPECT_FLOAT_EQ(g.positions[3][1].item<float>(), 1.0f);
}

TEST(SocialGraph, ChannelsRotatedIntoTheEgoFrame) {
  AgentState ego = agent(0, 10, 5, kPi / 2);  // faces +y
  ego.vy = 3.0;
  AgentState other = agent(4, 10, 15, kPi);  // 10 m ahead of the ego, facing -x (ego's left)
  other.vx = -2.0;
  other.ax = 0.0;
  other.ay = 1.0;
  other.yaw_rate = 0.1;
  const Frame f = frame_with(ego, {other});
  const SocialGraphBuilder builder(options(3, 1));
  const std::vector<const Frame*> w{&f};
  const auto g = builder.build(FrameWindow::of(w));
  ASSERT_EQ(g.nodes.sizes(), (std::vector<int64_t>{gf::kNodeChannels, 1, 3}));
  const auto ch = [&](int c, int n) { return g.nodes[c][0][n].item<float>(); };
  // Ego: at the origin, heading 0, its own motion: forward (+x) at 3 m/s.
  EXPECT_FLOAT_EQ(ch(gf::kChannelX, 0), 0.0f);
  EXPECT_FLOAT_EQ(ch(gf::kChannelY, 0), 0.0f);
  EXPECT_NEAR(ch(gf::kChannelCosHeading, 0), 1.0, 1e-6);
  EXPECT_NEAR(ch(gf::kChannelSinHeading, 0), 0.0, 1e-6);
  EXPECT_NEAR(ch(gf::kChannelVx, 0), 3.0, 1e-6);
  EXPECT_NEAR(ch(gf::kChannelVy, 0), 0.0, 1e-6);
  // Other: 10 m ahead, heading +90 degrees relative (to the ego's left), moving left at 2 m/s
  // while the ego moves forward (+x) at 3 m/s: relative velocity (-3, 2); accelerating forward
  // (world +y is the ego's +x) at 1 m/s^2.
  EXPECT_NEAR(ch(gf::kChannelX, 1), 10.0, 1e-5);
  EXPECT_NEAR(ch(gf::kChannelY, 1), 0.0, 1e-5);
  EXPECT_NEAR(ch(gf::kChannelCosHeading, 1), 0.0, 1e-6);
  EXPECT_NEAR(ch(gf::kChannelSinHeading, 1), 1.0, 1e-6);
  EXPECT_NEAR(ch(gf::kChannelVx, 1), -3.0, 1e-6);
  EXPECT_NEAR(ch(gf::kChannelVy, 1), 2.0, 1e-6);
  EXPECT_NEAR(ch(gf::kChannelAx, 1), 1.0, 1e-6);
  EXPECT_NEAR(ch(gf::kChannelAy, 1), 0.0, 1e-6);
  EXPECT_NEAR(ch(gf::kChannelYawRate, 1), 0.1, 1e-6);
  EXPECT_FLOAT_EQ(ch(gf::kChannelMask, 1), 1.0f);
  // Empty slot 2: every channel 0.
  for (int c = 0; c < gf::kNodeChannels; ++c) EXPECT_FLOAT_EQ(ch(c, 2), 0.0f) << "channel " << c;
  EXPECT_NEAR(g.positions[1][0].item<float>(), 10.0, 1e-5);
  EXPECT_NEAR(g.positions[1][1].item<float>(), 0.0, 1e-5);
}

TEST(SocialGraph, MotionChannelsAreOtherMinusEgoOfTheSameFrame) {
  // The ego drives at 8 m/s along a heading of 30 degrees; one vehicle stands 20 m ahead, one
  // 20 m ahead in the next lane moves with the ego. Two frames: the ego brakes (-2 m/s^2) and
  // turns (0.2 rad/s) in the second, so the differences are taken frame by frame.
  const double yaw = kPi / 6, c = std::cos(yaw), s = std::sin(yaw), v = 8.0;
  std::vector<Frame> frames;
  for (int t = 0; t < 2; ++t) {
    AgentState ego = agent(0, c * v * 0.1 * t, s * v * 0.1 * t, yaw);
    ego.vx = c * v;
    ego.vy = s * v;
    if (t == 1) {
      ego.ax = -2.0 * c;
      ego.ay = -2.0 * s;
      ego.yaw_rate = 0.2;
    }
    AgentState standing = agent(1, c * 20.0, s * 20.0, yaw);
    AgentState along = agent(2, c * 20.0 - s * 3.5, s * 20.0 + c * 3.5, yaw);
    along.vx = ego.vx;
    along.vy = ego.vy;
    frames.push_back(frame_with(ego, {standing, along}, 0.1 * t));
  }
  const std::vector<const Frame*> w{&frames[0], &frames[1]};
  const auto g = SocialGraphBuilder(options(3, 2)).build(FrameWindow::of(w));
  const auto ch = [&](int ch, int h, int n) { return g.nodes[ch][h][n].item<float>(); };
  ASSERT_EQ(g.ids[1].item<int64_t>(), 1);
  ASSERT_EQ(g.ids[2].item<int64_t>(), 2);
  for (int h = 0; h < 2; ++h) {
    EXPECT_NEAR(ch(gf::kChannelVx, h, 1), -v, 1e-5) << h;  // -v_ego
    EXPECT_NEAR(ch(gf::kChannelVy, h, 1), 0.0, 1e-5) << h;
    EXPECT_NEAR(ch(gf::kChannelVx, h, 2), 0.0, 1e-5) << h;  // moves with the ego
    EXPECT_NEAR(ch(gf::kChannelVy, h, 2), 0.0, 1e-5) << h;
    EXPECT_NEAR(ch(gf::kChannelVx, h, 0), v, 1e-5) << h;  // the ego's own
  }
  // Second frame: the ego brakes and turns, the others do not: +2 m/s^2 and -0.2 rad/s.
  EXPECT_NEAR(ch(gf::kChannelAx, 1, 1), 2.0, 1e-5);
  EXPECT_NEAR(ch(gf::kChannelAy, 1, 1), 0.0, 1e-5);
  EXPECT_NEAR(ch(gf::kChannelYawRate, 1, 1), -0.2, 1e-6);
  EXPECT_NEAR(ch(gf::kChannelAx, 0, 1), 0.0, 1e-6);
  EXPECT_NEAR(ch(gf::kChannelYawRate, 0, 2), 0.0, 1e-6);
}

TEST(SocialGraph, HeadingDifferenceHasNoWrapJump) {
  // Ego heading +179 degrees, other -179 degrees: the difference is +2 degrees, not -358.
  const double deg = kPi / 180.0;
  const Frame f = frame_with(agent(0, 0, 0, 179 * deg), {agent(1, -5, 0, -179 * deg)});
  const SocialGraphBuilder builder(options(2, 1));
  const std::vector<const Frame*> w{&f};
  const auto g = builder.build(FrameWindow::of(w));
  EXPECT_NEAR(g.nodes[gf::kChannelCosHeading][0][1].item<float>(), std::cos(2 * deg), 1e-6);
  EXPECT_NEAR(g.nodes[gf::kChannelSinHeading][0][1].item<float>(), std::sin(2 * deg), 1e-6);
}

TEST(SocialGraph, PaddingAndMasking) {
  // H = 4 over a 3-frame window: the first history frame is before the episode start.
  // Vehicle 7 appears at frame 1; vehicle 8 exists only at frame 0 (not at the reference, so no
  // slot); frame 1 is padding in the middle (null).
  const Frame f0 = frame_with(agent(0, 0, 0), {agent(8, 3, 0)});
  const Frame f2 = frame_with(agent(0, 1, 0), {agent(7, 6, 0)});
  const SocialGraphBuilder builder(options(3, 4));
  const std::vector<const Frame*> w{&f0, nullptr, &f2};
  const auto g = builder.build(FrameWindow::of(w));
  const auto expected_mask = torch::tensor({0.f, 0.f, 0.f,   // padding before the start
                                            1.f, 0.f, 0.f,   // f0: ego only
                                            0.f, 0.f, 0.f,   // null frame
                                            1.f, 1.f, 0.f})  // reference: ego and 7
                                 .view({4, 3});
  EXPECT_TRUE(torch::equal(g.mask, expected_mask)) << g.mask;
  EXPECT_TRUE(torch::equal(g.nodes[gf::kChannelMask], expected_mask));
  EXPECT_EQ(g.ids[1].item<int64_t>(), 7);
  EXPECT_EQ(g.ids[2].item<int64_t>(), -1);
  // Masked entries are all-zero in every channel (cos included).
  const auto masked = (expected_mask == 0).unsqueeze(0).expand_as(g.nodes);
  EXPECT_EQ(g.nodes.masked_select(masked).abs().sum().item<float>(), 0.0f);
  // The ego at f0 is 1 m behind its reference position.
  EXPECT_FLOAT_EQ(g.nodes[gf::kChannelX][1][0].item<float>(), -1.0f);
  EXPECT_TRUE(torch::equal(g.valid, torch::tensor({1.f, 1.f, 0.f})));
}

TEST(SocialGraph, AdjacencyAndHopsOnFourVehicles) {
  const Frame f = four_vehicle_scene();
  const SocialGraphBuilder builder(options(6, 1, /*hops=*/2, /*wedge=*/false, gin::NormalizationKind::column));
  const std::vector<const Frame*> w{&f};
  const auto g = builder.build(FrameWindow::of(w));
  ASSERT_EQ(g.adjacency.sizes(), (std::vector<int64_t>{3, 6, 6}));
  EXPECT_EQ(g.ids[1].item<int64_t>(), 7);
  EXPECT_EQ(g.ids[2].item<int64_t>(), 3);
  EXPECT_EQ(g.ids[3].item<int64_t>(), 9);
  // Union of hops 0..2: ego {0,1,2}, A {0,1,2,3}, B {0,1,2,3}, C {1,2,3}. Column sums 3,4,4,3.
  auto e = torch::zeros({3, 6, 6});
  const float third = 1.0f / 3.0f, quarter = 0.25f;
  e[0][0][0] = third;
  e[0][1][1] = quarter;
  e[0][2][2] = quarter;
  e[0][3][3] = third;
  e[1][0][1] = quarter;  // column 1 (A) sums to 4
  e[1][1][0] = third;    // column 0 (ego) sums to 3
  e[1][1][2] = quarter;
  e[1][2][1] = quarter;
  e[1][2][3] = third;
  e[1][3][2] = quarter;
  e[2][0][2] = quarter;
  e[2][2][0] = third;
  e[2][1][3] = third;
  e[2][3][1] = quarter;
  EXPECT_TRUE(torch::allclose(g.adjacency, e, 1e-6, 1e-7)) << g.adjacency;
  // Column sums over hops are 1 for filled slots and 0 for empty ones.
  EXPECT_TRUE(torch::allclose(g.adjacency.sum(at::IntArrayRef{0, 1}),
                              torch::tensor({1.f, 1.f, 1.f, 1.f, 0.f, 0.f})));
}

TEST(SocialGraph, HopsZeroAndOne) {
  const Frame f = four_vehicle_scene();
  const std::vector<const Frame*> w{&f};
  // L = 0: only self loops of filled slots, each normalised to 1.
  const auto g0 = SocialGraphBuilder(options(6, 1, 0)).build(FrameWindow::of(w));
  ASSERT_EQ(g0.adjacency.sizes(), (std::vector<int64_t>{1, 6, 6}));
  EXPECT_TRUE(
      torch::equal(g0.adjacency[0], torch::diag(torch::tensor({1.f, 1.f, 1.f, 1.f, 0.f, 0.f}))));
  // L = 1: direct edges only; ego {0,1}, A {0,1,2}, B {1,2,3}, C {2,3}: column sums 2,3,3,2.
  const auto g1 = SocialGraphBuilder(options(6, 1, 1)).build(FrameWindow::of(w));
  EXPECT_NEAR(at3(g1.adjacency, 0, 0, 0), 0.5, 1e-7);
  EXPECT_NEAR(at3(g1.adjacency, 1, 0, 1), 1.0 / 3.0, 1e-7);
  EXPECT_NEAR(at3(g1.adjacency, 1, 1, 0), 0.5, 1e-7);
  EXPECT_NEAR(at3(g1.adjacency, 1, 3, 2), 1.0 / 3.0, 1e-7);
  EXPECT_EQ(at3(g1.adjacency, 1, 0, 2), 0.0f);  // two hops away
}

TEST(SocialGraph, WedgeWeightsColumnNormalised) {
  const Frame f = four_vehicle_scene();
  const std::vector<const Frame*> w{&f};
  const auto g =
      SocialGraphBuilder(options(6, 1, 2, /*wedge=*/true, gin::NormalizationKind::column)).build(FrameWindow::of(w));
  const auto e = [](double d) { return std::exp(-d / 5.0); };
  const double d_ac = std::sqrt(340.0);
  // Column sums of the weighted union.
  const double c0 = 1 + e(10) + e(22);
  const double c1 = e(10) + 1 + e(12) + e(d_ac);
  const double c2 = e(22) + e(12) + 1 + e(14);
  const double c3 = e(d_ac) + e(14) + 1;
  EXPECT_NEAR(at3(g.adjacency, 0, 0, 0), 1 / c0, 1e-6);
  EXPECT_NEAR(at3(g.adjacency, 0, 2, 2), 1 / c2, 1e-6);
  EXPECT_NEAR(at3(g.adjacency, 1, 0, 1), e(10) / c1, 1e-6);
  EXPECT_NEAR(at3(g.adjacency, 1, 1, 0), e(10) / c0, 1e-6);
  EXPECT_NEAR(at3(g.adjacency, 1, 2, 3), e(14) / c3, 1e-6);
  EXPECT_NEAR(at3(g.adjacency, 2, 0, 2), e(22) / c2, 1e-6);
  EXPECT_NEAR(at3(g.adjacency, 2, 3, 1), e(d_ac) / c1, 1e-6);
  EXPECT_EQ(at3(g.adjacency, 2, 0, 3), 0.0f);
}

TEST(SocialGraph, SymmetricNormalisation) {
  const Frame f = four_vehicle_scene();
  const std::vector<const Frame*> w{&f};
  // Unweighted: degrees 3, 4, 4, 3; entry 1 / sqrt(D_i D_j).
  const auto g = SocialGraphBuilder(options(6, 1, 2, false, gin::NormalizationKind::symmetric)).build(FrameWindow::of(w));
  EXPECT_NEAR(at3(g.adjacency, 0, 0, 0), 1.0 / 3.0, 1e-7);
  EXPECT_NEAR(at3(g.adjacency, 0, 1, 1), 0.25, 1e-7);
  EXPECT_NEAR(at3(g.adjacency, 1, 0, 1), 1.0 / std::sqrt(12.0), 1e-7);
  EXPECT_NEAR(at3(g.adjacency, 1, 1, 0), 1.0 / std::sqrt(12.0), 1e-7);
  EXPECT_NEAR(at3(g.adjacency, 1, 1, 2), 0.25, 1e-7);
  EXPECT_NEAR(at3(g.adjacency, 2, 1, 3), 1.0 / std::sqrt(12.0), 1e-7);
  const auto total = g.adjacency.sum(0);
  EXPECT_TRUE(torch::allclose(total, total.t()));
  // Weighted: entry w_ij / sqrt(D_i D_j).
  const auto gw = SocialGraphBuilder(options(6, 1, 2, true, gin::NormalizationKind::symmetric)).build(FrameWindow::of(w));
  const auto e = [](double d) { return std::exp(-d / 5.0); };
  const double d0 = 1 + e(10) + e(22);
  const double d1 = e(10) + 1 + e(12) + e(std::sqrt(340.0));
  EXPECT_NEAR(at3(gw.adjacency, 1, 0, 1), e(10) / std::sqrt(d0 * d1), 1e-6);
}

TEST(SocialGraph, MaskedSlotsHaveNoEdges) {
  const Frame f = frame_with(agent(0, 0, 0), {agent(1, 1, 0)});
  const std::vector<const Frame*> w{&f};
  const auto g = SocialGraphBuilder(options(5, 1, 2, true)).build(FrameWindow::of(w));
  EXPECT_EQ(g.adjacency.index({torch::indexing::Slice(), torch::indexing::Slice(2)})
                .abs()
                .sum()
                .item<float>(),
            0.0f);
  EXPECT_EQ(
      g.adjacency
          .index({torch::indexing::Slice(), torch::indexing::Slice(), torch::indexing::Slice(2)})
          .abs()
          .sum()
          .item<float>(),
      0.0f);
}

TEST(SocialGraph, PredictionWindowReferenceInTheMiddle) {
  // A 2H window (H = 3, T = 3) with reference 2. The ego moves +1 m per frame along x; vehicle
  // 5 is 4 m ahead and moves +2 m per frame; it is gone at frame 4. Vehicle 6 is nearest only
  // from frame 3 on, so it gets no slot (slots come from the reference frame).
  std::vector<Frame> frames;
  for (int t = 0; t < 6; ++t) {
    std::vector<AgentState> others;
    if (t != 4) others.push_back(agent(5, 4.0 + 2.0 * t, 0.0));
    others.push_back(agent(6, t >= 3 ? t + 0.5 : 50.0, 1.0));
    frames.push_back(frame_with(agent(0, 1.0 * t, 0.0), others, 0.1 * t));
  }
  std::vector<const Frame*> w;
  for (auto& f : frames) w.push_back(&f);
  FeatureOptions o = options(2, 3);
  o.horizon = 3;
  const auto g = SocialGraphBuilder(o).build(FrameWindow::of(w, 2), /*with_future=*/true);
  EXPECT_EQ(g.ids[1].item<int64_t>(), 5);
  // History x of vehicle 5 relative to the ego at frame 2 (x = 2): 4-2, 6-2, 8-2.
  EXPECT_TRUE(torch::allclose(g.nodes[gf::kChannelX].select(1, 1), torch::tensor({2.f, 4.f, 6.f})));
  EXPECT_TRUE(
      torch::allclose(g.nodes[gf::kChannelX].select(1, 0), torch::tensor({-2.f, -1.f, 0.f})));
  // Future: frames 3, 4, 5 in the same frame; vehicle 5 missing at frame 4.
  ASSERT_EQ(g.future.sizes(), (std::vector<int64_t>{2, 3, 2}));
  EXPECT_TRUE(
      torch::allclose(g.future.select(2, 0), torch::tensor({{1.f, 2.f, 3.f}, {8.f, 0.f, 12.f}})));
  EXPECT_TRUE(torch::equal(g.future_mask, torch::tensor({{1.f, 1.f, 1.f}, {1.f, 0.f, 1.f}})));
  // The same window with reference 5 (acting at the last frame): history frames 3..5, the
  // nearest vehicle is now 6, and a future beyond the window is fully masked.
  const auto last = SocialGraphBuilder(o).build(FrameWindow::of(w, 5), true);
  EXPECT_EQ(last.ids[1].item<int64_t>(), 6);
  EXPECT_EQ(last.future_mask.sum().item<float>(), 0.0f);
  EXPECT_EQ(last.future.abs().sum().item<float>(), 0.0f);
}

TEST(SocialGraph, BatchedEqualsSingle) {
  std::vector<Frame> frames;
  for (int t = 0; t < 8; ++t) {
    std::vector<AgentState> others;
    for (int k = 1; k <= 6; ++k)
      if ((t + k) % 5 != 0) others.push_back(agent(k, 3.0 * k + 0.5 * t, std::sin(k + t), 0.1 * k));
    AgentState ego = agent(0, 0.7 * t, 0.1 * t, 0.05 * t);
    ego.vx = 7.0;
    frames.push_back(frame_with(ego, others, 0.1 * t));
  }
  std::vector<const Frame*> w;
  for (auto& f : frames) w.push_back(&f);
  FeatureOptions o = options(5, 4, 2, true, gin::NormalizationKind::column);
  o.horizon = 3;
  const SocialGraphBuilder builder(o);
  std::vector<FrameWindow> windows;
  for (int r = 0; r < 8; ++r) windows.push_back(FrameWindow::of(w, r));
  const auto batch = builder.build_batch(windows, true);
  ASSERT_EQ(batch.nodes.sizes(), (std::vector<int64_t>{8, gf::kNodeChannels, 4, 5}));
  ASSERT_EQ(batch.adjacency.sizes(), (std::vector<int64_t>{8, 3, 5, 5}));
  ASSERT_EQ(batch.future.sizes(), (std::vector<int64_t>{8, 5, 3, 2}));
  for (int b = 0; b < 8; ++b) {
    const auto g = builder.build(windows[b], true);
    EXPECT_TRUE(torch::equal(batch.nodes[b], g.nodes)) << b;
    EXPECT_TRUE(torch::equal(batch.mask[b], g.mask)) << b;
    EXPECT_TRUE(torch::equal(batch.adjacency[b], g.adjacency)) << b;
    EXPECT_TRUE(torch::equal(batch.positions[b], g.positions)) << b;
    EXPECT_TRUE(torch::equal(batch.valid[b], g.valid)) << b;
    EXPECT_TRUE(torch::equal(batch.ids[b], g.ids)) << b;
    EXPECT_TRUE(torch::equal(batch.future[b], g.future)) << b;
    EXPECT_TRUE(torch::equal(batch.future_mask[b], g.future_mask)) << b;
    EXPECT_TRUE(torch::equal(g.valid, g.mask[3])) << b;
  }
  // Reuse: filling the same batch again with other windows overwrites every element.
  auto reused = batch;
  std::vector<FrameWindow> shifted(windows.rbegin(), windows.rend());
  builder.build_batch_into(shifted, reused);
  EXPECT_TRUE(torch::equal(reused.nodes[0], builder.build(windows[7]).nodes));
}

TEST(SocialGraph, Errors) {
  const Frame f = four_vehicle_scene();
  const std::vector<const Frame*> w{&f, nullptr};
  const SocialGraphBuilder builder(options(4, 2));
  EXPECT_THROW(builder.build(FrameWindow::of(w, 1)), gin::Error);  // padding as reference
  EXPECT_THROW(builder.build(FrameWindow::of(w, 2)), gin::Error);  // outside the window
  EXPECT_THROW(SocialGraphBuilder(options(65, 2)), gin::Error);
  auto batch = builder.allocate_batch(2, false);
  EXPECT_THROW(builder.build_batch_into({FrameWindow::of(w, 0)}, batch), gin::Error);  // B 1 vs 2
}

namespace {
/// A random scene over `frames` frames: `count` vehicles within 30 m, some dropping out.
std::vector<Frame> random_scene(std::mt19937_64& rng, int count, int frames) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<AgentState> base;
  for (int i = 0; i < count; ++i) {
    AgentState a = agent(10 + i, 30 * u(rng), 30 * u(rng), kPi * u(rng));
    a.vx = 10 * u(rng);
    a.vy = 10 * u(rng);
    a.ax = u(rng);
    a.ay = u(rng);
    a.yaw_rate = 0.3 * u(rng);
    base.push_back(a);
  }
  AgentState ego = agent(0, 5 * u(rng), 5 * u(rng), kPi * u(rng));
  ego.vx = 5 * u(rng);
  std::vector<Frame> out;
  for (int t = 0; t < frames; ++t) {
    std::vector<AgentState> others;
    for (const auto& a : base) {
      if (std::uniform_int_distribution<int>(0, 9)(rng) == 0) continue;  // missing here
      AgentState m = a;
      m.x += 0.1 * t * a.vx;
      m.y += 0.1 * t * a.vy;
      others.push_back(m);
    }
    AgentState e = ego;
    e.x += 0.1 * t * ego.vx;
    out.push_back(frame_with(e, others, 0.1 * t));
  }
  return out;
}

/// Independent adjacency from positions [N, 2] and validity [N] with torch matrix powers.
torch::Tensor oracle_adjacency(const torch::Tensor& positions, const torch::Tensor& valid,
                               const FeatureOptions& o) {
  const auto p = positions.to(torch::kDouble);
  const auto v = valid.to(torch::kDouble);
  const auto d = torch::cdist(p, p);
  const auto vv = v.unsqueeze(0) * v.unsqueeze(1);
  const auto a = (d <= o.d_close).to(torch::kDouble) * vv;
  const int64_t n = p.size(0);
  auto hop = torch::full({n, n}, o.hops + 1, torch::kLong);
  auto power = torch::diag(v);  // a^0 restricted to filled slots
  for (int k = 0; k <= o.hops; ++k) {
    if (k > 0) power = torch::matmul(power, a);
    hop = torch::where((power > 0) & (hop > o.hops), torch::full_like(hop, k), hop);
  }
  const auto within = (hop <= o.hops).to(torch::kDouble);
  const auto w = within * (o.wedge ? torch::exp(-d / o.edge_tau) : torch::ones_like(d));
  const auto col = w.sum(0);
  const auto row = w.sum(1);
  const auto safe = [](const torch::Tensor& x) {
    return torch::where(x > 0, x, torch::ones_like(x));
  };
  const auto wn = o.normalization == gin::NormalizationKind::column
                      ? w / safe(col).unsqueeze(0)
                      : w / torch::sqrt(safe(row).unsqueeze(1) * safe(row).unsqueeze(0));
  std::vector<torch::Tensor> per_hop;
  for (int k = 0; k <= o.hops; ++k)
    per_hop.push_back(torch::where(hop == k, wn, torch::zeros_like(wn)));
  return torch::stack(per_hop).to(torch::kFloat);
}
}  // namespace

TEST(SocialGraph, AdjacencyMatchesTorchMatrixPowersOnRandomScenes) {
  std::mt19937_64 rng(5);
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    FeatureOptions o =
        options(10, 2, trial % 4, trial % 2 == 0, trial % 3 ? gin::NormalizationKind::column : gin::NormalizationKind::symmetric);
    const auto frames = random_scene(rng, 6 + trial % 15, 2);
    const std::vector<const Frame*> w{&frames[0], &frames[1]};
    const auto g = SocialGraphBuilder(o).build(FrameWindow::of(w));
    const auto expected = oracle_adjacency(g.positions, g.valid, o);
    ASSERT_TRUE(torch::allclose(g.adjacency, expected, 1e-5, 1e-6)) << "trial " << trial << "\n"
                                                                    << g.adjacency << "\n"
                                                                    << expected;
    checked += g.adjacency.index({torch::indexing::Slice(1)}).count_nonzero().item<int64_t>() > 0;
  }
  EXPECT_GT(checked, 100);  // most scenes have edges beyond hop 0
}

TEST(SocialGraph, InvariantToAgentOrderAndRigidMotion) {
  std::mt19937_64 rng(11);
  const FeatureOptions o = options(8, 5, 2, true, gin::NormalizationKind::column);
  const SocialGraphBuilder builder(o);
  for (int trial = 0; trial < 20; ++trial) {
    const auto frames = random_scene(rng, 12, 7);
    // Reordered agents, and the whole world turned by 0.7 rad and shifted by (100, -50).
    std::vector<Frame> shuffled = frames, moved = frames;
    const double c = std::cos(0.7), s = std::sin(0.7);
    const auto move = [&](AgentState& a) {
      const double x = a.x, y = a.y;
      a.x = c * x - s * y + 100.0;
      a.y = s * x + c * y - 50.0;
      a.yaw += 0.7;
      const double vx = a.vx, ax = a.ax;
      a.vx = c * vx - s * a.vy;
      a.vy = s * vx + c * a.vy;
      a.ax = c * ax - s * a.ay;
      a.ay = s * ax + c * a.ay;
    };
    for (auto& f : shuffled) std::shuffle(f.agents.begin(), f.agents.end(), rng);
    for (auto& f : moved) {
      move(f.ego);
      for (auto& a : f.agents) move(a);
    }
    const auto ptrs = [](const std::vector<Frame>& fs) {
      std::vector<const Frame*> p;
      for (const auto& f : fs) p.push_back(&f);
      return p;
    };
    const auto pa = ptrs(frames), pb = ptrs(shuffled), pc = ptrs(moved);
    const auto a = builder.build(FrameWindow::of(pa, 4), true);
    const auto b = builder.build(FrameWindow::of(pb, 4), true);
    const auto m = builder.build(FrameWindow::of(pc, 4), true);
    EXPECT_TRUE(torch::equal(a.nodes, b.nodes)) << trial;
    EXPECT_TRUE(torch::equal(a.adjacency, b.adjacency)) << trial;
    EXPECT_TRUE(torch::equal(a.ids, b.ids)) << trial;
    EXPECT_TRUE(torch::equal(a.ids, m.ids)) << trial;
    EXPECT_TRUE(torch::allclose(a.nodes, m.nodes, 1e-4, 1e-4)) << trial;
    EXPECT_TRUE(torch::allclose(a.adjacency, m.adjacency, 1e-4, 1e-5)) << trial;
    EXPECT_TRUE(torch::allclose(a.future, m.future, 1e-4, 1e-4)) << trial;
    EXPECT_TRUE(torch::equal(a.future_mask, m.future_mask)) << trial;
  }
}

TEST(SocialGraph, OwnMotionOfTheRelativeChannelsIsEachVehiclesOwn) {
  // with_own_motion on the relative build equals the motion channels of the build with
  // relative_motion false, for every node and frame (vehicles missing in some frames), while
  // the ego accelerates and turns from frame to frame.
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  FeatureOptions relative = options(8, 5, 2, true, gin::NormalizationKind::column), own = relative;
  own.relative_motion = false;
  using torch::indexing::Slice;
  for (int trial = 0; trial < 20; ++trial) {
    auto frames = random_scene(rng, 12, 7);
    for (auto& f : frames) {
      f.ego.vx = 8 * u(rng);
      f.ego.vy = 2 * u(rng);
      f.ego.ax = 3 * u(rng);
      f.ego.ay = u(rng);
      f.ego.yaw_rate = 0.4 * u(rng);
    }
    std::vector<const Frame*> a, b;
    for (const auto& f : frames) a.push_back(&f);
    std::vector<gf::FrameWindow> wa{FrameWindow::of(a, 5), FrameWindow::of(a, 6)};
    const auto rel = SocialGraphBuilder(relative).build_batch(wa);
    const auto abs = SocialGraphBuilder(own).build_batch(wa);
    const auto with = gf::with_own_motion(rel.nodes);
    ASSERT_EQ(with.size(1), gf::kNodeChannels + gf::kMotionChannels);
    EXPECT_TRUE(torch::equal(with.index({Slice(), Slice(0, gf::kNodeChannels)}), rel.nodes));
    EXPECT_TRUE(torch::allclose(with.index({Slice(), Slice(gf::kNodeChannels)}),
                                abs.nodes.index({Slice(), Slice(gf::kChannelVx,
                                                                gf::kChannelYawRate + 1)}),
                                1e-5, 1e-5))
        << trial;
    // The relative channels differ from the own ones wherever the ego moves.
    EXPECT_FALSE(torch::allclose(rel.nodes, abs.nodes, 1e-3, 1e-3)) << trial;
  }
  EXPECT_THROW(gf::with_own_motion(torch::zeros({1, 9, 2, 3})), gin::Error);
}

TEST(SocialGraph, BatchedWithTwoThreadsEqualsSingle) {
  std::mt19937_64 rng(3);
  const auto frames = random_scene(rng, 15, 80);
  std::vector<const Frame*> all;
  for (const auto& f : frames) all.push_back(&f);
  FeatureOptions o = options(10, 6, 2, true, gin::NormalizationKind::symmetric);
  o.horizon = 6;
  const SocialGraphBuilder builder(o);
  std::vector<FrameWindow> windows;
  for (int b = 0; b < 64; ++b) {
    FrameWindow fw;
    fw.frames = all.data() + b;
    fw.size = 12;
    fw.reference = 5;
    windows.push_back(fw);
  }
  const int threads = at::get_num_threads();
  at::set_num_threads(2);
  const auto batch = builder.build_batch(windows, true);
  at::set_num_threads(threads);
  for (int b = 0; b < 64; b += 7) {
    const auto g = builder.build(windows[b], true);
    EXPECT_TRUE(torch::equal(batch.nodes[b], g.nodes)) << b;
    EXPECT_TRUE(torch::equal(batch.adjacency[b], g.adjacency)) << b;
    EXPECT_TRUE(torch::equal(batch.future[b], g.future)) << b;
  }
}
