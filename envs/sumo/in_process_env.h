#pragma once
/// The SUMO navigation environment run in this process on libsumo: what the simulator worker
/// process (envs/worker/gin_env_worker.cpp) runs behind gin::envs::NavigationEnv, whose
/// documentation (envs/navigation_env.h) describes the episode, traffic, collisions and
/// coordinates. Code outside envs/ uses NavigationEnv, never this class.
///
/// libsumo runs one simulation per process: constructing a second InProcessEnv while one is
/// alive throws gin::SimulationError. A SUMO fault that cannot be unwound (an assertion whose
/// frames carry no unwind entries, a segmentation fault) ends the process. Not thread-safe.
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

class InProcessEnv {
 public:
  /// Loads the network (env.net_file, or default_net_file() when empty) and checks options.
  /// Throws gin::SimulationError when another environment is alive in this process,
  /// gin::DataError when the network cannot be loaded.
  explicit InProcessEnv(const EnvOptions& options, std::uint64_t root_seed);
  ~InProcessEnv();
  InProcessEnv(const InProcessEnv&) = delete;
  InProcessEnv& operator=(const InProcessEnv&) = delete;

  /// Starts an episode: fresh SUMO run seeded from derive_seed(derive_seed(root_seed, "env"),
  /// seed), random route, ego at the route start (speed 0), env.npc_count NPCs.
  Observation reset(std::uint64_t seed);
  /// Starts a staged episode (see ScenarioSpec).
  Observation reset(std::uint64_t seed, const ScenarioSpec& scenario);
  /// action [acc, steer] in [-1, 1]^2 (clipped; see envs/ego_model.h). Throws gin::Error when
  /// called before reset() or after the episode ended.
  StepResult step(const std::array<double, 2>& action);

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
  /// Number of NPCs currently in the simulation (inserted, not yet arrived).
  int live_npc_count() const;
  /// Every NPC in the simulation (not only those within the sensor range), sorted by id.
  std::vector<AgentState> npc_states() const;

  /// Test hook: step number `at_step` (1 = the first step after reset) of the next episodes
  /// fails once as `kind` says. A negative value disarms it.
  void inject_fault(int at_step, FaultKind kind = FaultKind::kSumoError);

 private:
  /// derive_seed(derive_seed(root_seed, "env"), seed), and SUMO's --seed from it.
  std::uint64_t episode_seed(std::uint64_t seed) const;
  std::string sumo_seed(std::uint64_t seed) const;
  void index_edges();
  void setup_vehicle_types();
  /// One random start/goal draw; false when it gives no usable route.
  bool try_random_route(LanePath* path, double* length);
  void choose_route(const ScenarioSpec& scenario);
  void insert_ego(const ScenarioSpec& scenario);
  /// Hands the ego's pose to SUMO (moveToXY) as env.ego_placement says.
  void place_ego();
  /// Moves the ego, steps SUMO, updates the traffic; returns the NPC SUMO saw colliding with
  /// the ego (-1: none). SUMO's errors pass.
  std::int64_t advance(const std::array<double, 2>& action, double time);
  /// The vehicle the ego's box overlaps (nearest); nullptr if none. `sumo_only`: SUMO saw a
  /// collision with the ego (`sumo_collision_with` >= 0) where no box overlaps.
  const AgentState* find_collision(const AgentState& ego, std::int64_t sumo_collision_with,
                                   bool* sumo_only) const;
  /// Sets the step's end reason, cost, terminated and truncated.
  void end_reason(StepResult& r, const AgentState* hit) const;
  double reward(const StepResult& r, const std::array<double, 2>& action);
  Observation observe(double time);

  struct Impl;
  std::unique_ptr<Impl> impl_;

  EnvOptions options_;
  std::uint64_t root_seed_;
  std::string net_file_;
  std::unique_ptr<RoadNetwork> network_;
  std::vector<LaneShape> lane_shapes_;
  features::Path route_path_;
  std::vector<std::string> route_edges_;
  Observation last_obs_;
  int step_count_ = 0;
  int npc_collisions_ = 0;  ///< between NPCs in the last step
  bool done_ = true;
};

}  // namespace gin::envs
