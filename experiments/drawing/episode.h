#pragma once
/// One deterministic episode of a trained policy, recorded step by step for pictures
/// (`gin render` draws it, `gin tsne` collects its social contexts).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "envs/road_network.h"
#include "gin/config.h"
#include "gin/geometry/hazard.h"
#include "gin/scene.h"

namespace gin::algos {
class Wcsac;
}
namespace gin::envs {
class NavigationEnv;
}

namespace gin::drawing {

/// A policy loaded from RUN_OR_CHECKPOINT (a run directory: checkpoints/best, else latest; or
/// a checkpoint folder inside one), with the run's configuration.
struct LoadedPolicy {
  Config config;
  std::string checkpoint;  ///< the folder the agent was loaded from
  std::unique_ptr<algos::Wcsac> agent;
  ~LoadedPolicy();
  LoadedPolicy();
  LoadedPolicy(LoadedPolicy&&) noexcept;
};
/// Throws UsageError / CheckpointError with the path when it is not a loadable run.
LoadedPolicy load_policy(const std::string& run_or_checkpoint);

/// What the agent saw and predicted at one step (GIN agents; empty for SAC and WCSAC).
/// Polylines are in the ego frame of that step (origin at the ego, +x its heading), m.
struct StepPrediction {
  std::vector<std::int64_t> ids;  ///< vehicle per filled graph slot, the ego (0) first
  std::vector<Polyline> history;  ///< observed positions, oldest first, ending at the current one
  std::vector<Polyline> future;   ///< current position then the T_f predicted positions
  std::vector<float> z;           ///< [ids.size() * z_dim] social context per slot, row-major
  int z_dim = 0;
};

/// One frame of the episode: the observation after `index` steps (0 = after reset).
struct RecordedStep {
  int index = 0;
  Frame frame;
  double speed = 0.0;           ///< m/s (F_k's speed)
  double route_progress = 0.0;  ///< m
  double reward = 0.0;          ///< of the step that led to this frame (0 at index 0)
  double cost = 0.0;            ///< environment cost of that step
  double episode_return = 0.0;  ///< sum of rewards up to this frame
  double episode_cost = 0.0;
  std::string reason;  ///< why the episode ended, on its last frame; else ""
  bool has_prediction = false;
  StepPrediction prediction;
  /// Eq. 8 for the agent's view: the ego against each other vehicle of `hazard_ids` (the graph's
  /// vehicles with their predicted paths for GIN; every sensed vehicle, boxes only, otherwise).
  geometry::HazardResult hazard;
  std::vector<std::int64_t> hazard_ids;
};

struct RecordedEpisode {
  std::uint64_t seed = 0;
  std::vector<RecordedStep> steps;
  Polyline route;
  double route_length = 0.0;
  std::vector<envs::LaneShape> lanes;
  bool complete = false;  ///< the episode ended (else the recording stopped at last_frame)
};

/// Runs the policy deterministically on episode `seed` and records frames 0..last_frame (or up
/// to the episode's end; last_frame < 0: the whole episode). The agent also acts on the final
/// observation so that every frame carries its prediction.
RecordedEpisode record_episode(algos::Wcsac& agent, envs::NavigationEnv& env, const Config& config,
                               std::uint64_t seed, int last_frame);

/// The environment seed of the k-th evaluation episode of a run (what `gin eval` runs).
std::uint64_t evaluation_episode_seed(const Config& config, int k);

/// Ego frame of `ego` -> world.
Vec2 ego_to_world(const AgentState& ego, Vec2 p);

}  // namespace gin::drawing
