#pragma once
/// The ego against the road network's lanes: where it is handed to SUMO (env.ego_placement)
/// and whether it has left its carriageway (the "off_carriageway" episode end). No libsumo.
#include <string>

#include "envs/road_network.h"
#include "gin/features/path_tracking.h"

namespace gin::envs {

/// Vehicle::moveToXY's edge, lane index and keepRoute for the ego.
struct EgoPlacement {
  std::string edge;    ///< "" lets SUMO choose
  int lane = -1;       ///< SUMO lane index within the edge; -1 lets SUMO choose
  int keep_route = 2;  ///< 1: map onto the vehicle's route only; 2: anywhere
};

/// env.ego_placement "route": the route's lane where the ego's front is (found along `route`
/// near arc length `s`, the ego centre's projection), or the lane of that edge nearest to the
/// front when the ego drives beside its route lane; keepRoute 1.
EgoPlacement place_on_route(const RoadNetwork& net, const LanePath& lane_path,
                            const features::Path& route, double s, Vec2 front);
/// env.ego_placement "nearest": the drivable lane nearest to the front heading within 90
/// degrees of `yaw` (within 10 m, else SUMO chooses); keepRoute 2.
EgoPlacement place_on_nearest_lane(const RoadNetwork& net, Vec2 front, double yaw);

/// Whether the ego centre `position` (cross-track error `e_lat` to the route, projected at arc
/// length `s`) has left its carriageway: on a normal edge its centre is beyond the outermost
/// same-direction lane and at least `threshold` from the route lane's centre; in a junction
/// (or without lanes) |e_lat| > threshold.
bool off_carriageway(const RoadNetwork& net, const LanePath& lane_path, double s, Vec2 position,
                     double e_lat, double threshold);

}  // namespace gin::envs
