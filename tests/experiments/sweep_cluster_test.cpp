// gin sweep beyond one process (docs/SCALING.md): the sweep directory and its Slurm helpers
// (unit), a task that is stopped and run again resumes its run (sumo), and for real on this
// machine (slow): a 2-task Slurm job array on a local slurmctld + slurmd, a task requeued as a
// preemption requeues it, and a 2-run sweep under `mpirun -np 2`.
#include <gtest/gtest.h>

#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "experiments/child_process.h"
#include "experiments/run_dir.h"
#include "experiments/sweep_directory.h"
#include "gin/config.h"
#include "gin/error.h"
#include "gin_process.h"

namespace fs = std::filesystem;
using gin::experiments::RunState;
using gin::experiments::SweepDirectory;
using gin::experiments::SweepManifest;
using gin_test::fresh_path;
using gin_test::kTiny;
using gin_test::read_text;
using gin_test::run_command;
using gin_test::run_gin;

namespace {

/// Short trainings: 120 steps, one evaluation at the end.
const std::string kShort =
    " --set train.total_steps=120 --set eval.every_steps=120 --set train.checkpoint_every=60";

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// ------------------------------------------------------------------ unit

TEST(SweepDirectory, SlurmTimeFormats) {
  using gin::experiments::parse_slurm_time;
  EXPECT_EQ(parse_slurm_time("90"), 90 * 60);
  EXPECT_EQ(parse_slurm_time("90:30"), 90 * 60 + 30);
  EXPECT_EQ(parse_slurm_time("2:00:05"), 2 * 3600 + 5);
  EXPECT_EQ(parse_slurm_time("1-12"), 36 * 3600);
  EXPECT_EQ(parse_slurm_time("1-0:30"), 24 * 3600 + 30 * 60);
  EXPECT_EQ(parse_slurm_time("2-1:02:03"), 2 * 86400 + 3600 + 2 * 60 + 3);
  EXPECT_EQ(parse_slurm_time("INFINITE"), -1);
  for (const char* bad : {"", "abc", "1h", "1:2:3:4", "-5", "1-", "0", "1.5"})
    EXPECT_THROW(parse_slurm_time(bad), gin::UsageError) << bad;
}

TEST(SweepDirectory, PartitionNames) {
  using gin::experiments::check_slurm_partition;
  EXPECT_NO_THROW(check_slurm_partition("debug"));
  EXPECT_NO_THROW(check_slurm_partition("gpu-a100,cpu_long.2"));
  for (const char* bad : {"", "a b", "a;rm", "a,,b", "x\n"})
    EXPECT_THROW(check_slurm_partition(bad), gin::UsageError) << bad;
}

TEST(SweepDirectory, SeedListsAndRankShares) {
  using gin::experiments::parse_seed_list;
  using gin::experiments::share_of_tasks;
  EXPECT_EQ(parse_seed_list("3,1,2"), (std::vector<std::uint64_t>{3, 1, 2}));
  EXPECT_THROW(parse_seed_list("1,1"), gin::UsageError);
  EXPECT_THROW(parse_seed_list("1,-2"), gin::UsageError);
  EXPECT_EQ(share_of_tasks(5, 0, 2), (std::vector<std::size_t>{0, 2, 4}));
  EXPECT_EQ(share_of_tasks(5, 1, 2), (std::vector<std::size_t>{1, 3}));
  EXPECT_EQ(share_of_tasks(2, 2, 3), (std::vector<std::size_t>{}));
  EXPECT_EQ(share_of_tasks(1, 0, 1), (std::vector<std::size_t>{0}));
}

TEST(SweepDirectory, RankFromOpenMpiThenSrunElseAlone) {
  using gin::experiments::sweep_rank_from_environment;
  for (const char* v :
       {"OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE", "SLURM_PROCID", "SLURM_STEP_NUM_TASKS"})
    ::unsetenv(v);
  EXPECT_EQ(sweep_rank_from_environment().size, 1);
  EXPECT_TRUE(sweep_rank_from_environment().source.empty());
  // A batch script alone has SLURM_PROCID but no step: still one process.
  ::setenv("SLURM_PROCID", "0", 1);
  EXPECT_EQ(sweep_rank_from_environment().size, 1);
  ::setenv("SLURM_STEP_NUM_TASKS", "4", 1);
  ::setenv("SLURM_PROCID", "3", 1);
  EXPECT_EQ(sweep_rank_from_environment().rank, 3);
  EXPECT_EQ(sweep_rank_from_environment().size, 4);
  ::setenv("OMPI_COMM_WORLD_RANK", "1", 1);
  ::setenv("OMPI_COMM_WORLD_SIZE", "2", 1);
  const auto mpi = sweep_rank_from_environment();
  EXPECT_EQ(mpi.rank, 1);
  EXPECT_EQ(mpi.size, 2);
  EXPECT_EQ(mpi.source, "OMPI_COMM_WORLD_RANK/OMPI_COMM_WORLD_SIZE");
  ::setenv("OMPI_COMM_WORLD_RANK", "2", 1);
  EXPECT_THROW(sweep_rank_from_environment(), gin::Error);
  ::setenv("OMPI_COMM_WORLD_RANK", "x", 1);
  EXPECT_THROW(sweep_rank_from_environment(), gin::Error);
  for (const char* v :
       {"OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE", "SLURM_PROCID", "SLURM_STEP_NUM_TASKS"})
    ::unsetenv(v);
}

TEST(SweepDirectory, ManifestRoundTripsAndAnotherSweepIsRefused) {
  const std::string dir = fresh_path("sweep_manifest");
  const gin::Config config = gin::load_config(kTiny, {"train.total_steps=100"});
  SweepManifest m;
  m.seeds = {7, 3};
  m.restarts = 2;
  m.source = kTiny;
  m.overrides = {"train.total_steps=100", "log.method=\"a b\""};
  const SweepDirectory made = SweepDirectory::create(dir, config, m);
  const SweepDirectory read = SweepDirectory::open(dir);
  EXPECT_EQ(read.manifest().seeds, m.seeds);
  EXPECT_EQ(read.manifest().restarts, 2);
  EXPECT_EQ(read.manifest().overrides, m.overrides);
  EXPECT_EQ(read.total_steps(), 100);
  EXPECT_EQ(read.method(), "GIN-tiny");
  EXPECT_EQ(read.run_dir(1), dir + "/seed_3");
  EXPECT_THROW(read.run_dir(2), gin::UsageError);
  EXPECT_EQ(read.progress(0).state, RunState::kNotStarted);
  // Task 1 trains seed 3 on the frozen configuration; --resume only once its run has started.
  const std::vector<std::string> fresh{"gin",       "train",         dir + "/sweep_config.yaml",
                                       "--run-dir", dir + "/seed_3", "--set",
                                       "seed=3",    "--restarts",    "2"};
  EXPECT_EQ(read.train_argv(1, true), fresh);
  fs::create_directories(dir + "/seed_3");
  std::ofstream(dir + "/seed_3/config.yaml") << "seed: 3\n";
  EXPECT_EQ(read.progress(1).state, RunState::kStarted);
  EXPECT_EQ(read.progress(1).step, 0);
  EXPECT_EQ(read.train_argv(1, true).at(7), "--resume");
  EXPECT_EQ(read.train_argv(1, false), fresh);
  // The same sweep again is fine; other seeds or another configuration are not.
  EXPECT_NO_THROW(SweepDirectory::create(dir, config, m));
  SweepManifest other = m;
  other.seeds = {7};
  EXPECT_THROW(SweepDirectory::create(dir, config, other), gin::UsageError);
  EXPECT_THROW(SweepDirectory::create(dir, gin::load_config(kTiny), m), gin::UsageError);
  EXPECT_THROW(SweepDirectory::open(dir + "/seed_3"), gin::UsageError);
  fs::remove_all(dir);
}

TEST(SweepDirectory, BatchScriptIsAnArrayOfOneTaskPerSeed) {
  const std::string dir = fresh_path("sweep_script");
  SweepManifest m;
  m.seeds = {1, 2, 3};
  const SweepDirectory sweep = SweepDirectory::create(dir, gin::load_config(kTiny), m);
  gin::experiments::SlurmOptions options;
  options.partition = "debug";
  options.time = "1-00:00:00";
  const std::string script =
      gin::experiments::slurm_batch_script(sweep, options, 3, "/opt/my gin/gin");
  for (const char* line :
       {"#SBATCH --array=0-2\n", "#SBATCH --cpus-per-task=3\n", "#SBATCH --partition=debug\n",
        "#SBATCH --time=1-00:00:00\n", "#SBATCH --requeue\n", "#SBATCH --signal=B:TERM@300\n",
        "exec '/opt/my gin/gin' sweep --task \"$SLURM_ARRAY_TASK_ID\" --out-dir "})
    EXPECT_NE(script.find(line), std::string::npos) << line << "\n" << script;
  EXPECT_EQ(script.rfind("#!/bin/bash\n", 0), 0u);
  EXPECT_EQ(gin::experiments::parse_sbatch_job_id("42\n"), "42");
  EXPECT_EQ(gin::experiments::parse_sbatch_job_id("42;cluster\n"), "42");
  EXPECT_THROW(gin::experiments::parse_sbatch_job_id("Submitted batch job 42"), gin::Error);
  fs::remove_all(dir);
}

TEST(SweepDirectory, ProgramOutputKeepsStdoutAndStderrApart) {
  const auto r = gin::experiments::run_program({"sh", "-c", "echo out; echo err >&2; exit 3"});
  EXPECT_EQ(r.out, "out\n");
  EXPECT_EQ(r.err, "err\n");
  EXPECT_EQ(r.exit.status(), 3);
  EXPECT_THROW(gin::experiments::run_program({"gin-no-such-program"}), gin::Error);
}

TEST(SweepCli, SlurmErrorsAreOneClearLine) {
  const std::string dir = fresh_path("sweep_slurmerr");
  const auto bad_time = run_gin("sweep " + kTiny + " --seeds 1 --slurm --time 1h --out-dir " + dir);
  EXPECT_EQ(bad_time.code, 64) << bad_time.output;
  EXPECT_NE(bad_time.output.find("--time: '1h' is not a Slurm time limit"), std::string::npos)
      << bad_time.output;
  const auto bad_partition =
      run_gin("sweep " + kTiny + " --seeds 1 --slurm --partition 'a b' --out-dir " + dir);
  EXPECT_EQ(bad_partition.code, 64) << bad_partition.output;
  const auto no_slurm = run_gin("sweep " + kTiny + " --seeds 1 --time 10 --out-dir " + dir);
  EXPECT_EQ(no_slurm.code, 64) << no_slurm.output;
  EXPECT_NE(no_slurm.output.find("need --slurm"), std::string::npos) << no_slurm.output;
  // No sbatch on PATH: nothing is written.
  const auto no_sbatch =
      run_gin("sweep " + kTiny + " --seeds 1 --slurm --out-dir " + dir, "PATH=/nonexistent");
  EXPECT_EQ(no_sbatch.code, 2) << no_sbatch.output;
  EXPECT_NE(no_sbatch.output.find("sbatch not found on PATH"), std::string::npos)
      << no_sbatch.output;
  EXPECT_FALSE(fs::exists(dir));
  // sbatch that fails: its stderr is in the message.
  const std::string bin = fresh_path("sweep_fakebin");
  fs::create_directories(bin);
  std::ofstream(bin + "/sbatch") << "#!/bin/sh\necho 'sbatch: error: Batch job submission "
                                    "failed: Invalid account' >&2\nexit 1\n";
  fs::permissions(bin + "/sbatch", fs::perms::owner_all);
  const auto failing =
      run_gin("sweep " + kTiny + " --seeds 1 --slurm --out-dir " + dir, "PATH=" + bin + ":$PATH");
  EXPECT_EQ(failing.code, 2) << failing.output;
  EXPECT_NE(failing.output.find(
                "sbatch failed (exit code 1): sbatch: error: Batch job submission failed: "
                "Invalid account"),
            std::string::npos)
      << failing.output;
  const auto modes = run_gin("sweep --status " + dir + " --task 0");
  EXPECT_EQ(modes.code, 64) << modes.output;
  const auto not_a_sweep = run_gin("sweep --status " + bin);
  EXPECT_EQ(not_a_sweep.code, 64) << not_a_sweep.output;
  EXPECT_NE(not_a_sweep.output.find("not a sweep directory"), std::string::npos);
  fs::remove_all(dir);
  fs::remove_all(bin);
}

// ------------------------------------------------------------------ the per-task entry point

/// The step of the run's latest checkpoint (-1 without one).
long checkpoint_step(const std::string& run) {
  const std::string text = read_text(run + "/checkpoints/latest/runner.yaml");
  const auto pos = text.find("step: ");
  return pos == std::string::npos ? -1 : std::stol(text.substr(pos + 6));
}

TEST(SweepTaskSumo, StoppedTaskFailsThenResumesFromItsCheckpointWhenRunAgain) {
  const std::string dir = fresh_path("sweep_task");
  SweepManifest m;
  m.seeds = {4};
  m.source = kTiny;
  // 240 steps, a checkpoint every 80: the stop comes after the first one.
  SweepDirectory::create(dir, gin::load_config(kTiny, {"eval.every_steps=240"}), m);
  const std::string run = dir + "/seed_4";
  const std::string log = dir + "/task.log";
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string cmd = std::string("exec ") + GIN_EXECUTABLE + " sweep --task 0 --out-dir " +
                            dir + " >" + log + " 2>&1";
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(4);
  while (checkpoint_step(run) < 0 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_GT(checkpoint_step(run), 0) << read_text(log);
  // What Slurm sends before the time limit (--signal=B:TERM): to the task process only, which
  // passes it on to its training.
  ::kill(pid, SIGTERM);
  int status = 0;
  ::waitpid(pid, &status, 0);
  const std::string first = read_text(log);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << first;
  EXPECT_NE(first.find("stopped at step"), std::string::npos) << first;
  EXPECT_NE(first.find("(stop signal); run the task again"), std::string::npos) << first;
  const long stopped_at = checkpoint_step(run);
  ASSERT_LT(stopped_at, 240) << first;

  const auto status_line = run_gin("sweep --status " + dir);
  EXPECT_EQ(status_line.code, 0) << status_line.output;
  EXPECT_NE(status_line.output.find("started      " + std::to_string(stopped_at) + "/240"),
            std::string::npos)
      << status_line.output;
  EXPECT_NE(status_line.output.find("0 of 1 finished"), std::string::npos) << status_line.output;

  const auto again = run_gin("sweep --task 0 --out-dir " + dir);
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_NE(again.output.find("(resuming from step " + std::to_string(stopped_at) + ")"),
            std::string::npos)
      << again.output;
  EXPECT_NE(read_text(run + "/log.txt").find("(resume)"), std::string::npos);
  EXPECT_EQ(checkpoint_step(run), 240);
  EXPECT_TRUE(fs::exists(run + "/eval.json"));
  // Episodes numbered on from the stop, none twice.
  const auto rows = gin::experiments::read_csv(run + "/train.csv");
  for (std::size_t i = 2; i < rows.size(); ++i)
    EXPECT_EQ(std::stol(rows[i][0]), std::stol(rows[i - 1][0]) + 1) << "row " << i;

  const auto third = run_gin("sweep --task 0 --out-dir " + dir);
  EXPECT_EQ(third.code, 0) << third.output;
  EXPECT_NE(third.output.find("already finished"), std::string::npos) << third.output;
  EXPECT_NE(run_gin("sweep --status " + dir).output.find("1 of 1 finished"), std::string::npos);
  fs::remove_all(dir);
}

// ------------------------------------------------------------------ for real: Slurm, mpirun

/// A free TCP port on the loopback (the kernel's choice; released again at once).
int free_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof addr;
  int port = 0;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0 &&
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) == 0)
    port = ntohs(addr.sin_port);
  ::close(fd);
  return port;
}

/// Starts a program in the foreground of its own, output into `log`.
pid_t start_daemon(const std::vector<std::string>& argv, const std::string& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::string cmd = "exec";
    for (const auto& a : argv) cmd += " '" + a + "'";
    cmd += " >'" + log + "' 2>&1";
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

/// A Slurm cluster of one node on this machine: munged, slurmctld and slurmd in the
/// foreground, every file in a temporary directory, on free ports. `why_not` says why it could
/// not start (then the test skips).
class LocalSlurm {
 public:
  LocalSlurm() {
    if (::geteuid() != 0) {
      why_not_ = "not root (slurmd must run jobs as their user)";
      return;
    }
    for (const char* program : {"munged", "mungekey", "slurmctld", "slurmd", "sbatch", "sinfo"})
      if (gin::experiments::find_on_path(program).empty() &&
          !fs::exists(std::string("/usr/sbin/") + program)) {
        why_not_ = std::string(program) + " is not installed (scripts/setup.sh installs Slurm)";
        return;
      }
    dir_ = fresh_path("sweep_slurm");
    for (const char* sub : {"munge", "state", "spool"}) fs::create_directories(dir_ + "/" + sub);
    fs::permissions(dir_ + "/munge", fs::perms::owner_all);
    const std::string key = dir_ + "/munge/munge.key";
    if (run_command("/usr/sbin/mungekey -c -k " + key).code != 0) {
      why_not_ = "mungekey could not create a key";
      return;
    }
    socket_ = dir_ + "/munge/munge.sock";
    pids_.push_back(
        start_daemon({"/usr/sbin/munged", "-F", "-f", "--socket=" + socket_, "--key-file=" + key,
                      "--log-file=" + dir_ + "/munged.log", "--pid-file=" + dir_ + "/munged.pid",
                      "--seed-file=" + dir_ + "/munged.seed"},
                     dir_ + "/munged.out"));
    conf_ = dir_ + "/slurm.conf";
    write_conf();
    pids_.push_back(start_daemon({"/usr/sbin/slurmctld", "-D", "-f", conf_}, dir_ + "/ctld.out"));
    pids_.push_back(
        start_daemon({"/usr/sbin/slurmd", "-D", "-f", conf_, "-N", kNode}, dir_ + "/slurmd.out"));
    // Up when the node reports idle.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < deadline) {
      const auto r = run_command(env() + " sinfo -h -N -o %t");
      if (r.code == 0 && r.output.find("idle") != std::string::npos) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
    why_not_ = "slurmctld + slurmd did not report an idle node within 60 s (logs in " + dir_ + ")";
  }

  ~LocalSlurm() {
    if (!conf_.empty()) run_command(env() + " scancel --user=root");
    for (auto it = pids_.rbegin(); it != pids_.rend(); ++it) {
      ::kill(*it, SIGTERM);
      ::waitpid(*it, nullptr, 0);
    }
    if (why_not_.empty() && !dir_.empty() && !::testing::Test::HasFailure()) fs::remove_all(dir_);
  }

  const std::string& why_not() const { return why_not_; }
  void wait_until_queue_is_empty(std::chrono::seconds at_most) const {
    const auto deadline = std::chrono::steady_clock::now() + at_most;
    while (std::chrono::steady_clock::now() < deadline) {
      const auto queue = run_command(env() + " squeue -h -o %i");
      if (queue.code == 0 && queue.output.empty()) return;
      std::this_thread::sleep_for(std::chrono::seconds(1));
    }
  }
  /// The environment Slurm's commands need to find this cluster.
  std::string env() const { return "SLURM_CONF=" + conf_; }

 private:
  static constexpr const char* kNode = "ginnode";

  void write_conf() const {
    char host[256] = {};
    ::gethostname(host, sizeof host - 1);
    std::ofstream c(conf_);
    c << "ClusterName=gintest\n"
      << "SlurmctldHost=localhost(127.0.0.1)\n"
      << "SlurmctldPort=" << free_port() << "\nSlurmdPort=" << free_port() << "\n"
      << "AuthType=auth/munge\nCredType=cred/munge\nAuthInfo=socket=" << socket_ << "\n"
      << "SlurmUser=root\nSlurmdUser=root\n"
      << "StateSaveLocation=" << dir_ << "/state\nSlurmdSpoolDir=" << dir_ << "/spool\n"
      << "SlurmctldPidFile=" << dir_ << "/slurmctld.pid\nSlurmdPidFile=" << dir_ << "/slurmd.pid\n"
      << "SlurmctldLogFile=" << dir_ << "/slurmctld.log\nSlurmdLogFile=" << dir_ << "/slurmd.log\n"
      << "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\nMpiDefault=none\n"
      << "SelectType=select/cons_tres\nSelectTypeParameters=CR_CPU\n"
      << "JobAcctGatherType=jobacct_gather/none\nAccountingStorageType=accounting_storage/none\n"
      << "ReturnToService=2\nSlurmctldTimeout=30\nSlurmdTimeout=30\nMinJobAge=600\n"
      << "NodeName=" << kNode << " NodeHostname=" << host << " NodeAddr=127.0.0.1 CPUs=2"
      << " State=UNKNOWN\n"
      << "PartitionName=debug Nodes=" << kNode << " Default=YES MaxTime=INFINITE State=UP\n";
  }

  std::string dir_, conf_, socket_, why_not_;
  std::vector<pid_t> pids_;
};

TEST(SweepClusterSlow, SlurmJobArrayOfTwoTinyRunsThenStatusAndTable) {
  LocalSlurm slurm;
  if (!slurm.why_not().empty()) GTEST_SKIP() << "no local Slurm cluster: " << slurm.why_not();
  const std::string dir = fresh_path("sweep_slurmsweep");
  const std::string sweep_args =
      "sweep " + kTiny + " --seeds 1,2 --out-dir " + dir + kShort + " --slurm";
  const auto bad = run_gin(sweep_args + " --partition nosuchpartition", slurm.env());
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_NE(bad.output.find("sbatch failed (exit code 1): sbatch: error: invalid partition"),
            std::string::npos)
      << bad.output;

  const auto submit = run_gin(sweep_args + " --cpus-per-task 1 --time 20", slurm.env());
  ASSERT_EQ(submit.code, 0) << submit.output;
  EXPECT_NE(submit.output.find("2 of 2 tasks (--array=0,1)"), std::string::npos) << submit.output;
  slurm.wait_until_queue_is_empty(std::chrono::minutes(10));
  const std::string status = run_gin("sweep --status " + dir).output;
  EXPECT_NE(status.find("2 of 2 finished"), std::string::npos)
      << status << read_text(dir + "/seed_1.log");
  EXPECT_NE(status.find("Slurm jobs: "), std::string::npos) << status;
  for (const char* seed : {"1", "2"}) {
    const std::string run = dir + "/seed_" + seed;
    EXPECT_TRUE(fs::exists(run + "/eval.json")) << run;
    EXPECT_NE(read_text(run + "/config.yaml").find(std::string("seed: ") + seed),
              std::string::npos);
  }
  // Each task wrote its Slurm output beside the runs.
  std::size_t outputs = 0;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().rfind("slurm-", 0) == 0) {
      ++outputs;
      EXPECT_NE(read_text(e.path()).find("finished"), std::string::npos) << e.path();
    }
  EXPECT_EQ(outputs, 2u);
  const auto table = run_gin("table " + dir);
  EXPECT_EQ(table.code, 0) << table.output;
  EXPECT_NE(table.output.find("| GIN-tiny | 2 |"), std::string::npos) << table.output;
  // Submitting again sends only what has not finished: nothing.
  const auto again = run_gin(sweep_args, slurm.env());
  EXPECT_EQ(again.code, 0) << again.output;
  EXPECT_NE(again.output.find("nothing submitted"), std::string::npos) << again.output;
  if (!HasFailure()) fs::remove_all(dir);
}

TEST(SweepClusterSlow, RequeuedTaskResumesItsRunFromTheCheckpoint) {
  LocalSlurm slurm;
  if (!slurm.why_not().empty()) GTEST_SKIP() << "no local Slurm cluster: " << slurm.why_not();
  const std::string dir = fresh_path("sweep_requeue");
  constexpr long kSteps = 3000;  // long enough to be caught after its first checkpoint
  const auto submit = run_gin("sweep " + kTiny + " --seeds 9 --out-dir " + dir +
                                  " --set train.total_steps=" + std::to_string(kSteps) +
                                  " --set eval.every_steps=" + std::to_string(kSteps) +
                                  " --slurm --cpus-per-task 1",
                              slurm.env());
  ASSERT_EQ(submit.code, 0) << submit.output;
  std::string job = read_text(dir + "/slurm_jobs.txt");
  job = job.substr(0, job.find('\n')) + "_0";
  const std::string run = dir + "/seed_9";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (checkpoint_step(run) <= 0 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_GT(checkpoint_step(run), 0) << "no checkpoint within 5 minutes";
  ASSERT_LT(checkpoint_step(run), kSteps) << "finished before it could be requeued";
  // What a preemption with PreemptMode=REQUEUE does: SIGTERM, then the task is queued again
  // (eligible at once instead of after Slurm's requeue delay).
  const auto requeue = run_command(slurm.env() + " scontrol requeue " + job);
  ASSERT_EQ(requeue.code, 0) << requeue.output;
  for (int i = 0;
       i < 50 &&
       run_command(slurm.env() + " scontrol update jobid=" + job + " StartTime=now").code != 0;
       ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  slurm.wait_until_queue_is_empty(std::chrono::minutes(10));
  std::string out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().rfind("slurm-", 0) == 0) out += read_text(e.path());
  EXPECT_NE(out.find("(stop signal); run the task again"), std::string::npos) << out;
  EXPECT_NE(out.find("(resuming from step "), std::string::npos) << out;
  EXPECT_NE(out.find("sweep: task 0 (seed 9) finished"), std::string::npos) << out;
  EXPECT_EQ(checkpoint_step(run), kSteps);
  EXPECT_TRUE(fs::exists(run + "/eval.json"));
  EXPECT_NE(read_text(run + "/log.txt").find("(resume)"), std::string::npos);
  const auto rows = gin::experiments::read_csv(run + "/train.csv");
  for (std::size_t i = 2; i < rows.size(); ++i)
    EXPECT_EQ(std::stol(rows[i][0]), std::stol(rows[i - 1][0]) + 1) << "row " << i;
  if (!HasFailure()) fs::remove_all(dir);
}

TEST(SweepClusterSlow, MpirunTwoRanksRunOneSeedEach) {
  if (gin::experiments::find_on_path("mpirun").empty())
    GTEST_SKIP() << "mpirun is not installed (scripts/setup.sh installs openmpi-bin)";
  const std::string dir = fresh_path("sweep_mpi");
  const auto r = run_command("mpirun --allow-run-as-root --oversubscribe --tag-output -np 2 " +
                             std::string(GIN_EXECUTABLE) + " sweep " + kTiny +
                             " --seeds 1,2 --out-dir " + dir + kShort);
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string source = "(OMPI_COMM_WORLD_RANK/OMPI_COMM_WORLD_SIZE)";
  EXPECT_NE(r.output.find("[1,0]<stderr>:"), std::string::npos) << r.output;
  EXPECT_EQ(count_of(r.output, "rank 0 of 2 " + source + ": seeds 1\n"), 1u) << r.output;
  EXPECT_EQ(count_of(r.output, "rank 1 of 2 " + source + ": seeds 2\n"), 1u) << r.output;
  // Rank 0 started seed 1, rank 1 seed 2, each once.
  EXPECT_EQ(count_of(r.output, "sweep: seed 1 started"), 1u) << r.output;
  EXPECT_EQ(count_of(r.output, "sweep: seed 2 started"), 1u) << r.output;
  for (const auto& [rank, seed] : {std::pair{"0", "1"}, std::pair{"1", "2"}}) {
    const std::string prefix = std::string("[1,") + rank + "]<stderr>:";
    const auto line = r.output.find("sweep: seed " + std::string(seed) + " started");
    ASSERT_NE(line, std::string::npos);
    const auto begin = r.output.rfind('\n', line);
    EXPECT_EQ(r.output.compare(begin + 1, prefix.size(), prefix), 0)
        << "seed " << seed << " not started by rank " << rank << "\n"
        << r.output;
  }
  EXPECT_EQ(count_of(r.output, "1 of 1 seeds finished"), 2u) << r.output;
  for (const char* seed : {"1", "2"})
    EXPECT_TRUE(fs::exists(dir + "/seed_" + std::string(seed) + "/eval.json")) << seed;
  const auto table = run_gin("table " + dir);
  EXPECT_NE(table.output.find("| GIN-tiny | 2 |"), std::string::npos) << table.output;
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
