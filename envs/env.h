#pragma once
/// The navigation environment's API, declared once for its two implementations:
/// NavigationEnv (envs/navigation_env.h: the simulator in a worker process; what the rest of
/// the project uses, and whose header describes the episode, traffic, collisions and
/// coordinates) and InProcessEnv (envs/sumo/in_process_env.h: libsumo in this process, what the
/// worker runs). Both keep the episode's state here, where the accessors read it.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "envs/env_types.h"
#include "envs/road_network.h"
#include "gin/features/path_tracking.h"
#include "gin/options/env.h"

namespace gin::envs {

class Env {
 public:
  virtual ~Env();
  Env(const Env&) = delete;
  Env& operator=(const Env&) = delete;

  /// Starts an episode: fresh SUMO run seeded from derive_seed(derive_seed(root_seed, "env"),
  /// seed), random route, ego at the route start (speed 0), env.npc_count NPCs.
  virtual Observation reset(std::uint64_t seed) = 0;
  /// Starts a staged episode (see ScenarioSpec).
  virtual Observation reset(std::uint64_t seed, const ScenarioSpec& scenario) = 0;
  /// action [acc, steer] in [-1, 1]^2 (clipped; see envs/ego_model.h). Throws gin::Error when
  /// called before reset() or after the episode ended.
  virtual StepResult step(const std::array<double, 2>& action) = 0;

  /// The global path of the current episode (lane centre lines, start to goal).
  const Polyline& route() const { return route_path_.points(); }
  const features::Path& route_path() const { return route_path_; }
  /// The current episode's route edges.
  const std::vector<std::string>& route_edges() const { return route_edges_; }
  /// Every lane's centre line and width (normal and junction internal lanes), for rendering.
  const std::vector<LaneShape>& lane_shapes() const { return lane_shapes_; }
  const RoadNetwork& network() const { return *network_; }
  const EnvOptions& options() const { return options_; }
  const std::string& net_file() const { return net_file_; }
  /// Steps taken in the current episode.
  int episode_step() const { return step_count_; }
  bool episode_done() const { return done_; }
  /// Last observation (after reset() or step()).
  const Observation& last_observation() const { return last_obs_; }
  /// Number of NPCs in the simulation (inserted, not yet arrived) after the last reset/step.
  virtual int live_npc_count() const = 0;
  /// Every NPC in the simulation (not only those within the sensor range), sorted by id.
  virtual std::vector<AgentState> npc_states() const = 0;

  /// Test hook: step number `at_step` (1 = the first step after reset) of the next episodes
  /// fails once as `kind` says. A negative value disarms it.
  void inject_fault(int at_step, FaultKind kind = FaultKind::kSumoError) {
    arm_fault(at_step, kind);
  }

  /// The built-in default map (data/maps/default.net.xml of the source tree).
  static std::string default_net_file();

 protected:
  Env(const EnvOptions& options, std::uint64_t root_seed);
  /// The network file `options` name (env.net_file; empty: the probe map for env.probe, else
  /// the default map). Throws gin::DataError when it cannot be read.
  static std::string readable_net_file(const EnvOptions& options);
  /// inject_fault() of the implementation.
  virtual void arm_fault(int at_step, FaultKind kind) = 0;

  EnvOptions options_;
  std::uint64_t root_seed_;
  std::string net_file_;
  std::unique_ptr<RoadNetwork> network_;
  std::vector<LaneShape> lane_shapes_;
  features::Path route_path_;
  std::vector<std::string> route_edges_;
  Observation last_obs_;
  int step_count_ = 0;
  bool done_ = true;
};

}  // namespace gin::envs
