#pragma once
/// The SUMO navigation environment (Safety-Gymnasium style API).
///
/// One episode: a route of env.route_length_min..max metres between a random start and goal on
/// the network (SUMO's router, A*), the global path along the lane centre lines (junction
/// internal lanes included), an ego driven by a kinematic bicycle model and placed in SUMO with
/// moveToXY(keepRoute=2) every step, and NPCs driven by SUMO's models around it that react to
/// the ego. Every reset reloads SUMO with a seed derived from the root seed and the episode
/// seed, so the same (root_seed, seed) gives a bit-identical episode.
///
/// Traffic: env.npc_count NPCs (SUMO's Krauss car-following and LC2013 lane changing, lane
/// changes over 2 s, speed factor deviation env.speed_factor_dev) are placed on lanes within
/// env.npc_route_distance of the route, at least env.npc_start_clearance from the ego at reset.
/// A share env.ignore_rules_probability ignores right of way and red lights (SUMO speed mode 7).
/// Every step the environment removes and replaces NPCs that are farther than env.npc_radius
/// from the ego, that SUMO could not insert within 3 s, that collided with another NPC, that
/// SUMO teleports (blocked 10 s), or that moved less than 1 m in 10 s (gridlock); replacements
/// enter at least env.npc_min_spawn_distance from the ego. NPCs that reach their destination
/// are replaced too. Ids are never reused within an episode.
///
/// Collisions: the project's oriented-box test (gin/geometry/box.h) of the ego against every
/// NPC decides; SUMO's collision list (action "warn") is only a backstop. Cost =
/// clip(env.collision_cost_per_speed * |v_ego - v_npc|, env.collision_cost_min, ..._max).
///
/// Coordinates: world frame in metres, yaw counter-clockwise from +x (SUMO's compass angles are
/// converted here), vehicle positions are box centres (SUMO's are front bumpers).
///
/// libsumo runs one simulation per process: constructing a second NavigationEnv while one is
/// alive throws gin::SimulationError. Not thread-safe.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "envs/road_network.h"
#include "gin/features/path_tracking.h"
#include "gin/metrics.h"
#include "gin/options/env.h"
#include "gin/scene.h"

namespace gin::envs {

/// What the agent sees after reset() and every step().
struct Observation {
  Frame frame;  ///< ego (id 0) and every vehicle within env.sensor_range (centre distance)
  /// F_k (gin/features/path_tracking.h): speed m/s, e_lat m (> 0 left of the path), e_yaw rad,
  /// e_lat_ahead m, e_yaw_ahead rad at the point env.look_ahead metres further along the path.
  std::array<double, 5> path_features{};
  double route_progress = 0.0;  ///< m along the route of the ego's projection
};

/// Why and how the step ended. Reasons: "" (running), "goal", "collision", "off_lane",
/// "off_region" (terminations), "time_limit", "sim_error" (truncations).
struct StepInfo {
  std::string reason;
  double route_progress = 0.0;  ///< m along the route
  double route_length = 0.0;    ///< m
  int step = 0;                 ///< steps taken in this episode (this one included)
  double time = 0.0;            ///< s since reset
  double collision_speed = 0.0;       ///< m/s relative speed at impact ("collision")
  std::int64_t collision_with = -1;   ///< the other vehicle's id ("collision")
  bool collision_from_sumo = false;   ///< found only by SUMO's collision list (backstop)
  std::string error;                  ///< SUMO's message ("sim_error")

  bool success() const { return reason == "goal"; }
};

struct StepResult {
  Observation observation;
  double reward = 0.0;
  double cost = 0.0;        ///< collision cost in [collision_cost_min, collision_cost_max], else 0
  bool terminated = false;  ///< goal, collision, off_lane, off_region
  bool truncated = false;   ///< time_limit, sim_error (bootstrap through these)
  StepInfo info;
};

/// Adds one step to an episode's summary: reward, cost (plus extra_cost, e.g. GIN's auxiliary
/// cost), one step and the route progress; when the step ended the episode also its reason,
/// success and collision. Returns true when the episode ended.
bool add_step(EpisodeSummary& summary, const StepResult& r, double extra_cost = 0.0);

/// A hand-placed NPC of a staged scenario.
struct NpcSpec {
  std::string lane;          ///< SUMO lane id, e.g. "A0A1_0"
  double pos = 0.0;          ///< m along the lane (front bumper)
  double speed = 0.0;        ///< m/s at insertion
  bool lane_changes = true;  ///< false: SUMO's lane changing off for this NPC
  bool hold = false;         ///< true: kept standing still (speed 0) for the whole episode
  std::vector<std::string> route;  ///< edges to drive; empty: the lane's edge only
};

/// A staged episode (tests, demonstrations): fixed route and ego start, chosen NPCs.
struct ScenarioSpec {
  std::vector<std::string> route_edges;  ///< connected edges from start to goal
  int start_lane = 0;        ///< preferred SUMO lane index on the first edge
  double start_pos = 0.0;    ///< m along the first edge
  double route_length = 0.0; ///< m; 0 = up to the end of the last edge
  double ego_speed = 0.0;    ///< m/s at reset
  double ego_lateral_offset = 0.0;  ///< m to the left of the path at reset
  double ego_yaw_offset = 0.0;      ///< rad relative to the path heading at reset
  std::vector<NpcSpec> npcs;
  bool random_npcs = false;  ///< also keep env.npc_count random NPCs around the ego
};

/// Test hook for the reliability work: makes the given step of the episode fail.
enum class FaultKind {
  kSumoError,  ///< behaves like SUMO raising: the step ends truncated, reason "sim_error"
  kThrow,      ///< step() throws gin::SimulationError to the caller
};

class NavigationEnv {
 public:
  /// Loads the network (env.net_file, or default_net_file() when empty) and checks options.
  /// Throws gin::SimulationError when another environment is alive in this process,
  /// gin::DataError when the network cannot be loaded.
  explicit NavigationEnv(const EnvOptions& options, std::uint64_t root_seed);
  ~NavigationEnv();
  NavigationEnv(const NavigationEnv&) = delete;
  NavigationEnv& operator=(const NavigationEnv&) = delete;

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

  /// The built-in default map (data/maps/default.net.xml of the source tree).
  static std::string default_net_file();

 private:
  void top_up_npcs(double min_distance, double time, int max_failures);
  bool spawn_npc(double min_distance, double time);
  void read_npcs(double time);
  void manage_npcs(double time);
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
  bool done_ = true;
};

}  // namespace gin::envs
