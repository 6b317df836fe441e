// Episodes spread over several simulators (gin rollout/collect/eval --workers K): the
// per-episode results do not depend on K (real SUMO, label sumo); the libtraci worker and
// --gui (sumo-gui on a virtual display) give the headless episodes; --gui without a display
// stops with one line before anything starts (unit).
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "gin_process.h"

namespace {

using gin_test::fresh_dir;
using gin_test::kTiny;
using gin_test::Result;
using gin_test::run_gin;

/// The lines of `text` that start with `prefix`, in order.
std::vector<std::string> lines_starting(const std::string& text, const std::string& prefix) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(prefix, 0) == 0) out.push_back(line);
  return out;
}

TEST(ParallelSumo, RolloutEpisodesAreTheSameForOneAndTwoWorkers) {
  for (const char* policy : {"rule", "random"}) {
    SCOPED_TRACE(policy);
    const std::string args = "rollout " + kTiny + " --policy " + policy + " --episodes 5";
    const Result one = run_gin(args + " --workers 1");
    const Result two = run_gin(args + " --workers 2");
    ASSERT_EQ(one.code, 0) << one.output;
    ASSERT_EQ(two.code, 0) << two.output;
    const auto a = lines_starting(one.output, "episode=");
    ASSERT_EQ(a.size(), 5u) << one.output;
    EXPECT_EQ(a, lines_starting(two.output, "episode="));
    EXPECT_EQ(lines_starting(one.output, "summary "), lines_starting(two.output, "summary "));
    EXPECT_NE(two.output.find("workers=2"), std::string::npos) << two.output;
    EXPECT_NE(a[0].substr(a[0].find(' ')), a[1].substr(a[1].find(' ')));  // episodes differ
  }
}

TEST(ParallelSumo, CollectWritesTheSameFileForOneAndThreeWorkers) {
  const std::string dir = fresh_dir("parallel_collect");
  for (const char* mode : {"--episodes 4", "--successes 1 --max-episodes 6"}) {
    SCOPED_TRACE(mode);
    const std::string args = "collect " + kTiny + " " + mode + " --out " + dir;
    const Result one = run_gin(args + "/one.bin --workers 1");
    const Result three = run_gin(args + "/three.bin --workers 3");
    // The tiny config's 8 s episodes never reach the goal: --successes runs its 6 tries and
    // fails (exit 2) the same way for any number of workers.
    const int expected = std::string(mode).find("--successes") == std::string::npos ? 0 : 2;
    ASSERT_EQ(one.code, expected) << one.output;
    ASSERT_EQ(three.code, expected) << three.output;
    const auto episodes = lines_starting(one.output, "episode=");
    EXPECT_EQ(episodes.size(), expected == 0 ? 4u : 6u) << one.output;
    EXPECT_EQ(episodes, lines_starting(three.output, "episode="));
    if (expected == 0)
      EXPECT_EQ(gin_test::read_text(dir + "/one.bin"), gin_test::read_text(dir + "/three.bin"));
    else
      EXPECT_EQ(lines_starting(one.output, "gin: error"),
                lines_starting(three.output, "gin: error"));
  }
}

const std::string kTraciWorker =
    (std::filesystem::path(GIN_EXECUTABLE).parent_path() / "gin-env-worker-traci").string();

TEST(ParallelSumo, TheLibtraciWorkerRunsTheSameEpisodes) {
  // gin-env-worker-traci (the simulation on libtraci, what --gui runs) with plain sumo behind
  // it gives the episodes of gin-env-worker (libsumo in the worker), line for line.
  const std::string args = "rollout " + kTiny + " --policy rule --episodes 3 --workers 1";
  const Result libsumo = run_gin(args);
  const Result libtraci = run_gin(args, "GIN_ENV_WORKER=" + kTraciWorker);
  ASSERT_EQ(libsumo.code, 0) << libsumo.output;
  ASSERT_EQ(libtraci.code, 0) << libtraci.output;
  const auto a = lines_starting(libsumo.output, "episode=");
  ASSERT_EQ(a.size(), 3u) << libsumo.output;
  EXPECT_EQ(a, lines_starting(libtraci.output, "episode="));
}

TEST(GuiSumo, GuiEpisodesAreTheHeadlessOnes) {
  // sumo-gui on a virtual display (xvfb-run, installed by scripts/setup.sh): the same episodes
  // as headless, the second one after a reload of the same window.
  if (gin_test::run_command("command -v xvfb-run").code != 0)
    GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs it)";
  const std::string args = "rollout " + kTiny + " --policy rule --episodes 2 --workers 1";
  const Result headless = run_gin(args);
  const Result gui =
      gin_test::run_command("xvfb-run -a " + std::string(GIN_EXECUTABLE) + " " + args + " --gui");
  ASSERT_EQ(headless.code, 0) << headless.output;
  ASSERT_EQ(gui.code, 0) << gui.output;
  const auto a = lines_starting(headless.output, "episode=");
  ASSERT_EQ(a.size(), 2u) << headless.output;
  EXPECT_EQ(a, lines_starting(gui.output, "episode=")) << gui.output;
}

TEST(Parallel, GuiWithoutADisplayStopsWithOneLineBeforeStartingAnything) {
  const std::string dir = fresh_dir("gui_no_display");
  for (const std::string& args :
       {"rollout " + kTiny + " --policy rule --episodes 1 --gui", "eval " + dir + " --gui"}) {
    SCOPED_TRACE(args);
    const Result r = run_gin(args, "env -u DISPLAY GIN_ENV_WORKER=/nonexistent/gin-env-worker");
    EXPECT_EQ(r.code, 64) << r.output;
    EXPECT_EQ(r.output,
              "gin: usage error: --gui needs a display, and $DISPLAY is not set: run it in a "
              "desktop session (or under xvfb-run), or leave --gui out\n");
  }
  const Result many = run_gin("rollout " + kTiny + " --policy rule --gui --workers 2",
                              "DISPLAY=:99 GIN_ENV_WORKER=/nonexistent/gin-env-worker");
  EXPECT_EQ(many.code, 64) << many.output;
  EXPECT_NE(many.output.find("--gui shows one simulation: use --workers 1"), std::string::npos)
      << many.output;
}

TEST(Parallel, TheSimulatorWorkersDoNotLoadLibtorch) {
  // Their start-up is paid once per simulator (K at once, again after every simulator fault):
  // libtorch's loading and operator registration were most of it (docs/RESULTS.md, "The
  // worker's start-up without libtorch"). gin itself does load it, which shows that the check can see it.
  const std::string dir = std::filesystem::path(GIN_EXECUTABLE).parent_path().string();
  const Result gin = gin_test::run_command("ldd " + std::string(GIN_EXECUTABLE));
  ASSERT_EQ(gin.code, 0) << gin.output;
  EXPECT_NE(gin.output.find("libtorch"), std::string::npos) << gin.output;
  for (const char* worker : {"gin-env-worker", "gin-env-worker-traci"}) {
    const Result r = gin_test::run_command("ldd " + dir + "/" + worker);
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_EQ(r.output.find("libtorch"), std::string::npos) << worker << ":\n" << r.output;
    EXPECT_EQ(r.output.find("libc10"), std::string::npos) << worker << ":\n" << r.output;
  }
}

TEST(Parallel, WorkersMustBePositive) {
  const Result r = run_gin("rollout " + kTiny + " --policy rule --workers 0");
  EXPECT_EQ(r.code, 64) << r.output;
  EXPECT_NE(r.output.find("--workers"), std::string::npos) << r.output;
}

}  // namespace
