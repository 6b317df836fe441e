// `gin sweep CONFIG --seeds 1,2,3 [--jobs J] [--set k=v]... [--out-dir DIR] [--resume]
//            [--restarts N] [--slurm [--partition P] [--time T] [--cpus-per-task N]]`,
// `gin sweep --task I --out-dir DIR` (one run; what a Slurm array task runs) and
// `gin sweep --status DIR`. One `gin train` process per run (libsumo allows one simulation per
// process); the sweep directory is experiments/sweep_directory.h, the user's guide
// docs/SCALING.md.
#include <spdlog/spdlog.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>

#include "experiments/child_process.h"
#include "experiments/cli.h"
#include "experiments/commands/commands.h"
#include "experiments/sweep_directory.h"
#include "gin/config.h"
#include "gin/error.h"
#include "gin/io/atomic_file.h"

namespace gin::experiments {
namespace {

namespace fs = std::filesystem;

struct SweepArgs {
  ConfigArgs config;
  std::string seeds;
  int jobs = 1;
  bool jobs_given = false;
  std::string out_dir;
  bool resume = false;
  int restarts = 0;
  bool slurm = false;
  SlurmOptions slurm_options;
  long long task = -1;
  std::string status;
};

std::string join(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : separator) + item;
  return out;
}

std::string seed_of(const SweepDirectory& sweep, std::size_t index) {
  return std::to_string(sweep.manifest().seeds[index]);
}

/// Checks the configuration once (a bad one fails here, not once per run) and writes the sweep
/// directory.
SweepDirectory make_sweep(const SweepArgs& a, Config* config_out) {
  const Config config = load_config(a.config.path, a.config.overrides);
  SweepManifest manifest;
  manifest.seeds = parse_seed_list(a.seeds);
  manifest.restarts = a.restarts;
  manifest.source = a.config.path;
  manifest.overrides = a.config.overrides;
  const std::string out = a.out_dir.empty() ? "runs/sweep-" + config.method_label() + "-" +
                                                  fs::path(a.config.path).stem().string()
                                            : a.out_dir;
  *config_out = config;
  return SweepDirectory::create(out, config, manifest);
}

/// Runs the tasks `indices` of the sweep here, `jobs` processes at a time; with `resume`,
/// finished runs are skipped and started ones resumed. Throws when a run failed.
void run_tasks(const SweepDirectory& sweep, const std::vector<std::size_t>& indices, int jobs,
               bool resume) {
  std::map<pid_t, std::size_t> running;
  std::vector<std::string> failed;
  std::size_t next = 0, done = 0;
  auto wait_one = [&]() {
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid <= 0) return;
    const auto it = running.find(pid);
    if (it == running.end()) return;
    const std::size_t index = it->second;
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    if (code == 0) {
      ++done;
      spdlog::info("sweep: seed {} finished", seed_of(sweep, index));
    } else {
      failed.push_back(seed_of(sweep, index) + " (exit " + std::to_string(code) + ")");
      spdlog::error("sweep: seed {} failed with exit code {} (see {})", seed_of(sweep, index), code,
                    sweep.child_log(index));
    }
    running.erase(it);
  };
  while (next < indices.size() || !running.empty()) {
    while (next < indices.size() && static_cast<int>(running.size()) < jobs) {
      const std::size_t index = indices[next++];
      if (resume && sweep.progress(index).state == RunState::kFinished) {
        ++done;
        spdlog::info("sweep: seed {} already finished in {}", seed_of(sweep, index),
                     sweep.run_dir(index));
        continue;
      }
      ChildOptions child;
      child.log_path = sweep.child_log(index);
      const pid_t pid = spawn_self(sweep.train_argv(index, resume), child);
      running[pid] = index;
      spdlog::info("sweep: seed {} started (pid {}) -> {}", seed_of(sweep, index), pid,
                   sweep.run_dir(index));
    }
    if (!running.empty()) wait_one();
  }
  spdlog::info("sweep: {} of {} seeds finished; runs in {}", done, indices.size(), sweep.root());
  if (!failed.empty())
    throw Error("sweep: seeds failed: " + join(failed, ", ") + "; logs in " + sweep.root());
}

/// Here, or this rank's share of the runs under mpirun / srun.
void run_sweep_here(const SweepArgs& a) {
  if (a.jobs < 1) throw UsageError("--jobs must be at least 1");
  Config config;
  const SweepRank rank = sweep_rank_from_environment();
  const SweepDirectory sweep = make_sweep(a, &config);
  std::vector<std::size_t> indices = share_of_tasks(sweep.size(), rank.rank, rank.size);
  if (!rank.source.empty()) {
    std::vector<std::string> seeds;
    for (const auto i : indices) seeds.push_back(seed_of(sweep, i));
    spdlog::info("sweep: rank {} of {} ({}): seeds {}", rank.rank, rank.size, rank.source,
                 seeds.empty() ? "none" : join(seeds, ","));
  }
  run_tasks(sweep, indices, a.jobs, a.resume);
}

/// `gin sweep --task I --out-dir DIR`: trains task I's seed, resuming its run when it has
/// started. A run that is already finished ends at once; one that stops before its last step
/// (a stop signal: the time limit, a preemption) is an error, so that the task shows as failed.
void run_one_task(const SweepArgs& a) {
  if (a.out_dir.empty()) throw UsageError("--task needs --out-dir, the sweep directory");
  const SweepDirectory sweep = SweepDirectory::open(a.out_dir);
  const auto index = static_cast<std::size_t>(a.task);
  const std::string run = sweep.run_dir(index);
  const RunProgress before = sweep.progress(index);
  if (before.state == RunState::kFinished) {
    spdlog::info("sweep: task {} (seed {}): already finished in {}", index, seed_of(sweep, index),
                 run);
    return;
  }
  spdlog::info("sweep: task {} (seed {}) -> {}{}", index, seed_of(sweep, index), run,
               before.state == RunState::kStarted
                   ? " (resuming from step " + std::to_string(before.step) + ")"
                   : "");
  bool stopped = false;
  const ChildExit end = run_child(sweep.train_argv(index, true), ChildOptions{}, &stopped);
  if (end.status() != 0)
    throw Error("sweep: task " + std::to_string(index) + " (seed " + seed_of(sweep, index) +
                "): gin train ended with " + end.describe() + "; run the task again to resume");
  const RunProgress after = sweep.progress(index);
  if (after.state != RunState::kFinished)
    throw Error("sweep: task " + std::to_string(index) + " (seed " + seed_of(sweep, index) +
                "): stopped at step " + std::to_string(after.step) + " of " +
                std::to_string(sweep.total_steps()) + (stopped ? " (stop signal)" : "") +
                "; run the task again to resume from its checkpoint");
  spdlog::info("sweep: task {} (seed {}) finished", index, seed_of(sweep, index));
}

std::string absolute(const std::string& path) {
  return fs::absolute(path).lexically_normal().string();
}

/// `--slurm`: writes DIR/sweep.sbatch and submits the tasks whose runs have not finished.
void submit_to_slurm(const SweepArgs& a) {
  SlurmOptions options = a.slurm_options;
  if (!options.partition.empty()) check_slurm_partition(options.partition);
  if (!options.time.empty()) {
    // A short limit gets its stop signal at three quarters of it.
    const long limit = parse_slurm_time(options.time);
    if (limit > 0)
      options.stop_before_limit_s = static_cast<int>(
          std::clamp(limit / 4, 1L, static_cast<long>(options.stop_before_limit_s)));
  }
  const std::string sbatch = find_on_path("sbatch");
  if (sbatch.empty())
    throw Error(
        "--slurm: sbatch not found on PATH (run gin sweep --slurm where Slurm's commands are; "
        "on Debian they are in slurm-client)");
  Config config;
  const SweepDirectory sweep = make_sweep(a, &config);
  const int cpus =
      options.cpus_per_task > 0 ? options.cpus_per_task : config.train.threads + config.train.envs;
  char self[4096];
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) throw Error("--slurm: cannot find this executable (/proc/self/exe)");
  const std::string gin(self, static_cast<std::size_t>(n));
  io::write_file_atomic(sweep.batch_script_path(), slurm_batch_script(sweep, options, cpus, gin));

  std::vector<std::string> todo;
  for (std::size_t i = 0; i < sweep.size(); ++i)
    if (sweep.progress(i).state != RunState::kFinished) todo.push_back(std::to_string(i));
  if (todo.empty()) {
    std::cout << "every run of " << sweep.root() << " has finished; nothing submitted\n";
    return;
  }
  std::string array = "--array=" + join(todo, ",");
  if (a.jobs_given) array += "%" + std::to_string(a.jobs);
  const ProgramOutput r =
      run_program({sbatch, "--parsable", array, absolute(sweep.batch_script_path())});
  if (r.exit.status() != 0) {
    std::string why = r.err.empty() ? r.out : r.err;
    while (!why.empty() && why.back() == '\n') why.pop_back();
    for (auto& c : why)
      if (c == '\n') c = ' ';
    throw Error("sbatch failed (" + r.exit.describe() + "): " + why);
  }
  const std::string job = parse_sbatch_job_id(r.out);
  std::ofstream(sweep.slurm_jobs_path(), std::ios::app) << job << "\n";
  std::cout << "submitted job " << job << ": " << todo.size() << " of " << sweep.size()
            << " tasks (" << array << ") of " << sweep.batch_script_path() << "\n"
            << "follow it with: gin sweep --status " << sweep.root() << "\n";
}

const char* state_name(RunState s) {
  switch (s) {
    case RunState::kNotStarted:
      return "not started";
    case RunState::kStarted:
      return "started";
    case RunState::kFinished:
      return "finished";
  }
  return "?";
}

/// `gin sweep --status DIR`: each run's state from its run directory.
void print_status(const std::string& dir) {
  const SweepDirectory sweep = SweepDirectory::open(dir);
  std::cout << "sweep " << sweep.root() << ": " << sweep.size() << " runs of " << sweep.method()
            << ", " << sweep.total_steps() << " steps each\n";
  std::printf("%-5s %-20s %-12s %s\n", "task", "seed", "state", "step");
  std::vector<std::string> unfinished;
  for (std::size_t i = 0; i < sweep.size(); ++i) {
    const RunProgress p = sweep.progress(i);
    std::printf("%-5zu %-20s %-12s %ld/%ld\n", i, seed_of(sweep, i).c_str(), state_name(p.state),
                p.step, sweep.total_steps());
    if (p.state != RunState::kFinished) unfinished.push_back(std::to_string(i));
  }
  std::cout << std::flush;
  if (fs::exists(sweep.slurm_jobs_path())) {
    std::ifstream jobs(sweep.slurm_jobs_path());
    std::vector<std::string> ids;
    for (std::string line; std::getline(jobs, line);)
      if (!line.empty()) ids.push_back(line);
    std::cout << "Slurm jobs: " << join(ids, ", ") << " (squeue -j " << join(ids, ",") << ")\n";
  }
  std::cout << sweep.size() - unfinished.size() << " of " << sweep.size() << " finished";
  if (!unfinished.empty() && fs::exists(sweep.batch_script_path()))
    std::cout << "; to run the others (they resume from their checkpoints): sbatch --array="
              << join(unfinished, ",") << " " << sweep.batch_script_path();
  std::cout << "\nresults: gin table " << sweep.root() << "\n";
}

void run_sweep(const SweepArgs& a) {
  const bool sweeping = !a.config.path.empty();
  const int modes = (!a.status.empty()) + (a.task >= 0) + sweeping;
  if (modes != 1)
    throw UsageError(
        "gin sweep: give CONFIG --seeds ... (a new sweep), or --task I --out-dir DIR (one run "
        "of a sweep), or --status DIR");
  if (sweeping && a.seeds.empty()) throw UsageError("gin sweep CONFIG: --seeds is required");
  if (!sweeping && (!a.seeds.empty() || a.slurm || !a.config.overrides.empty()))
    throw UsageError("--seeds, --set and --slurm belong to gin sweep CONFIG");
  if (!a.slurm && (!a.slurm_options.partition.empty() || !a.slurm_options.time.empty() ||
                   a.slurm_options.cpus_per_task > 0))
    throw UsageError("--partition, --time and --cpus-per-task need --slurm");
  if (!a.status.empty())
    print_status(a.status);
  else if (a.task >= 0)
    run_one_task(a);
  else if (a.slurm)
    submit_to_slurm(a);
  else
    run_sweep_here(a);
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  auto* cmd = app.add_subcommand(
      "sweep",
      "one training run per seed: J processes at a time here, a share per rank under mpirun or "
      "srun, or a Slurm job array (--slurm); docs/SCALING.md");
  cmd->add_option("CONFIG", args->config.path, "experiment YAML file (see experiments/configs/)");
  cmd->add_option("--set", args->config.overrides, "override a key: --set section.key=value")
      ->allow_extra_args(false);
  cmd->add_option("--seeds", args->seeds, "comma-separated seeds, e.g. 1,2,3,4,5");
  auto* jobs = cmd->add_option("--jobs", args->jobs,
                               "processes at a time (per rank; with --slurm: array tasks at a "
                               "time when given)")
                   ->capture_default_str();
  cmd->add_option("--out-dir", args->out_dir,
                  "the sweep directory, parent of the run directories (default "
                  "runs/sweep-METHOD-CONFIG)");
  cmd->add_flag("--resume", args->resume,
                "continue the runs that have started, skip the finished ones");
  cmd->add_option("--restarts", args->restarts,
                  "per seed: restart a crashed training process from its latest checkpoint, at "
                  "most N times (gin train --restarts)")
      ->check(CLI::Range(0, 1000));
  cmd->add_flag("--slurm", args->slurm,
                "write DIR/sweep.sbatch (a job array, one task per seed) and submit the runs "
                "that have not finished with sbatch");
  cmd->add_option("--partition", args->slurm_options.partition, "with --slurm: the partition");
  cmd->add_option("--time", args->slurm_options.time,
                  "with --slurm: time limit per task (Slurm's format: MINUTES, HH:MM:SS, "
                  "D-HH:MM, ...)");
  cmd->add_option("--cpus-per-task", args->slurm_options.cpus_per_task,
                  "with --slurm: cores per task (default train.threads + train.envs)")
      ->check(CLI::Range(1, 4096));
  cmd->add_option("--task", args->task,
                  "run task I of the sweep in --out-dir (resuming it): what each array task runs")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--status", args->status, "print the state of each run of the sweep in DIR");
  cmd->callback([args, jobs]() {
    setup_logging(LogLevel::info);
    args->jobs_given = jobs->count() > 0;
    run_sweep(*args);
  });
}

}  // namespace gin::experiments
