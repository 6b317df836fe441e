// Paper traffic's look-out for the ego (TrafficManager::before_step and the path it looks
// along); the rest of the traffic manager is in envs/sumo/traffic_manager.cpp.
#include <algorithm>
#include <cmath>

#include "envs/sumo/sumo_api.h"
#include "envs/sumo/traffic_manager.h"
#include "gin/geometry/box.h"

namespace gin::envs {
namespace {

constexpr int kLaneChangeModeOff = 0;
constexpr int kLaneChangeModeDefault = 1621;  // SUMO's default lane-change mode
// Paper traffic's look-out for the ego (CARLA's traffic manager brakes for any vehicle in its
// path; SUMO's drivers see the ego only as a leader on their lane): each NPC within
// kYieldRange moves its box along its path ahead (its lane and the lanes its route takes
// through the junctions, so that a turning NPC looks where it turns) at its speed (at least
// kYieldMinSpeed, so that a standing NPC does not start into the ego), lengthened by
// kYieldMargin ahead, and the ego's box at constant velocity, every kYieldStep s up to
// kYieldHorizon; at the first overlap the NPC's speed is held to what stops it kYieldStopGap
// short of that point at kYieldDecel. While it yields it may brake as hard as its type's
// emergency deceleration: an NPC that sees the ego late (inserted behind it at speed, or coming
// round a bend) gets down to that speed profile as SUMO's own drivers brake for a leader.
constexpr double kYieldRange = 40.0;    // m
constexpr double kYieldHorizon = 3.0;   // s
constexpr double kYieldStep = 0.25;     // s
constexpr double kYieldMinSpeed = 3.0;  // m/s
constexpr double kYieldMargin = 1.5;    // m
constexpr double kYieldStopGap = 2.5;   // m (SUMO's minGap)
constexpr double kYieldDecel = 4.0;     // m/s^2, below SUMO's default decel of 4.5
constexpr double kReleaseSpeed = -1.0;  // setSpeed(-1): back to SUMO's own car following
constexpr int kPathMaxLanes = 12;       // lanes followed at most by path_ahead
// SUMO changes lanes in one step and checks the target lane against the vehicles it has on
// that lane; the ego, moved by moveToXY, occupies only the lane its front was matched to, so an
// NPC could change into the ego's rear where it still hangs over a junction approach. Random
// NPCs whose centre is within this range of the ego's keep their lane.
constexpr double kLaneLockRange = 12.0;  // m

Vec2 unit(Vec2 from, Vec2 to) {
  const double dx = to.x - from.x, dy = to.y - from.y, n = std::hypot(dx, dy);
  return n > 1e-9 ? Vec2{dx / n, dy / n} : Vec2{0.0, 0.0};
}

}  // namespace

Polyline TrafficManager::path_ahead(const Npc& npc, double length) const {
  const AgentState& a = npc.state;
  Polyline path{{a.x, a.y}};
  double got = 0.0;  // m of path so far
  auto extend = [&](const Polyline& piece) {
    for (const Vec2& p : piece) {
      const double step = distance(path.back(), p);
      if (step < 1e-6) continue;
      path.push_back(p);
      got += step;
    }
  };
  const auto& lanes = network_.lanes();
  int lane = network_.lane_index(sumo::Vehicle::getLaneID(npc.sumo_id));
  if (lane >= 0) {
    const std::vector<std::string> route = sumo::Vehicle::getRoute(npc.sumo_id);
    std::size_t next_edge = static_cast<std::size_t>(sumo::Vehicle::getRouteIndex(npc.sumo_id)) + 1;
    double pos = sumo::Vehicle::getLanePosition(npc.sumo_id);  // of the front bumper
    for (int k = 0; k < kPathMaxLanes && lane >= 0 && got < length; ++k) {
      const LaneInfo& info = lanes[lane];
      const double shape_length = polyline_length(info.shape);
      // SUMO's lane positions are in its lane length, which may differ from the shape's.
      const double s0 = info.length > 0.0 ? pos * shape_length / info.length : pos;
      extend(cut_polyline(info.shape, s0, shape_length));
      pos = 0.0;
      int next = -1;
      if (info.internal) {
        next = internal_next_[lane];
      } else if (next_edge < route.size()) {
        const int edge = network_.edge_index(route[next_edge]);
        for (const LaneLink& link : info.links)
          if (lanes[link.to_lane].edge == edge) {
            next = link.via.empty() ? link.to_lane : link.via.front();
            break;
          }
      }
      if (next >= 0 && !lanes[next].internal) ++next_edge;
      lane = next;
    }
  }
  if (got < length) {
    // Straight on: along the path's last direction, or the NPC's heading.
    Vec2 dir{std::cos(a.yaw), std::sin(a.yaw)};
    if (path.size() >= 2) {
      const Vec2 d = unit(path[path.size() - 2], path.back());
      if (d.x != 0.0 || d.y != 0.0) dir = d;
    }
    const double rest = length - got;
    path.push_back({path.back().x + dir.x * rest, path.back().y + dir.y * rest});
  }
  return path;
}

bool TrafficManager::path_meets_ego(const Npc& npc, const AgentState& ego,
                                    double* stop_distance) const {
  const AgentState& a = npc.state;
  const double c = std::cos(a.yaw), si = std::sin(a.yaw);
  if ((ego.x - a.x) * c + (ego.y - a.y) * si <= 0.0) return false;  // the ego is not ahead
  const double v = std::max(std::hypot(a.vx, a.vy), kYieldMinSpeed);
  const double box_length = a.length + kYieldMargin;
  const Polyline path = path_ahead(npc, v * kYieldHorizon + box_length);
  for (double t = 0.0; t <= kYieldHorizon + 1e-9; t += kYieldStep) {
    const double d = v * t + 0.5 * kYieldMargin;
    // The box's axis is the chord of the path under it: its heading turns with the lane.
    const Vec2 rear = point_along(path, d - 0.5 * box_length);
    const Vec2 front = point_along(path, d + 0.5 * box_length);
    const Vec2 centre = point_along(path, d);
    const Vec2 axis = unit(rear, front);
    const double yaw = axis.x != 0.0 || axis.y != 0.0 ? std::atan2(axis.y, axis.x) : a.yaw;
    const geometry::OrientedBox mine =
        geometry::make_box(centre.x, centre.y, yaw, box_length, a.width);
    const geometry::OrientedBox theirs =
        geometry::make_box(ego.x + ego.vx * t, ego.y + ego.vy * t, ego.yaw, ego.length, ego.width);
    if (geometry::boxes_overlap(mine, theirs)) {
      *stop_distance = v * t;
      return true;
    }
  }
  return false;
}

void TrafficManager::before_step(const AgentState& ego, double time) {
  ego_heading_ = {std::cos(ego.yaw), std::sin(ego.yaw)};
  for (Npc& npc : npcs_) {
    if (!npc.inserted) continue;
    if (npc.hold) {
      if (npc.release_time < 0.0 || time < npc.release_time) continue;
      npc.hold = false;
      sumo::Vehicle::setSpeed(npc.sumo_id, kReleaseSpeed);
    }
    if (options_.traffic != TrafficKind::paper) continue;
    const double apart = distance({npc.state.x, npc.state.y}, {ego.x, ego.y});
    if (npc.managed && (apart <= kLaneLockRange) != npc.lane_locked) {
      npc.lane_locked = !npc.lane_locked;
      sumo::Vehicle::setLaneChangeMode(
          npc.sumo_id, npc.lane_locked ? kLaneChangeModeOff : kLaneChangeModeDefault);
    }
    double stop = 0.0;
    const bool near = apart <= kYieldRange;
    if (near && path_meets_ego(npc, ego, &stop)) {
      const double room = std::max(stop - kYieldStopGap, 0.0);
      if (!npc.yielding)
        sumo::Vehicle::setDecel(npc.sumo_id, sumo::Vehicle::getEmergencyDecel(npc.sumo_id));
      sumo::Vehicle::setSpeed(npc.sumo_id, std::sqrt(2.0 * kYieldDecel * room));
      npc.yielding = true;
    } else if (npc.yielding) {
      sumo::Vehicle::setSpeed(npc.sumo_id, kReleaseSpeed);
      sumo::Vehicle::setDecel(npc.sumo_id, sumo::VehicleType::getDecel(kNpcType));
      npc.yielding = false;
    }
  }
}

}  // namespace gin::envs
