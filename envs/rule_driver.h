#pragma once
/// A rule-based driver: pure pursuit on the global path for steering and an IDM-style
/// gap-keeping speed control (leaders on the path ahead, and vehicles whose constant-velocity
/// prediction enters the path ahead within a short horizon). Used for demonstrations and as a
/// sanity baseline of the environment.
///
/// Junctions (the path's stretches on junction internal lanes, found in the road network): the
/// driver yields before it enters, never inside. Before a junction it checks whether any vehicle
/// that is not on its own path (crossing, oncoming or merging traffic) is predicted, at constant
/// velocity, to be in the corridor over the junction while the ego would be there (from its
/// arrival minus junction_pass_margin until its rear has left plus junction_clear_margin); if so
/// it stops at the junction's entry, unless it can no longer stop there with full braking. Once
/// its front is in the junction it clears it, braking only for vehicles in its corridor now. A
/// vehicle that stops inside a junction blocks the crossing traffic, whose SUMO drivers do not
/// expect it there (measured in docs/RESULTS.md, "The rule driver on the SUMO-traffic scenes").
#include <array>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

#include "envs/env_types.h"
#include "envs/road_network.h"
#include "envs/route_corridor.h"
#include "gin/features/path_tracking.h"
#include "gin/options/env.h"

namespace gin::envs {

struct RuleDriverOptions {
  double cruise_speed = 10.0;          ///< m/s on straight road
  double lateral_accel = 2.0;          ///< m/s^2 allowed in bends (sets the bend speed)
  double comfort_brake = 3.0;          ///< m/s^2 used to slow down before bends, IDM b
  double look_ahead_min = 4.0;         ///< m, pure pursuit look-ahead at rest
  double look_ahead_time = 0.6;        ///< s, look-ahead grows by speed * this
  double time_headway = 1.5;           ///< s, IDM T
  double min_gap = 3.0;                ///< m bumper to bumper at rest, IDM s0
  double corridor_margin = 0.6;        ///< m added to the ego's half width: the blocked corridor
  double scan_distance = 40.0;         ///< m ahead on the path that is checked
  double prediction_horizon = 1.0;     ///< s of constant-velocity prediction for crossing traffic
  double prediction_step = 0.25;       ///< s between predicted points
  double arrival_slack = 1.0;          ///< s: a predicted intrusion blocks when the ego could be
                                       ///< there no later than this after it
  double bend_preview = 30.0;          ///< m ahead scanned for bends
  double junction_pass_margin = 0.5;   ///< s: traffic predicted to pass this long before the ego
                                       ///< arrives does not make it wait
  double junction_clear_margin = 0.5;  ///< s kept after the ego's rear has left a point
  double junction_max_horizon = 8.0;   ///< s of prediction at most for the junction check
  double junction_stop_margin = 0.5;   ///< m before the junction's entry where the ego waits
};

class RuleDriver {
 public:
  /// `network` is the environment's (NavigationEnv::network()); it must outlive the driver.
  RuleDriver(const EnvOptions& env, const RoadNetwork& network, RuleDriverOptions options = {});

  /// action [acc, steer] in [-1, 1]^2 for the observation; `route` is the episode's global path
  /// (NavigationEnv::route()).
  std::array<double, 2> act(const Observation& observation, const Polyline& route);

 private:
  /// Distances (m, bumper to the nearest box point) to what blocks the corridor ahead.
  struct Gaps {
    double leader = std::numeric_limits<double>::infinity();    ///< a vehicle there now
    double leader_speed = 0.0;                                  ///< its speed along the path
    double crossing = std::numeric_limits<double>::infinity();  ///< predicted intrusions
  };

  const features::Path& path_for(const Polyline& route);
  double steering(const AgentState& ego, double v, double s) const;
  double desired_speed(double s) const;
  Gaps scan_traffic(const Observation& obs, double v) const;
  /// The corridor the gap keeping scans (and the observation's leader block reads).
  RouteCorridor corridor_for(const Observation& obs) const;
  /// `accel` limited by the junction ahead (waiting at its entry).
  double junction_limit(const Observation& obs, double v, double v_des, double accel) const;
  /// Whether traffic off the ego's path is predicted in the junction [begin, end) while the
  /// ego would be there, the ego's front at `front` m along the path driving at `v` up to `v_des`.
  bool junction_conflict(const Observation& obs, const std::pair<double, double>& junction,
                         double front, double v, double v_des) const;

  EnvOptions env_;
  const RoadNetwork* network_;
  RuleDriverOptions options_;
  features::Path path_;
  std::vector<std::pair<double, double>> junctions_;
  const Vec2* cached_data_ = nullptr;
  std::size_t cached_size_ = 0;
  Vec2 cached_front_, cached_back_;
};

}  // namespace gin::envs
