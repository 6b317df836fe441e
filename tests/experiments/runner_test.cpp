// End-to-end tests of the runner with real SUMO (label sumo): train, eval, export, resume,
// sweep and table on a tiny configuration (tests/data/tiny_gin.yaml).
#include <gtest/gtest.h>

#include <cctype>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <set>
#include <thread>

#include "experiments/run_dir.h"
#include "gin_process.h"

namespace fs = std::filesystem;
using gin_test::fresh_path;
using gin_test::kTiny;
using gin_test::read_text;
using gin_test::run_gin;

namespace {

/// Episode column of train.csv.
std::vector<long> episodes_of(const std::string& train_csv) {
  std::vector<long> episodes;
  const auto rows = gin::experiments::read_csv(train_csv);
  for (std::size_t i = 1; i < rows.size(); ++i) episodes.push_back(std::stol(rows[i][0]));
  return episodes;
}

long checkpoint_step(const std::string& run) {
  const std::string text = read_text(run + "/checkpoints/latest/runner.yaml");
  const auto pos = text.find("step: ");
  return pos == std::string::npos ? -1 : std::stol(text.substr(pos + 6));
}

/// True while the child has not exited (reaps it when it has).
bool still_running(pid_t pid, int* status) { return ::waitpid(pid, status, WNOHANG) == 0; }

/// Waits (at most 3 minutes) until the run has written its first train.csv row; false when the
/// process ended before that (status then holds its wait status).
bool wait_for_first_episode(pid_t pid, const std::string& run, int* status) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(3);
  while (!fs::exists(run + "/train.csv") ||
         gin::experiments::count_csv_rows(run + "/train.csv") < 1) {
    if (!still_running(pid, status)) return false;
    if (std::chrono::steady_clock::now() >= deadline) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

pid_t start_gin(const std::string& args) {
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string cmd = std::string(GIN_EXECUTABLE) + " " + args + " >/dev/null 2>&1";
    execl("/bin/sh", "sh", "-c", ("exec " + cmd).c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

/// Starts `gin args` (a training into `run`), sends it one SIGINT once its first episode is
/// logged and waits for it; returns the step of its last checkpoint. A run that ends before its
/// first episode, or exits other than with 0, is a test failure (and -1 when it ended early).
long train_until_sigint(const std::string& args, const std::string& run) {
  const pid_t pid = start_gin(args);
  int status = 0;
  if (!wait_for_first_episode(pid, run, &status)) {
    ADD_FAILURE() << "gin train exited early with status " << status;
    return -1;
  }
  ::kill(pid, SIGINT);
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "wait status " << status;
  return checkpoint_step(run);
}

namespace {
/// gin-drive on RUN/export/policy.pt with RUN/config.yaml, one episode; stdout and stderr.
gin_test::Result drive_exported(const std::string& run) {
  return gin_test::run_command(std::string(GIN_DRIVE_EXECUTABLE) + " " + run +
                               "/export/policy.pt --config " + run + "/config.yaml --episodes 1");
}
}  // namespace

TEST(RunnerSumo, TinyTrainingRunWritesEveryFileThenEvalAndExport) {
  const std::string run = fresh_path("e2e");
  const auto train = run_gin("train " + kTiny + " --run-dir " + run);
  ASSERT_EQ(train.code, 0) << train.output;
  for (const char* f : {"config.yaml", "log.txt", "train.csv", "eval.csv", "eval.json",
                        "checkpoints/latest/runner.yaml", "checkpoints/best/runner.yaml"})
    EXPECT_TRUE(fs::exists(run + "/" + f)) << f;
  EXPECT_EQ(checkpoint_step(run), 240);
  EXPECT_GE(gin::experiments::count_csv_rows(run + "/train.csv"), 1u);
  EXPECT_GE(gin::experiments::count_csv_rows(run + "/eval.csv"), 2u);  // step 120 and the end
  EXPECT_NE(read_text(run + "/log.txt").find("steps/s"), std::string::npos);

  const auto eval = run_gin("eval " + run + " --episodes 2");
  ASSERT_EQ(eval.code, 0) << eval.output;
  for (const char* m : {"return", "success_rate", "distance", "cost", "collision_rate",
                        "survival_step", "success_step", "ade_m"})
    EXPECT_NE(eval.output.find(m), std::string::npos) << m << "\n" << eval.output;

  const auto exported = run_gin("export " + run);
  ASSERT_EQ(exported.code, 0) << exported.output;
  for (const char* f : {"export/policy.pt", "export/predictor.pt", "export/spec.json"})
    EXPECT_TRUE(fs::exists(run + "/" + f)) << f;

  // The deployment runner drives SUMO with the exported policy alone.
  const auto drive = drive_exported(run);
  EXPECT_EQ(drive.code, 0) << drive.output;
  EXPECT_NE(drive.output.find("success_rate="), std::string::npos) << drive.output;
}

TEST(RunnerSumo, SacAndWcsacRunsExportAndGinDriveDrivesThem) {
  // The single-frame baselines deploy as GIN does: policy.pt (H = 1, no predictor.pt) and
  // spec.json, which gin-drive loads and drives with.
  for (const std::string algo : {"sac", "wcsac"}) {
    const std::string run = fresh_path("export_" + algo);
    const auto train = run_gin("train " + kTiny + " --run-dir " + run + " --set algo.name=" + algo +
                               " --set model.encoder=none --set model.head=maxpool" +
                               " --set train.total_steps=80 --set eval.every_steps=80");
    ASSERT_EQ(train.code, 0) << train.output;
    const auto exported = run_gin("export " + run);
    ASSERT_EQ(exported.code, 0) << exported.output;
    EXPECT_TRUE(fs::exists(run + "/export/policy.pt")) << algo;
    EXPECT_FALSE(fs::exists(run + "/export/predictor.pt")) << algo;
    const std::string spec = read_text(run + "/export/spec.json");
    EXPECT_NE(spec.find("\"encoder\": \"single_frame\""), std::string::npos) << spec;
    EXPECT_NE(spec.find("\"head\": \"maxpool\""), std::string::npos) << spec;
    const auto drive = drive_exported(run);
    EXPECT_EQ(drive.code, 0) << algo << "\n" << drive.output;
    EXPECT_NE(drive.output.find("success_rate="), std::string::npos) << drive.output;
  }
}

TEST(RunnerSumo, ExistingRunDirectoryWithoutResumeIsRefused) {
  const std::string run = fresh_path("exists");
  fs::create_directories(run);
  std::ofstream(run + "/something") << "x";
  const auto r = run_gin("train " + kTiny + " --run-dir " + run);
  EXPECT_EQ(r.code, 64) << r.output;
  EXPECT_NE(r.output.find("--resume"), std::string::npos) << r.output;
}

TEST(RunnerSumo, SigkillThenResumeEndsAtTheSameStepsWithoutGaps) {
  const std::string run = fresh_path("kill");
  const std::string args = "train " + kTiny + " --run-dir " + run + " --set train.total_steps=400";
  const pid_t pid = start_gin(args);
  // Kill it once the first checkpoint exists.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(3);
  int status = 0;
  bool running = true;
  while (checkpoint_step(run) < 80 && std::chrono::steady_clock::now() < deadline &&
         (running = still_running(pid, &status)))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(running) << "gin train exited early with status " << status;
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  ASSERT_GE(checkpoint_step(run), 80) << "no checkpoint before the deadline";
  ASSERT_LT(checkpoint_step(run), 400) << "finished before it could be killed";

  const auto resumed = run_gin(args + " --resume");
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_EQ(checkpoint_step(run), 400);
  const auto episodes = episodes_of(run + "/train.csv");
  ASSERT_FALSE(episodes.empty());
  for (std::size_t i = 0; i < episodes.size(); ++i) EXPECT_EQ(episodes[i], static_cast<long>(i));
}

/// The number before `label` in the last line of `log` that contains `marker`, or -1.
long number_before(const std::string& log, const std::string& marker, const std::string& label) {
  const auto line_at = log.rfind(marker);
  if (line_at == std::string::npos) return -1;
  const auto end = log.find(label, line_at);
  if (end == std::string::npos) return -1;
  auto start = end;
  while (start > 0 && std::isdigit(static_cast<unsigned char>(log[start - 1]))) --start;
  return start < end ? std::stol(log.substr(start, end - start)) : -1;
}

/// Trains the tiny run, killed (SIGKILL, from inside the trainer) right after its first
/// checkpoint, then resumes it to the end. Returns the run's log.
std::string killed_after_first_checkpoint_then_resumed(const std::string& run,
                                                       const std::string& extra) {
  const std::string args = "train " + kTiny + " --run-dir " + run + extra;
  const auto killed = run_gin(args, "GIN_FAULT_KILL_AT=checkpoint.done:1");
  EXPECT_NE(killed.code, 0) << killed.output;
  EXPECT_GE(checkpoint_step(run), 80);
  const auto resumed = run_gin(args + " --resume");
  EXPECT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_EQ(checkpoint_step(run), 240);
  return read_text(run + "/log.txt");
}

TEST(RunnerSumo, ResumeKeepsTheReplayByDefaultAndUpdatesWaitForStoredTransitions) {
  // Default: the checkpoint holds the replay, the resumed run continues with all of it.
  const std::string kept = fresh_path("replay_kept");
  const std::string kept_log = killed_after_first_checkpoint_then_resumed(kept, "");
  const long resumed_with = number_before(kept_log, "resumed ", " transitions in the replay");
  EXPECT_GE(resumed_with, 80) << kept_log;
  const long updates_kept = number_before(kept_log, "checkpoint at step 240", " updates");
  // tiny_gin.yaml: update_after 40, one update per step: steps 41..240.
  EXPECT_EQ(updates_kept, 200) << kept_log;
  // Without the replay (train.save_replay false) the resumed run refills update_after
  // transitions before it updates again, instead of sampling batches from a handful.
  const std::string lost = fresh_path("replay_lost");
  const std::string lost_log =
      killed_after_first_checkpoint_then_resumed(lost, " --set train.save_replay=false");
  EXPECT_EQ(number_before(lost_log, "resumed ", " transitions in the replay"), 0) << lost_log;
  EXPECT_EQ(number_before(lost_log, "checkpoint at step 240", " updates"), 200 - 40) << lost_log;
}

TEST(RunnerSumo, FractionalUpdatesPerStepAreSpreadAndSurviveResume) {
  // train.updates_per_step 0.5: one update every second env step once the replay holds
  // update_after (40) transitions: steps 41..240 run 100 updates, killed and resumed or not.
  const std::string run = fresh_path("half_updates");
  const std::string log =
      killed_after_first_checkpoint_then_resumed(run, " --set train.updates_per_step=0.5");
  EXPECT_EQ(number_before(log, "checkpoint at step 240", " updates"), 100) << log;
}

/// Mean of a numeric column of train.csv over its rows.
double train_column_mean(const std::string& train_csv, const std::string& column) {
  const auto rows = gin::experiments::read_csv(train_csv);
  if (rows.size() < 2) return 0.0;
  const auto it = std::find(rows[0].begin(), rows[0].end(), column);
  if (it == rows[0].end()) return 0.0;
  const std::size_t c = static_cast<std::size_t>(it - rows[0].begin());
  double sum = 0.0;
  for (std::size_t i = 1; i < rows.size(); ++i) sum += std::stod(rows[i][c]);
  return sum / static_cast<double>(rows.size() - 1);
}

TEST(RunnerSumo, RuleDriverWarmUpDrivesAlongTheRouteWhereUniformActionsDoNot) {
  // 400 warm-up steps and no update: the episodes of train.csv are the warm-up's. The rule
  // driver's (train.warmup_policy rule) get far along their routes; uniform actions do not;
  // its noise (train.warmup_noise) changes the actions and so the episodes.
  const std::string common =
      " --set train.total_steps=400 --set train.random_steps=400 --set train.update_after=1999"
      " --set eval.every_steps=100000";
  double distance[3] = {0, 0, 0};
  std::string rows[3];
  const char* variants[3] = {"", " --set train.warmup_policy=rule",
                             " --set train.warmup_policy=rule --set train.warmup_noise=0"};
  for (int v = 0; v < 3; ++v) {
    const std::string run = fresh_path("warmup" + std::to_string(v));
    const auto r = run_gin("train " + kTiny + " --run-dir " + run + common + variants[v]);
    ASSERT_EQ(r.code, 0) << r.output;
    distance[v] = train_column_mean(run + "/train.csv", "distance");
    rows[v] = read_text(run + "/train.csv");
  }
  EXPECT_GT(distance[1], 2.0 * distance[0] + 10.0)
      << "rule " << distance[1] << " m vs uniform " << distance[0] << " m";
  EXPECT_GT(distance[2], 2.0 * distance[0] + 10.0)
      << "rule without noise " << distance[2] << " m vs uniform " << distance[0] << " m";
  EXPECT_NE(rows[1], rows[2]) << "train.warmup_noise changed nothing";
}

TEST(RunnerSumo, SigintThenResumeEqualsAnUninterruptedRun) {
  const std::string straight = fresh_path("straight");
  const std::string stopped = fresh_path("stopped");
  const std::string common = " --set train.total_steps=300 --set train.save_replay=true";
  const auto a = run_gin("train " + kTiny + " --run-dir " + straight + common);
  ASSERT_EQ(a.code, 0) << a.output;

  const std::string args = "train " + kTiny + " --run-dir " + stopped + common;
  const long at = train_until_sigint(args, stopped);
  ASSERT_GT(at, 0);
  ASSERT_LT(at, 300) << "finished before the signal";

  const auto resumed = run_gin(args + " --resume");
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_EQ(read_text(stopped + "/train.csv"), read_text(straight + "/train.csv"));
  EXPECT_EQ(read_text(stopped + "/eval.csv"), read_text(straight + "/eval.csv"));
}

TEST(RunnerSumo, SupervisedRunPassesSigintOnOnceAndDoesNotRestart) {
  // gin train --restarts: the parent gets the signal and forwards it once, so the child stops at
  // the end of its episode (a second SIGINT would mean "stop now"), and a stop is not a crash.
  const std::string run = fresh_path("supervised_sigint");
  const long at = train_until_sigint(
      "train " + kTiny + " --run-dir " + run + " --set train.total_steps=300 --restarts 3", run);
  EXPECT_GT(at, 0);
  EXPECT_LT(at, 300) << "finished before the signal";
  EXPECT_EQ(read_text(run + "/log.txt").find("[supervisor]"), std::string::npos);
  EXPECT_NE(read_text(run + "/log.txt").find("stop requested: stopped at the end of episode"),
            std::string::npos);
}

TEST(RunnerSumo, SweepTwoSeedsTwoJobsThenTable) {
  const std::string out = fresh_path("sweep");
  const auto sweep = run_gin("sweep " + kTiny + " --seeds 1,2 --jobs 2 --out-dir " + out +
                             " --set train.total_steps=120 --set eval.every_steps=120"
                             " --set log.progress_seconds=0.01");
  ASSERT_EQ(sweep.code, 0) << sweep.output;
  const auto table = run_gin("table " + out + "/seed_1 " + out + "/seed_2 --csv " + out + "/t.csv");
  ASSERT_EQ(table.code, 0) << table.output;
  EXPECT_NE(table.output.find("| GIN-tiny | 2 |"), std::string::npos) << table.output;
  EXPECT_NE(table.output.find(" ± "), std::string::npos) << table.output;
  EXPECT_TRUE(fs::exists(out + "/t.csv"));
  // One run: its values, no spread.
  const auto one = run_gin("table " + out + "/seed_1");
  ASSERT_EQ(one.code, 0) << one.output;
  EXPECT_NE(one.output.find("| GIN-tiny | 1 |"), std::string::npos) << one.output;
  EXPECT_EQ(one.output.find("±"), std::string::npos) << one.output;
  // Progress into a file (stderr not a terminal): at most every 30 s or 5 % of the run, so a
  // 120-step run logs at most 21 progress lines plus the last, although log.progress_seconds
  // 0.01 asks for one every 10 ms (what a terminal gets).
  const std::string log = read_text(out + "/seed_1/log.txt");
  std::size_t lines = 0;
  for (std::size_t at = log.find("steps/s ETA"); at != std::string::npos;
       at = log.find("steps/s ETA", at + 1))
    ++lines;
  EXPECT_GE(lines, 1u);
  EXPECT_LE(lines, 22u) << log;
}

}  // namespace
