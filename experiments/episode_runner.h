#pragma once
/// Episodes spread over the environments of a pool (gin rollout, collect, eval --workers K).
///
/// Episode k (0, 1, ...) runs in whichever environment is free when its turn comes; its seed
/// and its policy depend on k only (the callbacks get k), so every episode is the same for any
/// pool size. The environments are served round robin: an environment's reply is received, its
/// next action chosen and sent before the next environment's reply is awaited, so the
/// simulators compute while the learner chooses actions for the others.
#include <array>
#include <cstdint>
#include <functional>
#include <string>

#include "gin/metrics.h"

namespace gin::envs {
class EnvPool;
class NavigationEnv;
struct Observation;
struct StepResult;
}  // namespace gin::envs

namespace gin::experiments {

/// How one episode ended.
struct EpisodeEnd {
  int episode = 0;
  int env = 0;             ///< the environment of the pool that ran it
  EpisodeSummary summary;  ///< reason sim_error when the simulator failed
  std::string error;       ///< the simulator's failure (reset or step that threw), else empty
};

struct EpisodeCallbacks {
  /// The environment seed of episode k.
  std::function<std::uint64_t(int episode)> seed;
  /// The action for `observation` in episode k, which runs in environment `env` (so that
  /// per-environment policy state can be kept); `first` is true for the reset's observation.
  std::function<std::array<double, 2>(int env, int episode, const envs::Observation& observation,
                                      bool first)>
      act;
  /// Optional: after every step of episode k (`before` is the observation acted on).
  std::function<void(int env, int episode, const envs::Observation& before,
                     const std::array<double, 2>& action, const envs::StepResult& result)>
      on_step;
  /// Optional: the moment episode k ends (any order; per-environment data can be moved aside).
  std::function<void(const EpisodeEnd& end)> on_end;
  /// Optional: the ended episodes in episode order (0, 1, 2, ...). Returning false starts no
  /// further episode; episodes still running are abandoned.
  std::function<bool(const EpisodeEnd& end)> in_order;
};

/// Runs episodes 0..episodes-1 (fewer when in_order stops it) over the pool. Returns the
/// environment steps taken (abandoned episodes included).
long run_episodes(envs::EnvPool& pool, int episodes, const EpisodeCallbacks& callbacks);

/// The number of --workers by default: the cores this process may use (at least 1).
int default_workers();

}  // namespace gin::experiments
