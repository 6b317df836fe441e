#pragma once
/// The ego's corridor ahead along its route, and the leader in it: the strip of the global path
/// from the ego's projection up to a scan distance ahead, a half width to either side. The rule
/// driver's gap keeping (envs/rule_driver.h) and the leader block of the observation
/// (features::LeaderFeatures, filled by the environment) both read it, so the leader a learner
/// sees is the one the expert brakes for.
#include <array>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "envs/road_network.h"
#include "gin/features/path_tracking.h"
#include "gin/scene.h"

namespace gin::envs {

/// Arc-length spans [begin, end) of a path, e.g. its junction stretches.
using PathSpans = std::vector<std::pair<double, double>>;

/// [begin, end) arc lengths of `path` on junction internal lanes of `network` (consecutive ones
/// merged), in order.
PathSpans junction_spans(const features::Path& path, const RoadNetwork& network);

/// The centre and the four corners of a vehicle's box placed at `centre` with its own heading.
std::array<Vec2, 5> box_points(const AgentState& vehicle, Vec2 centre);

class RouteCorridor {
 public:
  /// `path` must outlive the corridor; `s` is the ego's route progress (m).
  RouteCorridor(const features::Path& path, const AgentState& ego, double s, double scan_distance,
                double half_width);

  /// m along the path from the ego's projection to the nearest of `points` that lies in front of
  /// the ego and inside the corridor (infinity when none does). Points whose projection falls in
  /// one of `skip` (if given) are ignored.
  double nearest_ahead(const std::array<Vec2, 5>& points, const PathSpans* skip = nullptr) const;
  /// The path heading `along` m ahead of the ego's projection.
  double heading_ahead(double along) const;

 private:
  const features::Path* path_;
  Vec2 ego_xy_;
  double cos_yaw_, sin_yaw_;
  double s_, s_max_, half_width_;
};

/// The nearest vehicle in the corridor now.
struct RouteLeader {
  std::int64_t id = -1;  ///< -1: none within the scan distance
  /// m from the ego's front bumper (its centre plus half its length, along the path) to the
  /// leader's nearest box point in the corridor
  double gap = std::numeric_limits<double>::infinity();
  double speed = 0.0;  ///< m/s, its velocity along the path there (>= 0)
  bool present() const { return id >= 0; }
};

/// The leader among `frame.agents` (nearest gap; ties: the first in the frame).
RouteLeader find_route_leader(const RouteCorridor& corridor, const Frame& frame);

/// m from `front` (an arc length, the ego's front bumper) to the next of `junctions` that it has
/// not left: 0 inside one, infinity when none is ahead.
double distance_to_junction(const PathSpans& junctions, double front);

}  // namespace gin::envs
