#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <map>

#include "envs/navigation_env.h"
#include "envs/rule_driver.h"
#include "gin/seed.h"
#include "sumo_test_support.h"

namespace {

using gin::envs::NavigationEnv;
using gin::envs::RuleDriver;

// The rule driver's success rate on the default scenario (default map, 40 NPCs of which 10 %
// ignore lights and right of way, routes 150-250 m). Budget: 30 episodes; threshold below.
constexpr int kEpisodes = 30;
constexpr double kMinSuccessRate = 0.6;

TEST(SumoRuleDriver, SuccessRateOnTheDefaultScenario) {
  gin::EnvOptions o;
  NavigationEnv env(o, 2024);
  RuleDriver driver(o, env.network());
  std::map<gin::EndReason, int> reasons;
  long long steps = 0;
  for (int k = 0; k < kEpisodes; ++k) {
    const auto obs = env.reset(gin::derive_seed(99, static_cast<std::uint64_t>(k)));
    const gin_test::DrivenEpisode e =
        gin_test::drive_rule_driver(env, driver, obs, std::numeric_limits<int>::max());
    steps += e.steps;
    ++reasons[e.last.info.reason];
  }
  const double success = static_cast<double>(reasons[gin::EndReason::goal]) / kEpisodes;
  std::string summary;
  for (const auto& [reason, n] : reasons)
    summary += std::string(gin::config::name_of(reason)) + "=" + std::to_string(n) + " ";
  std::printf("rule driver: success_rate=%.3f over %d episodes (%s) steps=%lld\n", success,
              kEpisodes, summary.c_str(), steps);
  RecordProperty("success_rate", std::to_string(success));
  EXPECT_GE(success, kMinSuccessRate) << summary;
  EXPECT_EQ(reasons[gin::EndReason::sim_error], 0);
}

}  // namespace
