#pragma once
/// The training loop that `gin train` and the tests run (evaluation: experiments/evaluation.h,
/// the checkpoint on disk: experiments/checkpoint.h).
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "experiments/checkpoint.h"
#include "experiments/evaluation.h"
#include "experiments/run_dir.h"
#include "gin/config.h"
#include "gin/metrics.h"

// envs::EnvPool and algos::Wcsac: declared by experiments/evaluation.h.

namespace gin::experiments {

/// Training with periodic evaluation and checkpoints into a run directory. See
/// docs/ARCHITECTURE.md (the loop over train.envs environments, the seeds).
class Trainer {
 public:
  /// Fresh run (`resume` false): writes config.yaml into the (new, see RunDirectory::create)
  /// run directory. Resume: loads the latest checkpoint; `config` must resolve to the run's
  /// config.yaml. eval.json holds the final evaluation when training finishes.
  Trainer(const Config& config, const RunDirectory& run_dir, bool resume);
  ~Trainer();

  /// Trains to train.total_steps (or until a stop signal). Returns true when finished.
  bool run();

  const RunDirectory& run_dir() const { return run_; }
  const RunnerState& state() const { return state_; }

 private:
  struct Slot;        // one training environment's episode (trainer_state.h)
  struct Loop;        // what one run() keeps between steps (trainer_state.h)
  struct TestFaults;  // the GIN_FAULT_* settings (gin/fault.h) that apply to this run
  struct Taken;       // one environment's action and step outcome

  void restore(bool resume);
  void start_episodes(const std::vector<int>& envs);
  /// One batch: every environment acts and steps; false when a stop request ended the run.
  bool step_environments(Loop& loop);
  /// train.warmup_policy rule: environment `env`'s warm-up action (rule driver + noise).
  std::array<double, 2> warmup_action(std::size_t env);
  /// Records one environment's step (or its loss); false when a stop request ended the run.
  bool take_step(Loop& loop, Slot& slot, Taken& taken);
  /// train.clone_updates behaviour-cloning updates (at the end of the warm-up).
  void clone();
  void update(Loop& loop);
  /// After an episode's row: the slot's next episode; evaluates and checkpoints when due;
  /// false when stopping.
  bool end_episode(Loop& loop, Slot& slot);
  /// One env step more (and the abort test fault).
  void count_step();
  void write_episode_row(Loop& loop, Slot& slot, EndReason reason);
  void checkpoint(Loop& loop);
  EvaluationResult run_evaluation();
  void log_progress(Loop& loop, bool force);
  void finish(Loop& loop);
  /// The environment seed of training episode e (see the .cpp for restarts).
  std::uint64_t episode_seed(long episode) const;

  Config config_;
  RunDirectory run_;
  RunnerState state_;
  std::unique_ptr<envs::EnvPool> pool_;       ///< the train.envs training environments
  std::unique_ptr<envs::EnvPool> eval_pool_;  ///< evaluation's own, started at the first one
  std::unique_ptr<algos::Wcsac> agent_;
  CsvLog train_log_, eval_log_;
  std::vector<std::unique_ptr<Slot>> slots_;  ///< per training environment
  std::unique_ptr<TestFaults> faults_;
  long restart_count_ = 0;  ///< GIN_RESTART_COUNT (gin train --restarts), 0 in a first attempt
  std::set<long> first_episodes_;  ///< the episodes this process started with
};

}  // namespace gin::experiments
