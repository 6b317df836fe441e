#pragma once
/// `gin rollout CONFIG --policy random|rule --episodes N [--seed S] [--workers K] [--gui]
/// [--set k=v]...`: runs
/// episodes in the SUMO environment without training and prints one line per episode and a
/// summary with the navigation metrics and `steps_per_second=`.
#include <cstdint>
#include <string>
#include <vector>

#include "gin/config.h"
#include "gin/metrics.h"

namespace CLI {
class App;
}

namespace gin::experiments {

/// Registers the `rollout` subcommand.
void add_rollout_command(CLI::App& app);

/// What a rollout measured.
struct RolloutResult {
  std::vector<EpisodeSummary> episodes;
  NavigationMetrics metrics;
  long long env_steps = 0;
  double seconds = 0.0;           ///< wall time of all episodes (resets included)
  double steps_per_second = 0.0;  ///< env_steps / seconds
};

/// How a rollout runs its simulators.
struct RolloutOptions {
  int workers = 1;   ///< simulators at once (envs/env_pool.h); the results do not depend on it
  bool gui = false;  ///< show the simulation in sumo-gui (one worker)
};

/// Runs `episodes` episodes with the "random" or "rule" policy over `options.workers`
/// simulators. Episode k uses env seed derive_seed(derive_seed(seed, "rollout"), k) and, for
/// "random" (uniform in [-1, 1]^2), an action generator seeded from
/// derive_seed(derive_seed(seed, "explore"), k): every episode is the same for any number of
/// workers. `on_episode` (may be empty) sees each summary, in episode order.
RolloutResult run_rollout(const Config& config, const std::string& policy, int episodes,
                          std::uint64_t seed,
                          void (*on_episode)(int index, const EpisodeSummary&) = nullptr,
                          const RolloutOptions& options = {});

}  // namespace gin::experiments
