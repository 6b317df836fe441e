#pragma once
/// The data the navigation environment exchanges with its caller: observations, step results,
/// staged scenarios, the fault test hook. Shared by the environment facade (envs/navigation_env.h),
/// the in-process simulation (envs/sumo/in_process_env.h) and the worker protocol
/// (envs/worker_protocol.h). No libsumo here.
///
/// visit() lists a struct's fields once, in order, for the worker protocol (envs/worker_codec.h:
/// it writes, reads and fingerprints them): a field added to a struct goes into its visit() too.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "gin/config_rules.h"
#include "gin/features/path_tracking.h"
#include "gin/metrics.h"
#include "gin/scene.h"

namespace gin::envs {

/// What the agent sees after reset() and every step().
struct Observation {
  Frame frame;  ///< ego (id 0) and every vehicle within env.sensor_range (centre distance)
  /// gin/features/path_tracking.h: F_k (speed m/s, e_lat m (> 0 left of the path), e_yaw rad,
  /// e_lat_ahead m, e_yaw_ahead rad at the point env.look_ahead metres further along the path),
  /// then the leader block (features::LeaderFeatures: gap, closing speed, 1/TTC, present,
  /// distance to the next junction) of the route leader (envs/route_corridor.h).
  std::array<double, features::kPathFeatureCount> path_features{};
  double route_progress = 0.0;  ///< m along the route of the ego's projection
  std::int64_t leader_id = -1;  ///< the route leader's id, -1 when there is none

  template <class V>
  void visit(V& v) {
    v("frame", frame);
    v("path_features", path_features);
    v("route_progress", route_progress);
    v("leader_id", leader_id);
  }
};

/// Why and how the step ended. reason: none (running), goal, collision, off_carriageway (the ego
/// left the same-direction carriageway of its route: on a multi-lane road beyond its outermost
/// lane, on a one-lane road or in a junction more than env.off_lane_threshold from the route),
/// off_region (terminations), time_limit, sim_error (truncations).
struct StepInfo {
  EndReason reason = EndReason::none;
  double route_progress = 0.0;       ///< m along the route
  double route_length = 0.0;         ///< m
  int step = 0;                      ///< steps taken in this episode (this one included)
  double time = 0.0;                 ///< s since reset
  double collision_speed = 0.0;      ///< m/s relative speed at impact (collision)
  std::int64_t collision_with = -1;  ///< the other vehicle's id (collision)
  /// SUMO's collision list named the ego but the boxes do not overlap: SUMO's lane-based body
  /// of the ego (moved by moveToXY onto the lane its front was matched to) touched a vehicle
  /// the ego's own box does not. Counted, not a collision.
  bool sumo_only_contact = false;
  bool in_junction = false;          ///< the ego's route position is on a junction internal lane
  int npc_collisions = 0;            ///< collisions between NPCs SUMO reported in this step
  std::string error;                 ///< SUMO's message (sim_error)

  bool success() const { return reason == EndReason::goal; }

  template <class V>
  void visit(V& v) {
    v("reason", reason);
    v("route_progress", route_progress);
    v("route_length", route_length);
    v("step", step);
    v("time", time);
    v("collision_speed", collision_speed);
    v("collision_with", collision_with);
    v("sumo_only_contact", sumo_only_contact);
    v("in_junction", in_junction);
    v("npc_collisions", npc_collisions);
    v("error", error);
  }
};

struct StepResult {
  Observation observation;
  double reward = 0.0;
  double cost = 0.0;        ///< collision cost in [collision_cost_min, collision_cost_max], else 0
  bool terminated = false;  ///< goal, collision, off_carriageway, off_region
  bool truncated = false;   ///< time_limit, sim_error (bootstrap through these)
  StepInfo info;

  template <class V>
  void visit(V& v) {
    v("observation", observation);
    v("reward", reward);
    v("cost", cost);
    v("terminated", terminated);
    v("truncated", truncated);
    v("info", info);
  }
};

/// Adds one step to an episode's summary: reward, cost (plus extra_cost, e.g. GIN's auxiliary
/// cost), one step and the route progress; when the step ended the episode also its reason,
/// success and collision, and for a collision where the other vehicle was (CollisionDetail,
/// from the step's frame). Returns true when the episode ended.
bool add_step(EpisodeSummary& summary, const StepResult& r, double extra_cost = 0.0);

/// A hand-placed NPC of a staged scenario.
struct NpcSpec {
  std::string lane;                ///< SUMO lane id, e.g. "A0A1_0"
  double pos = 0.0;                ///< m along the lane (front bumper)
  double speed = 0.0;              ///< m/s at insertion
  bool lane_changes = true;        ///< false: SUMO's lane changing off for this NPC
  bool hold = false;               ///< true: kept standing still (speed 0) ...
  double hold_until = -1.0;        ///< ... until this time (s), then it drives; < 0: all along
  double max_speed = 0.0;          ///< m/s it drives at most; 0: the lane's limit x speed factor
  std::vector<std::string> route;  ///< edges to drive; empty: the lane's edge only

  template <class V>
  void visit(V& v) {
    v("lane", lane);
    v("pos", pos);
    v("speed", speed);
    v("lane_changes", lane_changes);
    v("hold", hold);
    v("hold_until", hold_until);
    v("max_speed", max_speed);
    v("route", route);
  }
};

/// A staged episode (tests, demonstrations): fixed route and ego start, chosen NPCs.
struct ScenarioSpec {
  std::vector<std::string> route_edges;  ///< connected edges from start to goal
  int start_lane = 0;                    ///< preferred SUMO lane index on the first edge
  double start_pos = 0.0;                ///< m along the first edge
  double route_length = 0.0;             ///< m; 0 = up to the end of the last edge
  double ego_speed = 0.0;                ///< m/s at reset
  double ego_lateral_offset = 0.0;       ///< m to the left of the path at reset
  double ego_yaw_offset = 0.0;           ///< rad relative to the path heading at reset
  std::vector<NpcSpec> npcs;
  bool random_npcs = false;  ///< also keep env.npc_count random NPCs around the ego

  template <class V>
  void visit(V& v) {
    v("route_edges", route_edges);
    v("start_lane", start_lane);
    v("start_pos", start_pos);
    v("route_length", route_length);
    v("ego_speed", ego_speed);
    v("ego_lateral_offset", ego_lateral_offset);
    v("ego_yaw_offset", ego_yaw_offset);
    v("npcs", npcs);
    v("random_npcs", random_npcs);
  }
};

/// Test hook for the reliability work: makes the given step of the episode fail.
enum class FaultKind {
  kSumoError,  ///< behaves like SUMO raising: the step ends truncated, reason sim_error
  kThrow,      ///< step() throws gin::SimulationError to the caller
};

}  // namespace gin::envs

namespace gin::config {
template <>
struct Names<envs::FaultKind> {
  static constexpr std::array<std::pair<envs::FaultKind, const char*>, 2> entries{
      {{envs::FaultKind::kSumoError, "sumo_error"}, {envs::FaultKind::kThrow, "throw"}}};
};
}  // namespace gin::config

namespace gin::envs {

/// The built-in default map (data/maps/default.net.xml of the source tree).
std::string default_net_file();

}  // namespace gin::envs
