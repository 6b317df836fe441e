#pragma once
/// The training checkpoint on disk: the agent's files, torch's global generator, the runner's
/// state (runner.yaml) and checksums.txt over all of them, written into DIR.tmp and swapped
/// into place so that a crash at any point leaves DIR or DIR.old complete.
#include <string>
#include <vector>

namespace gin::algos {
class Wcsac;
}

namespace gin::experiments {

/// The runner's own part of a checkpoint (runner.yaml beside the agent's files).
struct RunnerState {
  long step = 0;               ///< env steps done
  long episode = 0;            ///< training episodes finished
  long train_rows = 0;         ///< rows of train.csv covered by this checkpoint
  long eval_rows = 0;          ///< rows of eval.csv covered by this checkpoint
  long next_eval = 0;          ///< env step at or after which the next evaluation runs
  long next_checkpoint = 0;    ///< env step at or after which the next checkpoint is written
  double best_success = -1.0;  ///< best evaluation so far (success rate, then distance)
  double best_distance = -1.0;
  long sim_faults = 0;  ///< episodes cut by SUMO errors
  /// The next episode number to start (its seed index); with one environment = episode.
  long next_episode = 0;
  /// Per training environment (train.envs), the episode it was running; a resumed run starts
  /// these episodes again from their beginning. Empty: one environment, episode `episode`.
  std::vector<long> env_episodes;
};

/// Writes the checkpoint folder `dir` (through dir.tmp and the swap; fault points
/// checkpoint.* of gin/fault.h at every step). Throws CheckpointError naming the folder and
/// the step when it cannot be written; the previous checkpoint is then kept.
void write_checkpoint(const std::string& dir, const algos::Wcsac& agent, const RunnerState& state,
                      bool with_replay);
/// Verifies and loads a checkpoint folder into `agent` (and torch's global generator);
/// returns the runner state. Throws CheckpointError when a file is missing or corrupted or
/// the agent's step count disagrees with the runner's.
RunnerState read_checkpoint(const std::string& dir, algos::Wcsac& agent);

/// Checks every file of a checkpoint against its checksums.txt; throws CheckpointError naming
/// the file when one is missing, truncated or corrupted.
void verify_checkpoint(const std::string& dir);
/// The folder a checkpoint is in after an interrupted swap (latest or latest.old); empty when
/// neither holds one.
std::string resolve_checkpoint_dir(const std::string& dir);
/// Writes the runner state as YAML / reads it back (throws CheckpointError).
std::string runner_state_to_yaml(const RunnerState& s);
RunnerState runner_state_from_yaml(const std::string& text, const std::string& source);

}  // namespace gin::experiments
