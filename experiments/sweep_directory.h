#pragma once
/// The sweep directory of `gin sweep` (docs/SCALING.md): what every run of the sweep trains, one
/// run directory per seed, and what hands the runs to several processes: MPI or srun ranks
/// taking their share, or a Slurm job array with one task per run.
///
///   DIR/sweep.yaml          the seeds (task i trains seeds[i]) and the trainings' options
///   DIR/sweep_config.yaml   the resolved configuration (overrides applied) every run trains
///   DIR/seed_S/             the run directory of seed S (docs/ARCHITECTURE.md, "Run directory")
///   DIR/seed_S.log          the output of its `gin train` process
///   DIR/sweep.sbatch        with --slurm: the batch script (an array of one task per seed)
///   DIR/slurm_jobs.txt      with --slurm: the job ids it was submitted as, one a line
#include <cstdint>
#include <string>
#include <vector>

namespace gin {
struct Config;
}

namespace gin::experiments {

/// What the sweep runs (DIR/sweep.yaml).
struct SweepManifest {
  std::vector<std::uint64_t> seeds;    ///< task i trains seeds[i]
  int restarts = 0;                    ///< gin train --restarts of every run
  std::string source;                  ///< the configuration file it was made from
  std::vector<std::string> overrides;  ///< the --set overrides applied to it
};

/// How far one run has come, from its run directory alone.
enum class RunState { kNotStarted, kStarted, kFinished };
struct RunProgress {
  RunState state = RunState::kNotStarted;
  long step = 0;  ///< env steps in its latest checkpoint (0 without one)
};

class SweepDirectory {
 public:
  /// Writes the manifest and the resolved configuration into `root` (creating it). A directory
  /// that already holds a sweep must hold this one (same seeds, same configuration): throws
  /// UsageError naming what differs otherwise.
  static SweepDirectory create(const std::string& root, const Config& config,
                               const SweepManifest& manifest);
  /// Reads the sweep in `root`; throws UsageError when it has no sweep.yaml.
  static SweepDirectory open(const std::string& root);

  const std::string& root() const { return root_; }
  const SweepManifest& manifest() const { return manifest_; }
  std::size_t size() const { return manifest_.seeds.size(); }
  long total_steps() const { return total_steps_; }
  std::string method() const { return method_; }

  std::string manifest_path() const { return root_ + "/sweep.yaml"; }
  std::string config_path() const { return root_ + "/sweep_config.yaml"; }
  std::string batch_script_path() const { return root_ + "/sweep.sbatch"; }
  std::string slurm_jobs_path() const { return root_ + "/slurm_jobs.txt"; }
  /// Run directory and child log of task `index` (throws UsageError when out of range).
  std::string run_dir(std::size_t index) const;
  std::string child_log(std::size_t index) const;

  /// From the run directory: not started (no config.yaml), started (with the step of its
  /// latest checkpoint), or finished (eval.json written and the checkpoint at total_steps).
  RunProgress progress(std::size_t index) const;

  /// `gin train` of task `index` (argv[0] included): the sweep's configuration, the run's seed
  /// and run directory, --resume when `resume` and the run has started, --restarts.
  std::vector<std::string> train_argv(std::size_t index, bool resume) const;

 private:
  std::string root_;
  SweepManifest manifest_;
  long total_steps_ = 0;
  std::string method_;
};

/// "1,2,3" -> seeds; throws UsageError naming the bad item.
std::vector<std::uint64_t> parse_seed_list(const std::string& text);

/// This process's place among the processes that share a sweep.
struct SweepRank {
  int rank = 0;
  int size = 1;
  std::string source;  ///< the variables it was read from; empty when run alone
};

/// From OpenMPI's OMPI_COMM_WORLD_RANK / OMPI_COMM_WORLD_SIZE (mpirun), else Slurm's
/// SLURM_PROCID / SLURM_STEP_NUM_TASKS (srun; a batch script alone has no step); one process
/// otherwise. Throws Error when a variable is not a number or the rank is out of range.
SweepRank sweep_rank_from_environment();

/// The task indices rank `rank` of `size` runs out of `tasks`: every size-th from `rank`.
std::vector<std::size_t> share_of_tasks(std::size_t tasks, int rank, int size);

/// The Slurm options of `gin sweep --slurm`.
struct SlurmOptions {
  std::string partition;  ///< empty: the cluster's default partition
  std::string time;       ///< time limit per task in Slurm's format; empty: the partition's
  int cpus_per_task = 0;  ///< 0: train.threads + train.envs of the configuration
  /// Seconds before the time limit at which Slurm sends SIGTERM, so that the run stops at the
  /// end of its episode and checkpoints.
  int stop_before_limit_s = 300;
};

/// Slurm's time formats: M, M:S, H:M:S, D-H, D-H:M, D-H:M:S, or INFINITE / UNLIMITED (-1).
/// Returns seconds; throws UsageError listing the formats when `text` is none of them.
long parse_slurm_time(const std::string& text);
/// A partition name or a comma-separated list of them (letters, digits, '_', '-', '.');
/// throws UsageError otherwise.
void check_slurm_partition(const std::string& text);

/// The batch script: a job array of one task per seed whose task runs
/// `GIN sweep --task $SLURM_ARRAY_TASK_ID --out-dir DIR`; requeued on preemption, output in
/// DIR/slurm-JOB_TASK.out. `gin` is the absolute path of the executable.
std::string slurm_batch_script(const SweepDirectory& sweep, const SlurmOptions& options,
                               int cpus_per_task, const std::string& gin);

/// The job id in sbatch --parsable's answer ("123" or "123;cluster"); throws Error otherwise.
std::string parse_sbatch_job_id(const std::string& out);

}  // namespace gin::experiments
