// SAC on the probe scenarios (env.probe, envs/probes.h): the learning targets as tests.
// Label slow (each trains for several minutes): `ctest --preset release-all -L slow`.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>

#include "gin_process.h"

namespace fs = std::filesystem;

namespace {

/// The mean of a metric in `gin eval`'s table ("collision_rate   0.0300   0.1706"); -1 if absent.
double metric(const std::string& output, const std::string& name) {
  std::istringstream lines(output);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream fields(line);
    std::string first;
    double mean = 0.0;
    if (fields >> first >> mean && first == name) return mean;
  }
  return -1.0;
}

/// Trains SAC on `probe` for `steps` env steps (seed 1), then evaluates the last checkpoint on
/// 100 deterministic episodes of another seed; returns the collision rate.
double trained_collision_rate(const std::string& probe, long steps) {
  const std::string run = ::testing::TempDir() + "gin_probe_" + probe + "_" +
                          std::to_string(::getpid());
  fs::remove_all(run);
  const std::string config =
      std::string(GIN_SOURCE_DIR) + "/experiments/configs/probes/" + probe + ".yaml";
  const auto train = gin_test::run_gin("train " + config + " --run-dir " + run +
                                       " --set train.total_steps=" + std::to_string(steps) +
                                       " --set eval.every_steps=1000000");
  EXPECT_EQ(train.code, 0) << train.output;
  const auto eval =
      gin_test::run_gin("eval " + run + "/checkpoints/latest --episodes 100 --seed 977");
  EXPECT_EQ(eval.code, 0) << eval.output;
  const double collision = metric(eval.output, "collision_rate");
  const double success = metric(eval.output, "success_rate");
  std::printf("SAC on probe %s after %ld steps: success %.2f collision %.2f (100 episodes)\n",
              probe.c_str(), steps, success, collision);
  fs::remove_all(run);
  return collision;
}

// The target: without contact in at least 95 % of 100 episodes within 10 000 steps.
constexpr long kProbeSteps = 10000;
constexpr double kMaxCollisionRate = 0.05;

TEST(ProbeSlow, SacStopsBehindAStandingVehicle) {
  EXPECT_LE(trained_collision_rate("standing", kProbeSteps), kMaxCollisionRate);
}

TEST(ProbeSlow, SacFollowsASlowLeader) {
  EXPECT_LE(trained_collision_rate("slow_leader", kProbeSteps), kMaxCollisionRate);
}

}  // namespace
