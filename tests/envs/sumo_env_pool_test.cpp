// Several simulators at once (envs/env_pool.h): episodes stepped concurrently in a pool equal
// the same episodes run one at a time, and a simulator lost in one environment leaves the
// others undisturbed (real SUMO, label sumo; the size check is a unit test).
#include <gtest/gtest.h>
#include <signal.h>

#include <vector>

#include "envs/env_pool.h"
#include "envs/navigation_env.h"
#include "gin/error.h"
#include "sumo_test_support.h"

namespace {

using gin::envs::EnvPool;
using gin::envs::NavigationEnv;
using gin_test::append_positions;

constexpr std::uint64_t kRootSeed = 3;
constexpr int kSteps = 40;

gin::EnvOptions options() { return gin_test::options_with_npcs(10); }

std::array<double, 2> action_at(int k, int env) { return {0.5 - 0.01 * k, 0.02 * (env + 1)}; }

/// Episode `seed` alone in a fresh environment, with the actions environment `env` gets.
std::vector<double> alone(std::uint64_t seed, int env, int steps = kSteps) {
  NavigationEnv e(options(), kRootSeed);
  e.reset(seed);
  std::vector<double> t;
  for (int k = 0; k < steps && !e.episode_done(); ++k)
    append_positions(t, e.step(action_at(k, env)));
  return t;
}

TEST(EnvPool, NeedsAtLeastOneEnvironment) {
  EXPECT_THROW(EnvPool(options(), kRootSeed, 0), gin::Error);
}

TEST(EnvPoolSumo, ConcurrentEpisodesEqualTheSameEpisodesOneAtATime) {
  const std::vector<std::uint64_t> seeds{11, 12};
  EnvPool pool(options(), kRootSeed, 2);
  ASSERT_EQ(pool.size(), 2);
  EXPECT_NE(pool.env(0).simulator_pid(), pool.env(1).simulator_pid());
  for (const auto& o : pool.reset({{0, seeds[0]}, {1, seeds[1]}})) ASSERT_TRUE(o.ok()) << o.error;
  std::vector<std::vector<double>> traces(2);
  std::vector<bool> running{true, true};
  for (int k = 0; k < kSteps && (running[0] || running[1]); ++k) {
    std::vector<EnvPool::StepRequest> batch;
    for (int e = 0; e < 2; ++e)
      if (running[e]) batch.push_back({e, action_at(k, e)});
    const auto out = pool.step(batch);
    ASSERT_EQ(out.size(), batch.size());
    for (std::size_t i = 0; i < out.size(); ++i) {
      ASSERT_TRUE(out[i].ok()) << out[i].error;
      append_positions(traces[batch[i].env], out[i].result);
      if (out[i].result.terminated || out[i].result.truncated) running[batch[i].env] = false;
    }
  }
  EXPECT_EQ(traces[0], alone(seeds[0], 0));
  EXPECT_EQ(traces[1], alone(seeds[1], 1));
  EXPECT_NE(traces[0], traces[1]);
}

TEST(EnvPoolSumo, OneSimulatorLostLeavesTheOthersUndisturbed) {
  EnvPool pool(options(), kRootSeed, 2);
  for (const auto& o : pool.reset({{0, 21}, {1, 22}})) ASSERT_TRUE(o.ok()) << o.error;
  std::vector<double> trace0;
  constexpr int kKillAt = 5;
  for (int k = 0; k < kSteps; ++k) {
    if (k == kKillAt) {
      ASSERT_EQ(::kill(pool.env(1).simulator_pid(), SIGKILL), 0);
    }
    std::vector<EnvPool::StepRequest> batch{{0, action_at(k, 0)}};
    if (k <= kKillAt) batch.push_back({1, action_at(k, 1)});
    const auto out = pool.step(batch);
    ASSERT_TRUE(out[0].ok()) << out[0].error;
    append_positions(trace0, out[0].result);
    if (k == kKillAt) {
      EXPECT_FALSE(out[1].ok());
      EXPECT_NE(out[1].error.find("lost during step 6"), std::string::npos) << out[1].error;
      EXPECT_TRUE(pool.env(1).episode_done());
    } else if (k < kKillAt) {
      EXPECT_TRUE(out[1].ok()) << out[1].error;
    }
    if (out[0].result.terminated || out[0].result.truncated) break;
  }
  EXPECT_EQ(trace0, alone(21, 0));
  // The lost environment's next reset starts a new simulator; the episode is as in a fresh one.
  const auto again = pool.reset({{1, 22}});
  ASSERT_TRUE(again[0].ok()) << again[0].error;
  std::vector<double> trace1;
  for (int k = 0; k < 10 && !pool.env(1).episode_done(); ++k) {
    const auto out = pool.step({{1, action_at(k, 1)}});
    ASSERT_TRUE(out[0].ok()) << out[0].error;
    append_positions(trace1, out[0].result);
  }
  EXPECT_EQ(trace1, alone(22, 1, 10));
  EXPECT_EQ(pool.env(1).simulator_starts(), 2);
  EXPECT_EQ(pool.env(0).simulator_starts(), 1);
}

}  // namespace
