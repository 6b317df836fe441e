// The simulator in its own process (envs/navigation_env.h): a worker killed by SIGKILL, SIGABRT
// or SIGSEGV in the middle of an episode, or hung, makes step() throw SimulationError naming
// the cause; the next reset() starts a new worker and the episode runs as it would have in a
// fresh environment (real SUMO, label sumo).
#include <gtest/gtest.h>
#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <string>
#include <vector>

#include "envs/navigation_env.h"
#include "gin/error.h"
#include "gin/fault.h"
#include "sumo_test_support.h"

namespace {

using gin::envs::NavigationEnv;
using gin::envs::StepResult;

constexpr std::uint64_t kSeed = 4;
constexpr int kStepsBeforeFault = 5;

gin::EnvOptions options() { return gin_test::options_with_npcs(10); }

/// The ego and NPC positions of up to `steps` steps of episode `seed` under a fixed action.
std::vector<double> trace(NavigationEnv& env, std::uint64_t seed, int steps) {
  std::vector<double> t;
  env.reset(seed);
  for (int k = 0; k < steps; ++k) {
    const StepResult r = env.step({0.4, 0.02});
    gin_test::append_positions(t, r);
    if (r.terminated || r.truncated) break;
  }
  return t;
}

std::string step_error(NavigationEnv& env) {
  try {
    env.step({0.4, 0.02});
  } catch (const gin::SimulationError& e) {
    return e.what();
  }
  return "";
}

/// Kills the worker with `sig` after a few steps; the step throws naming the signal, the next
/// reset works, and the episode equals the same episode in an untouched environment.
void kill_mid_episode_and_recover(int sig, const std::string& name) {
  SCOPED_TRACE(name);
  NavigationEnv reference(options(), 1);
  const std::vector<double> expected = trace(reference, kSeed, 60);

  NavigationEnv env(options(), 1);
  env.reset(kSeed + 1);
  for (int k = 0; k < kStepsBeforeFault; ++k) env.step({0.4, 0.02});
  const int pid = env.simulator_pid();
  ASSERT_GT(pid, 0);
  ASSERT_EQ(::kill(pid, sig), 0);
  const std::string err = step_error(env);
  EXPECT_NE(err.find("lost during step 6"), std::string::npos) << err;
  EXPECT_NE(err.find("(" + name), std::string::npos) << err;
  EXPECT_EQ(env.simulator_pid(), -1);
  EXPECT_TRUE(env.episode_done());
  EXPECT_THROW(env.step({0.0, 0.0}), gin::Error);  // the episode is over

  EXPECT_EQ(trace(env, kSeed, 60), expected);  // a new worker, the same episode
  EXPECT_EQ(env.simulator_starts(), 2);
  EXPECT_NE(env.simulator_pid(), pid);
}

TEST(SumoWorker, SigkillMidEpisodeThrowsAndTheNextResetRecovers) {
  kill_mid_episode_and_recover(SIGKILL, "SIGKILL");
}
TEST(SumoWorker, SigabrtMidEpisodeThrowsAndTheNextResetRecovers) {
  kill_mid_episode_and_recover(SIGABRT, "SIGABRT");
}
TEST(SumoWorker, SigsegvMidEpisodeThrowsAndTheNextResetRecovers) {
  kill_mid_episode_and_recover(SIGSEGV, "SIGSEGV");
}

// The fault seam inside the worker (gin/fault.h): the 4th step request of the first worker
// segfaults there, deterministically; the restarted worker does not inherit the fault.
TEST(SumoWorker, FaultSeamSignalInsideTheWorkerFiresOnce) {
  ::setenv(gin::fault::kSignalAtVariable, "env_worker.step:4:SEGV", 1);
  NavigationEnv env(options(), 1);
  ::unsetenv(gin::fault::kSignalAtVariable);
  env.reset(kSeed);
  for (int k = 0; k < 3; ++k) env.step({0.4, 0.02});
  const std::string err = step_error(env);
  EXPECT_NE(err.find("lost during step 4: it died by signal 11 (SIGSEGV"), std::string::npos)
      << err;
  env.reset(kSeed);
  for (int k = 0; k < 20; ++k) {
    const StepResult r = env.step({0.4, 0.02});
    if (r.terminated || r.truncated) break;
  }
  EXPECT_EQ(env.simulator_starts(), 2);
}

// A stopped worker answers nothing: after env.sim_timeout_s it is killed and the step fails.
TEST(SumoWorker, HangIsKilledAfterTheTimeout) {
  gin::EnvOptions o = options();
  o.sim_timeout_s = 1.0;
  NavigationEnv env(o, 1);
  env.reset(kSeed);
  env.step({0.4, 0.02});
  ASSERT_EQ(::kill(env.simulator_pid(), SIGSTOP), 0);
  const auto t0 = std::chrono::steady_clock::now();
  const std::string err = step_error(env);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_NE(err.find("lost during step 2: no reply within 1 s (hung); killed"), std::string::npos)
      << err;
  EXPECT_GE(s, 1.0);
  EXPECT_LT(s, 10.0);
  env.reset(kSeed);
  EXPECT_NO_THROW(env.step({0.4, 0.02}));
}

// A worker lost during reset is replaced and the reset tried again, transparently.
TEST(SumoWorker, WorkerLostBetweenEpisodesIsReplacedAtReset) {
  NavigationEnv env(options(), 1);
  ::kill(env.simulator_pid(), SIGKILL);
  EXPECT_NO_THROW(env.reset(kSeed));
  EXPECT_NO_THROW(env.step({0.4, 0.02}));
  EXPECT_EQ(env.simulator_starts(), 2);
}

// SUMO's output and the loss go into the file the caller names (the trainer: RUN/sumo.log).
TEST(SumoWorker, LossIsWrittenToTheSimulatorLog) {
  gin::envs::SimulatorOptions sim;
  sim.log_file = ::testing::TempDir() + "gin_sumo_log_" + std::to_string(::getpid()) + ".log";
  std::remove(sim.log_file.c_str());
  {
    NavigationEnv env(options(), 1, sim);
    env.reset(kSeed);
    ::kill(env.simulator_pid(), SIGABRT);
    step_error(env);
    env.reset(kSeed);
  }
  std::ifstream in(sim.log_file);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("lost during step 1: it died by signal 6 (SIGABRT"), std::string::npos)
      << text;
  std::size_t starts = 0;
  for (auto p = text.find("started"); p != std::string::npos; p = text.find("started", p + 1))
    ++starts;
  EXPECT_EQ(starts, 2u) << text;
}

}  // namespace
