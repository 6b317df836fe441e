#pragma once
/// Deterministic evaluation of an agent in SUMO (`gin eval`, the trainer's periodic and final
/// evaluations), and its eval.json.
#include <string>
#include <vector>

#include "gin/config.h"
#include "gin/metrics.h"

namespace gin::envs {
class EnvPool;
}
namespace gin::algos {
class Wcsac;
}

namespace gin::experiments {

/// Result of one evaluation: episodes and (GIN) masked ADE/FDE on them.
struct EvaluationResult {
  /// Every episode, in order; one lost to a simulator failure has reason sim_error.
  std::vector<EpisodeSummary> episodes;
  /// Over the episodes that were not lost to a simulator failure.
  NavigationMetrics metrics;
  int sim_error_episodes = 0;  ///< episodes lost to a simulator failure (not in metrics)
  bool has_prediction = false;
  double ade = 0.0;  ///< m, masked
  double fde = 0.0;  ///< m, masked
};

/// The environment seed of evaluation episode k: derive_seed(derive_seed(seed, "eval"), k).
std::uint64_t eval_episode_seed(std::uint64_t seed, int k);

/// Runs `episodes` deterministic episodes with seeds eval_episode_seed(config.seed, k), spread
/// over the pool's environments. Every evaluation uses the same episode seeds, so evaluations
/// are comparable; each episode is acted on alone (its own acting state, a batch of one), so
/// the results, written in episode order, do not depend on the pool's size. An episode whose
/// simulator fails (SUMO raising, the simulator process lost) is counted in
/// sim_error_episodes and the evaluation goes on with the next one.
EvaluationResult evaluate(algos::Wcsac& agent, envs::EnvPool& pool, const Config& config,
                          int episodes);

/// eval.json text of an evaluation.
std::string evaluation_json(const EvaluationResult& r, long step, const std::string& checkpoint);

}  // namespace gin::experiments
