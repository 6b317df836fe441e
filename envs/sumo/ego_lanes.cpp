#include "envs/sumo/ego_lanes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "envs/sumo/sim_util.h"

namespace gin::envs {
namespace {

constexpr int kKeepRouteOnRoute = 1;  // moveToXY: map onto the vehicle's route only
constexpr double kTrackBack = 5.0;    // m behind the centre's projection searched for the front
constexpr double kTrackAhead = 25.0;  // m ahead of it
constexpr double kNearestLaneRange = 10.0;  // m: farther lanes are not matched (SUMO matches)

}  // namespace

EgoPlacement place_on_route(const RoadNetwork& net, const LanePath& lane_path,
                            const features::Path& route, double s, Vec2 front) {
  EgoPlacement at;
  const features::PathProjection proj = route.project(front, std::max(0.0, s - kTrackBack),
                                                      std::min(route.length(), s + kTrackAhead));
  int lane = lane_path.lane_at(proj.s);
  if (lane < 0) return at;
  const EdgeInfo& edge = net.edges()[net.lanes()[lane].edge];
  double best = std::numeric_limits<double>::infinity();
  for (int candidate : edge.internal ? std::vector<int>{} : edge.lanes) {
    const double d = distance_to_polyline(front, net.lanes()[candidate].shape);
    if (net.lanes()[candidate].drivable && d < best) {
      best = d;
      lane = candidate;
    }
  }
  at.edge = edge.id;
  at.lane = net.lanes()[lane].index;
  at.keep_route = kKeepRouteOnRoute;
  return at;
}

EgoPlacement place_on_nearest_lane(const RoadNetwork& net, Vec2 front, double yaw) {
  EgoPlacement at;
  int best = -1;
  double best_d = kNearestLaneRange;
  const double c = std::cos(yaw), si = std::sin(yaw);
  for (std::size_t i = 0; i < net.lanes().size(); ++i) {
    const LaneInfo& lane = net.lanes()[i];
    if (!lane.drivable) continue;
    const Polyline& line = lane.shape;
    for (std::size_t k = 0; k + 1 < line.size(); ++k) {
      const Vec2 a = line[k], b = line[k + 1];
      const double dx = b.x - a.x, dy = b.y - a.y;
      const double l2 = dx * dx + dy * dy;
      if (l2 <= 0.0 || dx * c + dy * si <= 0.0) continue;
      const double t = std::clamp(((front.x - a.x) * dx + (front.y - a.y) * dy) / l2, 0.0, 1.0);
      const double d = std::hypot(front.x - (a.x + t * dx), front.y - (a.y + t * dy));
      if (d < best_d) {
        best_d = d;
        best = static_cast<int>(i);
      }
    }
  }
  if (best >= 0) {
    at.edge = net.edges()[net.lanes()[best].edge].id;
    at.lane = net.lanes()[best].index;
  }
  return at;
}

bool off_carriageway(const RoadNetwork& net, const LanePath& lane_path, double s, Vec2 position,
                     double e_lat, double threshold) {
  const int lane = lane_path.lane_at(s);
  if (lane < 0 || net.lanes()[lane].internal) return std::abs(e_lat) > threshold;
  // Same-direction lanes beside the route lane (SUMO index 0 is the rightmost; non-drivable
  // lanes such as sidewalks are not part of the carriageway).
  const LaneInfo& route_lane = net.lanes()[lane];
  double left = 0.5 * route_lane.width, right = 0.5 * route_lane.width;
  for (int other : net.edges()[route_lane.edge].lanes) {
    const LaneInfo& l = net.lanes()[other];
    if (!l.drivable || l.index == route_lane.index) continue;
    (l.index > route_lane.index ? left : right) += l.width;
  }
  const double offset = signed_offset(position, route_lane.shape);
  return offset > std::max(threshold, left) || -offset > std::max(threshold, right);
}

}  // namespace gin::envs
