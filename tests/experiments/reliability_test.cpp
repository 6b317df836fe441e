// The reliability matrix of docs/RELIABILITY.md: bad input, faults and determinism, with real
// SUMO and the real `gin` executable (label sumo).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>
#include <vector>

#include <torch/script.h>
#include <torch/torch.h>

#include <map>

#include "experiments/run_dir.h"
#include "gin_process.h"

namespace fs = std::filesystem;
using gin_test::fresh_path;
using gin_test::kTiny;
using gin_test::read_text;
using gin_test::run_gin;

namespace {

long checkpoint_step(const std::string& dir) {
  const std::string text = read_text(dir + "/runner.yaml");
  const auto pos = text.find("step: ");
  return pos == std::string::npos ? -1 : std::stol(text.substr(pos + 6));
}

/// A finished tiny run to damage in the checkpoint tests (120 steps).
std::string trained_run(const std::string& name) {
  const std::string run = fresh_path(name);
  const auto r = run_gin("train " + kTiny + " --run-dir " + run + " --set train.total_steps=120");
  EXPECT_EQ(r.code, 0) << r.output;
  return run;
}

int line_count(const std::string& text) {
  int n = 0;
  for (const char c : text) n += c == '\n';
  return n;
}

// ---------------------------------------------------------------- bad input

/// `gin train` of the tiny configuration with `overrides` stops with a data error (exit code 2)
/// whose one-line message holds `expected`, before it writes a run directory.
void expect_refused_before_the_run(const std::string& name, const std::string& overrides,
                                   const std::string& expected) {
  const std::string run = fresh_path(name);
  const auto r = run_gin("train " + kTiny + " --run-dir " + run + overrides);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("gin: error: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(expected), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(run)) << "a run directory was left behind";
}

TEST(ReliabilitySumo, MissingNetFileIsOneLineAndLeavesNoRun) {
  expect_refused_before_the_run("nonet", " --set env.net_file=/no/such/map.net.xml",
                                "/no/such/map.net.xml");
}

TEST(ReliabilitySumo, FileThatIsNotASumoNetwork) {
  const std::string net = gin_test::write_temp("not_a_network.net.xml", "<html>hello</html>\n");
  expect_refused_before_the_run("notnet", " --set env.net_file=" + net, "not_a_network.net.xml");
}

TEST(ReliabilitySumo, NetworkWithoutARouteOfTheRequestedLength) {
  expect_refused_before_the_run(
      "noroute", " --set env.route_length_min=50000 --set env.route_length_max=60000", "route");
}

TEST(ReliabilitySumo, CheckpointFromAnotherConfigNamesTheTensor) {
  const std::string run = trained_run("otherconfig");
  // Same checkpoint, a configuration with wider graph convolutions.
  const auto cfg = run_gin("config " + run + "/config.yaml --set model.channels=16 --out " + run +
                           "/config.yaml");
  ASSERT_EQ(cfg.code, 0) << cfg.output;
  const auto r = run_gin("eval " + run + " --episodes 1");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("agent.pt"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("encoder"), std::string::npos) << "tensor not named:\n" << r.output;
  EXPECT_FALSE(fs::exists(run + "/eval.json") &&
               read_text(run + "/eval.json").find("\"episodes\": 1,") != std::string::npos);
}

TEST(ReliabilitySumo, TruncatedCheckpointIsACheckpointError) {
  const std::string run = trained_run("truncated");
  const std::string agent = run + "/checkpoints/latest/agent.pt";
  ASSERT_TRUE(fs::exists(agent));
  fs::resize_file(agent, fs::file_size(agent) / 2);
  const auto r = run_gin("eval " + run + "/checkpoints/latest --episodes 1");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("agent.pt"), std::string::npos) << r.output;
  EXPECT_EQ(line_count(r.output.substr(r.output.find("gin: error"))), 1) << r.output;
}

TEST(ReliabilitySumo, CorruptedCheckpointIsACheckpointError) {
  const std::string run = trained_run("corrupted");
  const std::string agent = run + "/checkpoints/latest/agent.pt";
  std::string bytes = read_text(agent);
  ASSERT_GT(bytes.size(), 1000u);
  for (std::size_t i = bytes.size() / 3; i < bytes.size() / 3 + 256; ++i) bytes[i] ^= 0x5A;
  std::ofstream(agent, std::ios::binary | std::ios::trunc) << bytes;
  const auto r = run_gin("eval " + run + "/checkpoints/latest --episodes 1");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("agent.pt"), std::string::npos) << r.output;
}

TEST(ReliabilitySumo, PolicyWithOtherInputShapesThanTheConfig) {
  const std::string run = trained_run("shapes");
  ASSERT_EQ(run_gin("export " + run).code, 0);
  const gin_test::Result drive = gin_test::run_command(
      std::string(GIN_DRIVE_EXECUTABLE) + " " + run + "/export/policy.pt --config " + run +
      "/config.yaml --set features.nodes=6 --episodes 1");
  const std::string& out = drive.output;
  EXPECT_EQ(drive.code, 2) << out;
  EXPECT_NE(out.find("does not accept"), std::string::npos) << out;
  EXPECT_NE(out.find("features.nodes 6"), std::string::npos) << out;
}

TEST(ReliabilitySumo, FullDiskWhileCheckpointingKeepsThePreviousCheckpoint) {
  // A 200 KiB file-size limit: the first checkpoint (~100 KiB of agent) may fit or not; the
  // replay (save_replay) does not. Either way: exit 2 with a message, no torn checkpoint.
  const std::string run = fresh_path("diskfull");
  const std::string cmd = "sh -c 'ulimit -f 200; exec " + std::string(GIN_EXECUTABLE) + " train " +
                          kTiny + " --run-dir " + run +
                          " --set train.save_replay=true --set train.replay_size=200000' 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buf[1024];
  while (fgets(buf, sizeof buf, pipe)) out += buf;
  const int status = pclose(pipe);
  EXPECT_EQ(WEXITSTATUS(status), 2) << out;
  EXPECT_NE(out.find("could not be written"), std::string::npos) << out;
  EXPECT_NE(out.find("previous checkpoint is kept"), std::string::npos) << out;
  // Whatever is at checkpoints/latest is complete (or there is none).
  if (fs::exists(run + "/checkpoints/latest")) {
    EXPECT_GT(checkpoint_step(run + "/checkpoints/latest"), 0);
    EXPECT_TRUE(fs::exists(run + "/checkpoints/latest/agent.pt"));
  }
  EXPECT_FALSE(fs::exists(run + "/checkpoints/latest.tmp")) << "temporary checkpoint left";
}

// ---------------------------------------------------------------- faults

TEST(ReliabilitySumo, SumoErrorMidEpisodeTruncatesAndTrainingContinues) {
  for (const char* kind : {"error", "throw"}) {
    const std::string run = fresh_path(std::string("sumofault_") + kind);
    const auto r = run_gin(std::string("train ") + kTiny + " --run-dir " + run);
    ASSERT_EQ(r.code, 0) << r.output;  // warm-up: the same run without the hook works
    fs::remove_all(run);
    const std::string env = std::string("GIN_FAULT_SUMO_STEP=30 GIN_FAULT_SUMO_KIND=") + kind + " ";
    const std::string cmd =
        env + GIN_EXECUTABLE + " train " + kTiny + " --run-dir " + run + " 2>&1";
    FILE* pipe = popen(cmd.c_str(), "r");
    std::string out;
    char buf[1024];
    while (fgets(buf, sizeof buf, pipe)) out += buf;
    EXPECT_EQ(WEXITSTATUS(pclose(pipe)), 0) << out;
    EXPECT_NE(read_text(run + "/train.csv").find(",sim_error,"), std::string::npos) << kind;
    EXPECT_EQ(read_text(run + "/log.txt").find(" 0 SUMO faults"), std::string::npos) << kind;
    EXPECT_NE(read_text(run + "/log.txt").find("SUMO faults"), std::string::npos) << kind;
    EXPECT_EQ(checkpoint_step(run + "/checkpoints/latest"), 240) << kind;
  }
}

/// The replay sizes the checkpoint lines of a log report, in order.
static std::vector<long> replay_sizes(const std::string& log) {
  std::vector<long> sizes;
  const std::string key = " transitions in the replay";
  for (auto p = log.find(key); p != std::string::npos; p = log.find(key, p + 1)) {
    const auto open = log.rfind('(', p);
    sizes.push_back(std::stol(log.substr(open + 1, p - open - 1)));
  }
  return sizes;
}

// The simulator process (gin-env-worker) dies in the middle of a training episode, killed from
// inside at its 30th step request by the fault seam: that episode is sim_error, the same gin
// process trains on to total_steps with its replay, exit 0.
TEST(ReliabilitySumo, SimulatorProcessCrashMidEpisodeIsSimErrorAndTrainingGoesOn) {
  for (const char* sig : {"KILL", "ABRT", "SEGV"}) {
    SCOPED_TRACE(sig);
    const std::string run = fresh_path(std::string("simcrash_") + sig);
    const auto r = run_gin("train " + kTiny + " --run-dir " + run,
                           std::string("GIN_FAULT_SIGNAL_AT=env_worker.step:30:") + sig);
    ASSERT_EQ(r.code, 0) << r.output;
    const std::string csv = read_text(run + "/train.csv");
    int sim_errors = 0;
    for (auto p = csv.find(",sim_error,"); p != std::string::npos;
         p = csv.find(",sim_error,", p + 1))
      ++sim_errors;
    EXPECT_EQ(sim_errors, 1) << csv;
    const std::string log = read_text(run + "/log.txt");
    EXPECT_NE(log.find(std::string("lost during step")), std::string::npos) << log;
    EXPECT_NE(log.find(std::string("(SIG") + sig), std::string::npos) << log;
    EXPECT_NE(log.find("training finished: 240 steps"), std::string::npos) << log;
    EXPECT_NE(log.find(" 1 SUMO faults"), std::string::npos) << log;
    EXPECT_EQ(checkpoint_step(run + "/checkpoints/latest"), 240);
    const std::vector<long> sizes = replay_sizes(log);
    ASSERT_GE(sizes.size(), 3u) << log;
    for (std::size_t i = 1; i < sizes.size(); ++i)
      EXPECT_GE(sizes[i], sizes[i - 1]) << "the replay shrank: " << log;
    EXPECT_GE(sizes.back(), 200);
    // The loss is in the run's simulator log, after the output of the process that died.
    const std::string sumo_log = read_text(run + "/sumo.log");
    EXPECT_NE(sumo_log.find(std::string("(SIG") + sig), std::string::npos) << sumo_log;
    fs::remove_all(run);
  }
}

// gin eval with the simulator killed in the first episode: that episode is reported as lost to
// sim_error, the others are evaluated, exit 0.
TEST(ReliabilitySumo, EvalReportsEpisodesLostToSimError) {
  const std::string run = trained_run("evalcrash");
  const std::string out = run + "/eval_crash.json";
  const auto r =
      run_gin("eval " + run + " --episodes 3 --out " + out, "GIN_FAULT_KILL_AT=env_worker.step:5");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("episodes=2\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("sim_error_episodes=1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("evaluation episode 0: lost to sim_error"), std::string::npos)
      << r.output;
  const std::string json = read_text(out);
  EXPECT_NE(json.find("\"sim_error_episodes\": 1"), std::string::npos) << json;
  EXPECT_NE(json.find("\"reason\": \"sim_error\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"episodes\": 2"), std::string::npos) << json;  // metrics over the others
  fs::remove_all(run);
}

TEST(ReliabilitySumo, NonFiniteLossStopsNamingLossAndStepThenResumes) {
  const std::string run = fresh_path("nan");
  const std::string cmd = std::string("GIN_FAULT_LOSS_STEP=150 ") + GIN_EXECUTABLE + " train " +
                          kTiny + " --run-dir " + run + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buf[1024];
  while (fgets(buf, sizeof buf, pipe)) out += buf;
  EXPECT_EQ(WEXITSTATUS(pclose(pipe)), 2) << out;
  EXPECT_NE(out.find("loss"), std::string::npos) << "loss not named:\n" << out;
  EXPECT_NE(out.find("at env step"), std::string::npos) << out;
  EXPECT_NE(out.find("last good checkpoint"), std::string::npos) << out;
  const long kept = checkpoint_step(run + "/checkpoints/latest");
  EXPECT_GT(kept, 0);
  EXPECT_LT(kept, 150 + 80);
  const auto resumed = run_gin("train " + kTiny + " --run-dir " + run + " --resume");
  EXPECT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_EQ(checkpoint_step(run + "/checkpoints/latest"), 240);
}

/// The episode column of train.csv is 0, 1, ..., n-1.
bool episodes_contiguous(const std::string& csv) {
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);  // header
  long expected = 0;
  while (std::getline(lines, line))
    if (std::stol(line.substr(0, line.find(','))) != expected++) return false;
  return expected > 0;
}

TEST(ReliabilitySumo, ProcessAbortIsRestartedFromTheLatestCheckpoint) {
  // As libsumo aborting on an internal assertion: the hook aborts at env step 150 (checkpoints
  // every 80 steps), in the first attempt only.
  const std::string bare = fresh_path("abort_bare");
  const auto died = run_gin("train " + kTiny + " --run-dir " + bare, "GIN_FAULT_ABORT_STEP=150");
  EXPECT_EQ(died.code, 128 + SIGABRT) << died.output;
  EXPECT_EQ(checkpoint_step(bare + "/checkpoints/latest"), 80);

  const std::string run = fresh_path("abort_supervised");
  const auto r =
      run_gin("train " + kTiny + " --run-dir " + run + " --restarts 2", "GIN_FAULT_ABORT_STEP=150");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("restart 1 of 2 from the latest checkpoint"), std::string::npos)
      << r.output;
  EXPECT_NE(
      read_text(run + "/log.txt").find("[supervisor] the training process died with signal 6"),
      std::string::npos);
  EXPECT_EQ(checkpoint_step(run + "/checkpoints/latest"), 240);
  EXPECT_TRUE(episodes_contiguous(read_text(run + "/train.csv"))) << read_text(run + "/train.csv");
}

// A kill at every fault point of a checkpoint write (gin/fault.h), in the first checkpoint and in
// a later one: the process dies there by SIGKILL, whatever checkpoint is left loads, and
// --resume runs to the end.

/// The run of the kill test: a checkpoint at every episode end, the replay saved too (so that
/// its points are reached), the only evaluation at the end.
constexpr long kKillTestSteps = 160;  // two episodes of 80 steps: two checkpoints, then the end
const std::string kKillTestSets = " --set train.total_steps=" + std::to_string(kKillTestSteps) +
                                  " --set train.checkpoint_every=1 --set eval.every_steps=100000"
                                  " --set train.save_replay=true";

/// Points a checkpoint write must reach (the test kills at every point it finds; these make
/// sure the seam is still wired in).
const std::vector<std::string> kCheckpointPoints = {
    "checkpoint.begin",          "checkpoint.agent_written", "checkpoint.checksums_written",
    "checkpoint.runner_written", "checkpoint.old_moved",     "checkpoint.tmp_renamed",
    "checkpoint.old_removing",   "checkpoint.done",          "atomic_file.partial",
    "atomic_file.unrenamed",     "replay.partial",           "replay.unrenamed"};

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

/// Runs `exec gin args` in a child with `env_name=env_value` set; stdout and stderr go to
/// `log`. Returns the wait status of gin itself (exec: no shell in between).
int gin_status(const std::string& args, const std::string& env_name, const std::string& env_value,
               const std::string& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    ::setenv(env_name.c_str(), env_value.c_str(), 1);
    const std::string cmd =
        "exec " + std::string(GIN_EXECUTABLE) + " " + args + " >" + log + " 2>&1";
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

TEST(ReliabilitySumo, SigkillAtEveryCheckpointFaultPointLeavesALoadableCheckpoint) {
  // 1. A traced run without a kill: which points a run reaches, in order. Runs are deterministic,
  //    so a run killed at the n-th hit of a point has gone the same way up to there.
  const std::string traced = fresh_path("killtrace");
  const std::string trace_file = traced + ".trace";
  fs::remove(trace_file);
  const std::string traced_log = traced + ".log";
  const int traced_status = gin_status("train " + kTiny + " --run-dir " + traced + kKillTestSets,
                                       "GIN_FAULT_TRACE", trace_file, traced_log);
  ASSERT_TRUE(WIFEXITED(traced_status) && WEXITSTATUS(traced_status) == 0) << read_text(traced_log);
  const std::vector<std::string> trace = lines_of(read_text(trace_file));

  // 2. The checkpoints in the trace: [begin, done] index ranges.
  std::vector<std::pair<std::size_t, std::size_t>> checkpoints;
  for (std::size_t i = 0; i < trace.size(); ++i) {
    if (trace[i] == "checkpoint.begin") checkpoints.push_back({i, trace.size()});
    if (trace[i] == "checkpoint.done" && !checkpoints.empty()) checkpoints.back().second = i;
  }
  ASSERT_GE(checkpoints.size(), 2u) << "the run wrote fewer than two checkpoints";
  for (const auto& name : kCheckpointPoints)
    EXPECT_NE(std::find(trace.begin() + checkpoints[0].first,
                        trace.begin() + checkpoints[0].second + 1, name),
              trace.begin() + checkpoints[0].second + 1)
        << name << " is not reached in a checkpoint write";

  // 3. A kill at the first hit of each point inside the first and inside the second checkpoint.
  //    A checkpoint is complete once a tmp -> dir rename happened (checkpoint.tmp_renamed);
  //    from then on a kill must leave one that loads.
  struct Kill {
    std::string point;
    long hit;
    bool checkpoint_expected;
  };
  std::vector<Kill> kills;
  for (std::size_t c = 0; c < 2; ++c) {
    std::set<std::string> seen;
    for (std::size_t i = checkpoints[c].first; i <= checkpoints[c].second; ++i) {
      if (!seen.insert(trace[i]).second) continue;
      const long hit = std::count(trace.begin(), trace.begin() + i + 1, trace[i]);
      const bool renamed = std::find(trace.begin(), trace.begin() + i + 1,
                                     "checkpoint.tmp_renamed") != trace.begin() + i + 1;
      kills.push_back({trace[i], hit, renamed});
    }
  }

  ASSERT_GE(kills.size(), 2 * kCheckpointPoints.size());

  for (const Kill& k : kills) {
    const std::string what = k.point + ":" + std::to_string(k.hit);
    SCOPED_TRACE("GIN_FAULT_KILL_AT=" + what);
    const std::string run = fresh_path("kill_" + std::to_string(&k - kills.data()));
    const std::string args = "train " + kTiny + " --run-dir " + run + kKillTestSets;
    const std::string log = run + ".log";
    const int status = gin_status(args, "GIN_FAULT_KILL_AT", what, log);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
        << "not killed at the point (status " << status << "):\n"
        << read_text(log);

    const std::string latest = run + "/checkpoints/latest";
    const std::string dir = fs::exists(latest + "/runner.yaml")       ? latest
                            : fs::exists(latest + ".old/runner.yaml") ? latest + ".old"
                                                                      : "";
    if (k.checkpoint_expected) {
      EXPECT_FALSE(dir.empty()) << "no complete checkpoint left";
    }
    if (!dir.empty()) {
      const auto r = run_gin("eval " + dir + " --episodes 1 --out " + run + "/kill_eval.json");
      EXPECT_EQ(r.code, 0) << dir << ": " << r.output;
    }
    if (dir == latest + ".old") {
      // Only latest.old is left (a kill between the renames): a second kill in the swap of the
      // resumed run's first checkpoint must not lose it.
      const int again =
          gin_status(args + " --resume", "GIN_FAULT_KILL_AT", "checkpoint.old_moved:1", log);
      ASSERT_TRUE(WIFSIGNALED(again) && WTERMSIG(again) == SIGKILL)
          << "resumed run not killed (status " << again << "):\n"
          << read_text(log);
      EXPECT_TRUE(fs::exists(latest + "/runner.yaml") || fs::exists(latest + ".old/runner.yaml"))
          << "the second kill left no complete checkpoint";
    }
    const auto resumed = run_gin(args + " --resume");
    EXPECT_EQ(resumed.code, 0) << resumed.output;
    EXPECT_EQ(checkpoint_step(latest), kKillTestSteps);
    EXPECT_FALSE(fs::exists(latest + ".old")) << "latest.old left after a finished run";
    EXPECT_FALSE(fs::exists(latest + ".tmp")) << "latest.tmp left after a finished run";
    fs::remove_all(run);
    fs::remove(log);
  }
  fs::remove_all(traced);
  fs::remove(trace_file);
  fs::remove(traced_log);
}

TEST(ReliabilitySumo, SweepWithACrashingSeedFinishesTheOthersAndTableReportsIt) {
  const std::string out = fresh_path("sweepcrash");
  const std::string cmd = std::string("GIN_FAULT_SEED=2 GIN_FAULT_LOSS_STEP=50 ") + GIN_EXECUTABLE +
                          " sweep " + kTiny + " --seeds 1,2 --jobs 2 --out-dir " + out +
                          " --set train.total_steps=120 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string text;
  char buf[1024];
  while (fgets(buf, sizeof buf, pipe)) text += buf;
  EXPECT_EQ(WEXITSTATUS(pclose(pipe)), 2) << text;
  EXPECT_NE(text.find("seeds failed: 2"), std::string::npos) << text;
  EXPECT_TRUE(fs::exists(out + "/seed_1/eval.json"));
  const auto table = run_gin("table " + out + "/seed_1 " + out + "/seed_2");
  EXPECT_EQ(table.code, 0) << table.output;
  EXPECT_NE(table.output.find("| GIN-tiny | 1 |"), std::string::npos) << table.output;
  EXPECT_NE(table.output.find("seed_2 (GIN-tiny, seed 2)"), std::string::npos) << table.output;
}

// ---------------------------------------------------------------- determinism

/// Tensors (parameters, optimiser state, generator states) of two runs' latest checkpoints that
/// are not bit-equal; -1 when the structures differ.
int differing_tensors(const std::string& run_a, const std::string& run_b) {
  auto a = torch::jit::load(run_a + "/checkpoints/latest/agent.pt");
  auto b = torch::jit::load(run_b + "/checkpoints/latest/agent.pt");
  std::map<std::string, torch::Tensor> ta, tb;
  for (const auto& p : a.named_parameters(true)) ta[p.name] = p.value;
  for (const auto& p : a.named_buffers(true)) ta["buffer:" + p.name] = p.value;
  for (const auto& p : b.named_parameters(true)) tb[p.name] = p.value;
  for (const auto& p : b.named_buffers(true)) tb["buffer:" + p.name] = p.value;
  if (ta.size() != tb.size() || ta.empty()) return -1;
  int differing = 0;
  for (const auto& [name, t] : ta) {
    const auto it = tb.find(name);
    if (it == tb.end()) return -1;
    differing += !(t.sizes() == it->second.sizes() && t.dtype() == it->second.dtype() &&
                   torch::equal(t, it->second));
  }
  return differing;
}

TEST(DeterminismSumo, SameSeedSingleThreadIsBitIdenticalDifferentSeedDiffers) {
  const std::string a = fresh_path("det_a"), b = fresh_path("det_b"), c = fresh_path("det_c");
  const std::string common =
      " --set train.total_steps=2000 --set train.threads=1 "
      "--set eval.every_steps=1000 --set train.checkpoint_every=1000";
  ASSERT_EQ(run_gin("train " + kTiny + " --run-dir " + a + common).code, 0);
  ASSERT_EQ(run_gin("train " + kTiny + " --run-dir " + b + common).code, 0);
  ASSERT_EQ(run_gin("train " + kTiny + " --run-dir " + c + common + " --set seed=4").code, 0);
  EXPECT_EQ(read_text(a + "/train.csv"), read_text(b + "/train.csv"));
  EXPECT_EQ(read_text(a + "/eval.csv"), read_text(b + "/eval.csv"));
  EXPECT_EQ(differing_tensors(a, b), 0) << "parameters differ between identical runs";
  EXPECT_NE(read_text(a + "/train.csv"), read_text(c + "/train.csv"));
  EXPECT_GT(differing_tensors(a, c), 0);
}

/// The episode column of a train.csv, in row order.
std::vector<long> episode_column(const std::string& csv) {
  std::vector<long> out;
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);  // header
  while (std::getline(lines, line)) out.push_back(std::stol(line.substr(0, line.find(','))));
  return out;
}

int occurrences(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

// train.envs 2: two simulators stepped together, their observations acted on as one batch. A
// fixed (seed, envs) run is bit-identical from run to run; killed after a checkpoint (by the
// fault seam, so at the same place every time) and resumed, it finishes, and two resumes of
// the same checkpoint are identical too.
TEST(DeterminismSumo, TwoEnvironmentsAreBitIdenticalRunToRunAndResume) {
  const std::string a = fresh_path("det2_a"), b = fresh_path("det2_b");
  const std::string common =
      " --set train.envs=2 --set train.total_steps=400 "
      "--set train.threads=1 --set eval.every_steps=200";
  ASSERT_EQ(run_gin("train " + kTiny + " --run-dir " + a + common).code, 0);
  ASSERT_EQ(run_gin("train " + kTiny + " --run-dir " + b + common).code, 0);
  const std::string csv = read_text(a + "/train.csv");
  EXPECT_EQ(csv, read_text(b + "/train.csv"));
  EXPECT_EQ(read_text(a + "/eval.csv"), read_text(b + "/eval.csv"));
  EXPECT_EQ(differing_tensors(a, b), 0) << "parameters differ between identical runs";
  EXPECT_EQ(checkpoint_step(a + "/checkpoints/latest"), 400);
  // Two training simulators (and the evaluation's own two) ran; every episode is listed once.
  EXPECT_GE(occurrences(read_text(a + "/sumo.log"), "[gin] simulator process "), 4);
  const std::vector<long> episodes = episode_column(csv);
  ASSERT_GE(episodes.size(), 4u) << csv;
  EXPECT_EQ(std::set<long>(episodes.begin(), episodes.end()).size(), episodes.size()) << csv;
  EXPECT_EQ(
      read_text(a + "/checkpoints/latest/runner.yaml").find("env_episodes: [") != std::string::npos,
      true);

  const std::string killed = fresh_path("det2_killed"), copy = fresh_path("det2_copy");
  const auto died = run_gin("train " + kTiny + " --run-dir " + killed + common,
                            "GIN_FAULT_KILL_AT=checkpoint.done:2");
  ASSERT_EQ(died.code, 128 + SIGKILL) << died.output;
  const long at = checkpoint_step(killed + "/checkpoints/latest");
  ASSERT_GT(at, 0);
  ASSERT_LT(at, 400);
  fs::copy(killed, copy, fs::copy_options::recursive);
  const auto r1 = run_gin("train " + kTiny + " --run-dir " + killed + common + " --resume");
  const auto r2 = run_gin("train " + kTiny + " --run-dir " + copy + common + " --resume");
  ASSERT_EQ(r1.code, 0) << r1.output;
  ASSERT_EQ(r2.code, 0) << r2.output;
  EXPECT_EQ(checkpoint_step(killed + "/checkpoints/latest"), 400);
  const std::string resumed = read_text(killed + "/train.csv");
  EXPECT_EQ(resumed, read_text(copy + "/train.csv"));
  EXPECT_EQ(read_text(killed + "/eval.csv"), read_text(copy + "/eval.csv"));
  EXPECT_EQ(differing_tensors(killed, copy), 0);
  const std::vector<long> after = episode_column(resumed);
  EXPECT_EQ(std::set<long>(after.begin(), after.end()).size(), after.size()) << resumed;
  for (const auto& dir : {a, b, killed, copy}) fs::remove_all(dir);
}

}  // namespace
