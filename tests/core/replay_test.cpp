#include <gtest/gtest.h>

#include <cstdio>
#include <deque>
#include <random>

#include "gin/error.h"
#include "gin/features/social_graph.h"
#include "gin/replay/frame_store.h"

namespace {

using gin::Frame;
using gin::replay::FrameStore;
using gin::replay::FrameStoreOptions;

/// Synthetic driving: the ego and `agents` vehicles moving at constant speeds far from the
/// origin (so that float32 rounding is exercised); vehicles enter and leave over time.
struct SyntheticTraffic {
  std::mt19937_64 rng;
  int agents;
  double t = 0.0;
  Frame frame;

  SyntheticTraffic(std::uint64_t seed, int agents) : rng(seed), agents(agents) { reset(); }
  void reset() {
    t = 0.0;
    std::uniform_real_distribution<double> u(-30.0, 30.0);
    frame = Frame{};
    frame.ego.id = 0;
    frame.ego.x = 1234.5 + u(rng);
    frame.ego.y = -876.25 + u(rng);
    frame.ego.vx = 5.0;
    for (int i = 0; i < agents; ++i) {
      gin::AgentState a;
      a.id = 1 + static_cast<std::int64_t>(rng() % 1000);
      a.x = frame.ego.x + u(rng);
      a.y = frame.ego.y + u(rng);
      a.vx = u(rng) / 6.0;
      a.vy = u(rng) / 6.0;
      a.yaw = std::atan2(a.vy, a.vx);
      frame.agents.push_back(a);
    }
    frame.time = t;
  }
  void advance(double dt) {
    t += dt;
    frame.time = t;
    frame.ego.x += frame.ego.vx * dt;
    for (auto& a : frame.agents) {
      a.x += a.vx * dt;
      a.y += a.vy * dt;
    }
    // One vehicle leaves now and then, another enters.
    if (rng() % 4 == 0 && !frame.agents.empty()) frame.agents.erase(frame.agents.begin());
    if (static_cast<int>(frame.agents.size()) < agents) {
      gin::AgentState a;
      a.id = 2000 + static_cast<std::int64_t>(rng() % 1000);
      a.x = frame.ego.x + 20.0;
      a.y = frame.ego.y - 3.5;
      a.vx = 4.0;
      frame.agents.push_back(a);
    }
  }
  gin::replay::PathFeatures path() const { return {frame.ego.vx, frame.ego.y * 1e-3, 0.1, t, -t}; }
};

void expect_same_frame(const Frame* stored, const Frame* online) {
  ASSERT_EQ(stored == nullptr, online == nullptr);
  if (!stored) return;
  EXPECT_DOUBLE_EQ(stored->time, online->time);
  EXPECT_NEAR(stored->ego.x, online->ego.x, 1e-4);
  EXPECT_NEAR(stored->ego.y, online->ego.y, 1e-4);
  ASSERT_EQ(stored->agents.size(), online->agents.size());
  for (std::size_t i = 0; i < stored->agents.size(); ++i) {
    EXPECT_EQ(stored->agents[i].id, online->agents[i].id);
    EXPECT_NEAR(stored->agents[i].x, online->agents[i].x, 1e-4);
    EXPECT_NEAR(stored->agents[i].y, online->agents[i].y, 1e-4);
    EXPECT_NEAR(stored->agents[i].vx, online->agents[i].vx, 1e-5);
  }
}

/// Windows of the last `length` frames of `history`, nullptr-padded at the episode start.
std::vector<const Frame*> online_window(const std::deque<Frame>& history, int length,
                                        int skip_newest) {
  std::vector<const Frame*> w(length, nullptr);
  const int available = static_cast<int>(history.size()) - skip_newest;
  for (int k = 0; k < length; ++k) {
    const int back = length - 1 - k;  // frames before the newest kept one
    const int index = available - 1 - back;
    if (index >= 0) w[k] = &history[index];
  }
  return w;
}

struct OnlineRecord {
  std::deque<Frame> history;  // episode frames up to and including t+1
};

/// `steps` transitions of one episode of synthetic traffic into `store`, reward `reward`.
void fill_episode(FrameStore& store, std::uint64_t seed, int steps, double reward) {
  SyntheticTraffic traffic(seed, 4);
  for (int t = 0; t < steps; ++t) {
    const Frame obs = traffic.frame;
    const auto path = traffic.path();
    traffic.advance(0.1);
    store.add(obs, path, {0.1, -0.1}, reward, 0.0, false, t == steps - 1, traffic.frame,
              traffic.path());
  }
}

TEST(ReplayFrameStore, ConcatenatedBatchesKeepEachSamplesWindows) {
  // Two stores (say the replay and the demonstrations): the joined batch is a's samples then
  // b's, and every window still shows the frames it showed in its own batch.
  FrameStore a({1000, 3, 6, 1}), b({1000, 3, 6, 2});
  fill_episode(a, 5, 20, 0.0);
  fill_episode(b, 9, 12, 1.0);
  const auto from_a = a.sample(5);
  const auto from_b = b.sample(3);
  const auto joined = gin::replay::concat_batches(from_a, from_b);
  ASSERT_EQ(joined.size(), 8u);
  EXPECT_EQ(joined.reward.sum().item<float>(), 3.0f);  // b's samples carry reward 1
  for (long k = 0; k < 8; ++k) EXPECT_EQ(joined.reward[k].item<float>(), k < 5 ? 0.0f : 1.0f);
  EXPECT_TRUE(torch::equal(joined.action.slice(0, 0, 5), from_a.action));
  EXPECT_TRUE(torch::equal(joined.path_features.slice(0, 5, 8), from_b.path_features));
  EXPECT_EQ(joined.frames.size(), from_a.frames.size() + from_b.frames.size());
  using Windows = std::vector<std::vector<const Frame*>> gin::replay::SampledBatch::*;
  for (Windows member : {&gin::replay::SampledBatch::state_windows,
                         &gin::replay::SampledBatch::next_state_windows,
                         &gin::replay::SampledBatch::prediction_windows}) {
    ASSERT_EQ((joined.*member).size(), 8u);
    for (std::size_t s = 0; s < 8; ++s) {
      const auto& own = s < 5 ? (from_a.*member)[s] : (from_b.*member)[s - 5];
      const auto& seen = (joined.*member)[s];
      ASSERT_EQ(seen.size(), own.size());
      for (std::size_t k = 0; k < own.size(); ++k) {
        expect_same_frame(seen[k], own[k]);
        if (seen[k] != nullptr) {  // and it points into the joined batch's own frames
          EXPECT_GE(seen[k], joined.frames.data());
          EXPECT_LT(seen[k], joined.frames.data() + joined.frames.size());
        }
      }
    }
  }
}

TEST(ReplayFrameStore, WindowsRebuiltEqualOnlineWindowsAcrossEpisodes) {
  const int history = 4, window = 8;
  FrameStore store({/*capacity*/ 1000, history, window, /*seed*/ 3});
  SyntheticTraffic traffic(7, 6);
  std::vector<OnlineRecord> online;  // one per transition, in order
  std::vector<gin::replay::Action> actions;
  for (int episode = 0; episode < 3; ++episode) {
    traffic.reset();
    std::deque<Frame> frames{traffic.frame};
    const int length = 5 + 4 * episode;  // shorter than the window, then longer
    for (int t = 0; t < length; ++t) {
      const Frame obs = traffic.frame;
      const auto path = traffic.path();
      traffic.advance(0.1);
      frames.push_back(traffic.frame);
      const bool last = t == length - 1;
      const gin::replay::Action a{0.1 * t, -0.2 * episode};
      store.add(obs, path, a, 1.0 + t, 0.5 * episode, last && episode == 1, last && episode != 1,
                traffic.frame, traffic.path());
      online.push_back({frames});
      actions.push_back(a);
    }
  }
  ASSERT_EQ(store.transitions(), 5 + 9 + 13);
  ASSERT_EQ(store.records(), store.transitions() + 3);  // one final observation per episode
  // Record slots of the transitions in order (the final observation records are skipped).
  std::vector<long> slots;
  for (long s = 0; s < store.records(); ++s) {
    const int episode_end = (s == 5 || s == 5 + 1 + 9 || s == 5 + 1 + 9 + 1 + 13);
    if (!episode_end) slots.push_back(s);
  }
  ASSERT_EQ(slots.size(), online.size());
  const auto batch = store.gather(slots);
  for (std::size_t b = 0; b < slots.size(); ++b) {
    SCOPED_TRACE(testing::Message() << "transition " << b);
    const auto& h = online[b].history;
    const auto state = online_window(h, history, 1);
    const auto next = online_window(h, history, 0);
    const auto pred = online_window(h, window, 1);
    for (int k = 0; k < history; ++k) {
      expect_same_frame(batch.state_windows[b][k], state[k]);
      expect_same_frame(batch.next_state_windows[b][k], next[k]);
    }
    for (int k = 0; k < window; ++k) expect_same_frame(batch.prediction_windows[b][k], pred[k]);
    EXPECT_NEAR(batch.action[b][0].item<float>(), actions[b][0], 1e-6);
    EXPECT_NEAR(batch.action[b][1].item<float>(), actions[b][1], 1e-6);
  }
  // Flags: episode 0 truncated at its last step, episode 1 terminated.
  EXPECT_EQ(batch.truncated[4].item<float>(), 1.0f);
  EXPECT_EQ(batch.terminated[4].item<float>(), 0.0f);
  EXPECT_EQ(batch.terminated[5 + 8].item<float>(), 1.0f);
  EXPECT_EQ(batch.terminated[3].item<float>(), 0.0f);
  EXPECT_FLOAT_EQ(batch.reward[2].item<float>(), 3.0f);
  EXPECT_FLOAT_EQ(batch.cost[5].item<float>(), 0.5f);
  // First transition of an episode: only the last state frame exists.
  EXPECT_EQ(batch.state_windows[5][history - 2], nullptr);
  EXPECT_NE(batch.state_windows[5][history - 1], nullptr);
  EXPECT_NE(batch.next_state_windows[5][history - 2], nullptr);
  // next_path_features is F_k of the next observation.
  EXPECT_NEAR(batch.next_path_features[0][3].item<float>(), 0.1, 1e-6);
}

TEST(ReplayFrameStore, GraphsFromStoredWindowsEqualGraphsBuiltOnline) {
  // The same check through the batched SocialGraphBuilder: s_t and s_t+1 graphs, and the 2H
  // prediction graph with its future targets, from the store vs from the online frames.
  gin::FeatureOptions f;
  f.nodes = 5;
  f.history = 3;
  f.horizon = 3;
  const gin::features::SocialGraphBuilder builder(f);
  FrameStore store({500, f.history, f.history + f.horizon, 1});
  SyntheticTraffic traffic(21, 7);
  std::vector<std::deque<Frame>> online;
  for (int episode = 0; episode < 2; ++episode) {
    traffic.reset();
    std::deque<Frame> frames{traffic.frame};
    for (int t = 0; t < 9; ++t) {
      const Frame obs = traffic.frame;
      const auto p = traffic.path();
      traffic.advance(0.1);
      frames.push_back(traffic.frame);
      store.add(obs, p, {0, 0}, 0, 0, false, t == 8, traffic.frame, traffic.path());
      online.push_back(frames);
    }
  }
  std::vector<long> slots;
  for (long s = 0; s < store.records(); ++s)
    if (store.has_transition(s)) slots.push_back(s);
  ASSERT_EQ(slots.size(), online.size());
  const auto batch = store.gather(slots);
  std::vector<gin::features::FrameWindow> stored_s, online_s, stored_n, online_n, stored_p,
      online_p;
  std::vector<std::vector<const Frame*>> keep;  // online windows must outlive the build
  keep.reserve(3 * online.size());
  const int window = f.history + f.horizon;
  for (std::size_t b = 0; b < online.size(); ++b) {
    keep.push_back(online_window(online[b], f.history, 1));
    online_s.push_back(gin::features::FrameWindow::of(keep.back()));
    keep.push_back(online_window(online[b], f.history, 0));
    online_n.push_back(gin::features::FrameWindow::of(keep.back()));
    stored_s.push_back(gin::features::FrameWindow::of(batch.state_windows[b]));
    stored_n.push_back(gin::features::FrameWindow::of(batch.next_state_windows[b]));
    if (batch.prediction_windows[b][f.history - 1] != nullptr) {
      keep.push_back(online_window(online[b], window, 1));
      online_p.push_back(gin::features::FrameWindow::of(keep.back(), f.history - 1));
      stored_p.push_back(
          gin::features::FrameWindow::of(batch.prediction_windows[b], f.history - 1));
    }
  }
  ASSERT_FALSE(stored_p.empty());
  auto expect_same = [](const gin::features::SocialGraphBatch& a,
                        const gin::features::SocialGraphBatch& b, bool future) {
    EXPECT_TRUE(torch::allclose(a.nodes, b.nodes, 1e-4, 1e-4));
    EXPECT_TRUE(torch::equal(a.mask, b.mask));
    EXPECT_TRUE(torch::allclose(a.adjacency, b.adjacency, 1e-4, 1e-4));
    EXPECT_TRUE(torch::allclose(a.positions, b.positions, 1e-4, 1e-4));
    EXPECT_TRUE(torch::equal(a.ids, b.ids));
    if (future) {
      EXPECT_TRUE(torch::allclose(a.future, b.future, 1e-4, 1e-4));
      EXPECT_TRUE(torch::equal(a.future_mask, b.future_mask));
    }
  };
  expect_same(builder.build_batch(stored_s), builder.build_batch(online_s), false);
  expect_same(builder.build_batch(stored_n), builder.build_batch(online_n), false);
  const auto stored_graph = builder.build_batch(stored_p, true);
  expect_same(stored_graph, builder.build_batch(online_p, true), true);
  EXPECT_GT(stored_graph.future_mask.sum().item<float>(), 0.0f);  // the targets are not empty
}

TEST(ReplayFrameStore, OverwrittenFramesAreMissingNotWrong) {
  FrameStore store({/*capacity*/ 6, /*history*/ 4, 0, 1});
  SyntheticTraffic traffic(1, 2);
  for (int t = 0; t < 20; ++t) {
    const Frame obs = traffic.frame;
    const auto path = traffic.path();
    traffic.advance(0.1);
    store.add(obs, path, {0, 0}, 0, 0, false, false, traffic.frame, traffic.path());
  }
  EXPECT_EQ(store.records(), 6);
  EXPECT_EQ(store.transitions(), 5);  // the newest record is the open next observation
  for (int i = 0; i < 50; ++i) {
    const auto batch = store.sample(4);
    for (std::size_t b = 0; b < batch.size(); ++b) {
      const auto& w = batch.state_windows[b];
      // Frames present form a suffix and are consecutive in time.
      for (int k = 1; k < 4; ++k) {
        if (w[k - 1]) {
          ASSERT_NE(w[k], nullptr);
          EXPECT_NEAR(w[k]->time - w[k - 1]->time, 0.1, 1e-9);
        }
      }
      ASSERT_NE(batch.next_state_windows[b][3], nullptr);
      EXPECT_NEAR(batch.next_state_windows[b][3]->time - w[3]->time, 0.1, 1e-9);
    }
  }
}

TEST(ReplayFrameStore, AbandonedEpisodeTailIsNotSampled) {
  FrameStore store({100, 1, 0, 1});
  SyntheticTraffic traffic(2, 1);
  Frame obs = traffic.frame;
  traffic.advance(0.1);
  store.add(obs, traffic.path(), {0, 0}, 0, 0, false, false, traffic.frame, traffic.path());
  // The runner resets without finishing the episode: a new episode starts.
  traffic.reset();
  obs = traffic.frame;
  traffic.advance(0.1);
  store.add(obs, traffic.path(), {1, 1}, 0, 0, false, false, traffic.frame, traffic.path());
  EXPECT_EQ(store.transitions(), 2);
  EXPECT_EQ(store.records(), 4);
  for (int i = 0; i < 20; ++i) {
    const auto batch = store.sample(8);
    for (long r : batch.records) EXPECT_TRUE(r == 0 || r == 2) << r;
  }
}

TEST(ReplayFrameStore, SamplingIsSeededAndSaveLoadRestoresEverything) {
  const std::string path = ::testing::TempDir() + "/gin_replay_test.bin";
  FrameStoreOptions options{200, 3, 6, 42};
  FrameStore a(options), b(options);
  SyntheticTraffic traffic(5, 4);
  for (int t = 0; t < 120; ++t) {
    const Frame obs = traffic.frame;
    const auto p = traffic.path();
    traffic.advance(0.1);
    const bool end = t % 37 == 36;
    a.add(obs, p, {0.01 * t, 0}, t, 0, false, end, traffic.frame, traffic.path());
    b.add(obs, p, {0.01 * t, 0}, t, 0, false, end, traffic.frame, traffic.path());
    if (end) traffic.reset();
  }
  EXPECT_EQ(a.sample(16).records, b.sample(16).records);
  a.save(path);
  const auto expected = a.sample(32);
  FrameStore restored(options);
  restored.load(path);
  EXPECT_EQ(restored.transitions(), a.transitions());
  EXPECT_EQ(restored.records(), a.records());
  EXPECT_EQ(restored.steps_added(), a.steps_added());
  const auto got = restored.sample(32);
  ASSERT_EQ(got.records, expected.records);
  EXPECT_TRUE(torch::equal(got.reward, expected.reward));
  EXPECT_TRUE(torch::equal(got.next_path_features, expected.next_path_features));
  for (std::size_t i = 0; i < got.size(); ++i)
    for (int k = 0; k < 6; ++k)
      expect_same_frame(got.prediction_windows[i][k], expected.prediction_windows[i][k]);
  // Options that do not match the file are a CheckpointError.
  FrameStore other({200, 4, 6, 42});
  EXPECT_THROW(other.load(path), gin::CheckpointError);
  std::remove(path.c_str());
}

TEST(ReplayFrameStore, DifferentSeedsSampleDifferently) {
  FrameStore a({100, 1, 0, 1}), b({100, 1, 0, 2});
  SyntheticTraffic traffic(5, 2);
  for (int t = 0; t < 50; ++t) {
    const Frame obs = traffic.frame;
    traffic.advance(0.1);
    a.add(obs, traffic.path(), {0, 0}, 0, 0, false, false, traffic.frame, traffic.path());
    b.add(obs, traffic.path(), {0, 0}, 0, 0, false, false, traffic.frame, traffic.path());
  }
  EXPECT_NE(a.sample(16).records, b.sample(16).records);
}

TEST(ReplayFrameStore, EmptyStoreCannotSample) {
  FrameStore store({10, 1, 0, 1});
  EXPECT_THROW(store.sample(1), gin::Error);
}

TEST(ReplayFrameStore, CompactAtPaperSizes) {
  // Paper sizes N 10, H 24, prediction window 2H = 48, C 10, L 2. The sensor sees up to 20
  // vehicles (40 m) in dense traffic; the store keeps all of them so windows can be rebuilt.
  const int history = 24, window = 48, sensed = 20;
  FrameStore store({5000, history, window, 1});
  SyntheticTraffic traffic(9, sensed);
  for (int t = 0; t < 3000; ++t) {
    const Frame obs = traffic.frame;
    const auto p = traffic.path();
    traffic.advance(0.05);
    const bool end = t % 500 == 499;
    store.add(obs, p, {0, 0}, 0, 0, false, end, traffic.frame, traffic.path());
    if (end) traffic.reset();
  }
  const double compact = store.bytes_per_transition();
  const double naive = FrameStore::naive_bytes_per_transition(10, history, window, 10, 2);
  std::printf(
      "[ replay ] bytes per transition: frame store %.0f B (%d sensed vehicles), naive %.0f B, "
      "ratio %.1fx\n",
      compact, sensed, naive, naive / compact);
  EXPECT_GT(naive, 40000.0);
  EXPECT_LT(compact * 10.0, naive);
}

}  // namespace
