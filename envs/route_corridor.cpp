#include "envs/route_corridor.h"

#include <algorithm>
#include <cmath>

namespace gin::envs {
namespace {

constexpr double kOnPath = 0.05;   // m: an internal lane's points this close lie on the path
constexpr double kSpanJoin = 0.5;  // m: junction spans closer than this are one junction

double distance(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

}  // namespace

PathSpans junction_spans(const features::Path& path, const RoadNetwork& network) {
  std::vector<std::pair<double, double>> spans;
  if (path.points().size() < 2) return spans;
  for (const LaneInfo& lane : network.lanes()) {
    if (!lane.internal || lane.shape.size() < 2) continue;
    const Vec2 a = lane.shape.front(), b = lane.shape.back();
    const features::PathProjection pa = path.project(a);
    if (distance(pa.point, a) > kOnPath) continue;
    const features::PathProjection pb = path.project(b, pa.s, path.length());
    if (distance(pb.point, b) > kOnPath || pb.s <= pa.s) continue;
    const Vec2 mid = point_along(lane.shape, 0.5 * polyline_length(lane.shape));
    if (distance(path.project(mid, pa.s, pb.s).point, mid) > kOnPath) continue;
    spans.push_back({pa.s, pb.s});
  }
  std::sort(spans.begin(), spans.end());
  std::vector<std::pair<double, double>> merged;
  for (const auto& span : spans) {
    if (!merged.empty() && span.first <= merged.back().second + kSpanJoin)
      merged.back().second = std::max(merged.back().second, span.second);
    else
      merged.push_back(span);
  }
  return merged;
}

std::array<Vec2, 5> box_points(const AgentState& vehicle, Vec2 centre) {
  const double oc = std::cos(vehicle.yaw), os = std::sin(vehicle.yaw);
  const double hl = 0.5 * vehicle.length, hw = 0.5 * vehicle.width;
  return {centre, Vec2{centre.x + hl * oc - hw * os, centre.y + hl * os + hw * oc},
          Vec2{centre.x + hl * oc + hw * os, centre.y + hl * os - hw * oc},
          Vec2{centre.x - hl * oc - hw * os, centre.y - hl * os + hw * oc},
          Vec2{centre.x - hl * oc + hw * os, centre.y - hl * os - hw * oc}};
}

RouteCorridor::RouteCorridor(const features::Path& path, const AgentState& ego, double s,
                             double scan_distance, double half_width)
    : path_(&path),
      ego_xy_{ego.x, ego.y},
      cos_yaw_(std::cos(ego.yaw)),
      sin_yaw_(std::sin(ego.yaw)),
      s_(s),
      s_max_(std::min(s + scan_distance, path.length())),
      half_width_(half_width) {}

double RouteCorridor::nearest_ahead(const std::array<Vec2, 5>& points,
                                    const PathSpans* skip) const {
  double nearest = std::numeric_limits<double>::infinity();
  for (const Vec2& p : points) {
    // Only what is in front of the ego: vehicles behind it never block.
    if ((p.x - ego_xy_.x) * cos_yaw_ + (p.y - ego_xy_.y) * sin_yaw_ <= 0.0) continue;
    const features::PathProjection proj = path_->project(p, s_, s_max_);
    if (std::abs(proj.lateral) > half_width_ || proj.s <= s_) continue;
    if (skip != nullptr &&
        std::any_of(skip->begin(), skip->end(), [&](const std::pair<double, double>& span) {
          return proj.s >= span.first && proj.s < span.second;
        }))
      continue;
    nearest = std::min(nearest, proj.s - s_);
  }
  return nearest;
}

double RouteCorridor::heading_ahead(double along) const {
  return path_->heading_at(std::min(s_ + along, path_->length()));
}

RouteLeader find_route_leader(const RouteCorridor& corridor, const Frame& frame) {
  RouteLeader leader;
  const double half_length = 0.5 * frame.ego.length;
  for (const AgentState& other : frame.agents) {
    const double along = corridor.nearest_ahead(box_points(other, {other.x, other.y}));
    if (!std::isfinite(along) || along - half_length >= leader.gap) continue;
    const double heading = corridor.heading_ahead(along);
    leader.id = other.id;
    leader.gap = along - half_length;
    leader.speed = std::max(0.0, other.vx * std::cos(heading) + other.vy * std::sin(heading));
  }
  return leader;
}

double distance_to_junction(const PathSpans& junctions, double front) {
  for (const auto& span : junctions) {
    if (span.second <= front) continue;
    return std::max(0.0, span.first - front);
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace gin::envs
