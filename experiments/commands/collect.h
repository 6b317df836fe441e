#pragma once
/// `gin collect`: rule-driver demonstrations (frames + outcomes) for the offline prediction
/// baselines; the file format is algos/demonstrations.h, documented in docs/FORMATS.md.
#include <cstdint>
#include <functional>

#include "algos/demonstrations.h"
#include "gin/config.h"

namespace gin::experiments {

/// Runs the rule driver in the SUMO environment of `config`, over `workers` simulators at once
/// (the result does not depend on it). Episode k uses env seed
/// derive_seed(derive_seed(seed, "collect"), k). With successes_wanted > 0 it runs until that
/// many episodes reached the goal, in episode order (throwing gin::DataError after max_episodes
/// tries), and returns every episode up to that one; else it runs `episodes` episodes.
/// `on_episode` (may be empty) sees each, in order. An episode whose simulator failed is kept
/// with reason "sim_error" and the frames up to the failure.
algos::DemonstrationSet collect_demonstrations(
    const Config& config, int episodes, std::uint64_t seed, int successes_wanted, int max_episodes,
    const std::function<void(int, const algos::DemonstrationEpisode&)>& on_episode = {},
    int workers = 1);

}  // namespace gin::experiments
