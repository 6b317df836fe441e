#pragma once
/// A rule-based driver: pure pursuit on the global path for steering and an IDM-style
/// gap-keeping speed control (leaders on the path ahead, and vehicles whose constant-velocity
/// prediction enters the path ahead within a short horizon). Used for demonstrations and as a
/// sanity baseline of the environment.
#include <array>
#include <cstddef>

#include "envs/navigation_env.h"
#include "gin/features/path_tracking.h"
#include "gin/options/env.h"

namespace gin::envs {

struct RuleDriverOptions {
  double cruise_speed = 10.0;       ///< m/s on straight road
  double lateral_accel = 2.0;       ///< m/s^2 allowed in bends (sets the bend speed)
  double comfort_brake = 3.0;       ///< m/s^2 used to slow down before bends, IDM b
  double look_ahead_min = 4.0;      ///< m, pure pursuit look-ahead at rest
  double look_ahead_time = 0.6;     ///< s, look-ahead grows by speed * this
  double time_headway = 1.5;        ///< s, IDM T
  double min_gap = 3.0;             ///< m bumper to bumper at rest, IDM s0
  double corridor_margin = 0.6;     ///< m added to the ego's half width: the blocked corridor
  double scan_distance = 40.0;      ///< m ahead on the path that is checked
  double prediction_horizon = 1.0;  ///< s of constant-velocity prediction for crossing traffic
  double prediction_step = 0.25;    ///< s between predicted points
  double arrival_slack = 1.0;       ///< s: a predicted intrusion blocks when the ego could be
                                    ///< there no later than this after it
  double bend_preview = 30.0;       ///< m ahead scanned for bends
};

class RuleDriver {
 public:
  explicit RuleDriver(const EnvOptions& env, RuleDriverOptions options = {});

  /// action [acc, steer] in [-1, 1]^2 for the observation; `route` is the episode's global path
  /// (NavigationEnv::route()).
  std::array<double, 2> act(const Observation& observation, const Polyline& route);

 private:
  const features::Path& path_for(const Polyline& route);

  EnvOptions env_;
  RuleDriverOptions options_;
  features::Path path_;
  const Vec2* cached_data_ = nullptr;
  std::size_t cached_size_ = 0;
  Vec2 cached_front_, cached_back_;
};

}  // namespace gin::envs
