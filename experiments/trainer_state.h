#pragma once
/// The training loop's state that trainer.cpp and trainer_records.cpp share: one training
/// environment (Trainer::Slot) and what one Trainer::run keeps between steps (Trainer::Loop).
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "algos/agent.h"
#include "envs/env_types.h"
#include "experiments/trainer.h"

namespace gin::envs {
class RuleDriver;
}

namespace gin::experiments {

/// One training environment: its episode so far and the agent's acting state for it.
struct Trainer::Slot {
  int env = 0;
  long episode = 0;  ///< the episode it runs (or starts next, after an end)
  algos::ActingState acting;
  envs::Observation observation;
  EpisodeSummary summary;
  double aux_cost = 0.0;
  std::unique_ptr<envs::RuleDriver> driver;  ///< train.warmup_policy rule: the warm-up's actor
};

/// What one run() keeps between steps.
struct Trainer::Loop {
  algos::UpdateStats stats;
  /// The latest update with a prediction step (algo.prediction_every > 1 skips it in others).
  double prediction_loss = 0.0, prediction_ade = 0.0;
  EpisodeSummary last_episode;
  double last_success = -1.0;
  std::string last_checkpoint;
  EvaluationResult last_eval;
  long last_eval_step = -1, last_checkpoint_step = -1;
  std::vector<int> to_reset;  ///< environments whose episode ended in this batch
  std::chrono::steady_clock::time_point last_progress = std::chrono::steady_clock::now();
  long last_progress_step = 0;
  double smoothed_rate = -1.0;  ///< steps/s over recent progress windows
};

}  // namespace gin::experiments
