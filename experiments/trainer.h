#pragma once
/// The training loop and the evaluation that `gin train`, `gin eval` and the tests share.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "experiments/run_dir.h"
#include "gin/config.h"
#include "gin/metrics.h"

namespace gin::envs {
class NavigationEnv;
struct Observation;
}
namespace gin::algos {
class Agent;
}

namespace gin::experiments {

/// The runner's own part of a checkpoint (runner.yaml beside the agent's files).
struct RunnerState {
  long step = 0;               ///< env steps done
  long episode = 0;            ///< training episodes finished (next episode's seed index)
  long train_rows = 0;         ///< rows of train.csv covered by this checkpoint
  long eval_rows = 0;          ///< rows of eval.csv covered by this checkpoint
  long next_eval = 0;          ///< env step at or after which the next evaluation runs
  long next_checkpoint = 0;    ///< env step at or after which the next checkpoint is written
  double best_success = -1.0;  ///< best evaluation so far (success rate, then distance)
  double best_distance = -1.0;
  long sim_faults = 0;         ///< episodes cut by SUMO errors
};

/// Result of one evaluation: episodes and (GIN) masked ADE/FDE on them.
struct EvaluationResult {
  /// Every episode, in order; one lost to a simulator failure has reason "sim_error".
  std::vector<EpisodeSummary> episodes;
  /// Over the episodes that were not lost to a simulator failure.
  NavigationMetrics metrics;
  int sim_error_episodes = 0;  ///< episodes lost to a simulator failure (not in metrics)
  bool has_prediction = false;
  double ade = 0.0;  ///< m, masked
  double fde = 0.0;  ///< m, masked
};

/// Runs `episodes` deterministic episodes with seeds derived from (config.seed, "eval", k).
/// Every evaluation uses the same episode seeds, so evaluations are comparable. An episode whose
/// simulator fails (SUMO raising, the simulator process lost) is counted in sim_error_episodes
/// and the evaluation goes on with the next one.
EvaluationResult evaluate(algos::Agent& agent, envs::NavigationEnv& env, const Config& config,
                          int episodes);

/// Training with periodic evaluation and checkpoints into a run directory. See DESIGN.md.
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
  void save_checkpoint(const std::string& dir, bool with_replay);
  void write_checkpoint_files(const std::string& tmp, bool with_replay);
  void load_checkpoint(const std::string& dir);
  EvaluationResult run_evaluation();

  Config config_;
  RunDirectory run_;
  RunnerState state_;
  std::unique_ptr<envs::NavigationEnv> env_;
  std::unique_ptr<algos::Agent> agent_;
  CsvLog train_log_, eval_log_;
  std::unique_ptr<envs::Observation> first_observation_;  ///< reset done by the constructor
  long nan_reward_step_ = -1;  ///< test hook (GIN_FAULT_LOSS_STEP)
  long abort_step_ = -1;       ///< test hook (GIN_FAULT_ABORT_STEP)
  long restart_count_ = 0;     ///< GIN_RESTART_COUNT (gin train --restarts), 0 in a first attempt
  long first_episode_ = 0;     ///< the episode this process started with
  /// The environment seed of a training episode (see the .cpp for restarts).
  std::uint64_t episode_seed(long episode) const;
};

/// Checks every file of a checkpoint against its checksums.txt; throws CheckpointError naming
/// the file when one is missing, truncated or corrupted.
void verify_checkpoint(const std::string& dir);
/// The folder a checkpoint is in after an interrupted swap (latest or latest.old).
std::string resolve_checkpoint_dir(const std::string& dir);
/// Writes the runner state as YAML / reads it back (throws CheckpointError).
std::string runner_state_to_yaml(const RunnerState& s);
RunnerState runner_state_from_yaml(const std::string& text, const std::string& source);
/// eval.json text of an evaluation.
std::string evaluation_json(const EvaluationResult& r, long step, const std::string& checkpoint);

}  // namespace gin::experiments
