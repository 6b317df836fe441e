#include "envs/rule_driver.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gin/error.h"

namespace gin::envs {
namespace {

constexpr double kBendSampleStep = 2.0;  // m between heading samples when scanning bends
constexpr double kBendWindow = 6.0;      // m over which curvature is measured
constexpr double kMinCurvature = 1e-4;   // 1/m: straighter than this is straight
constexpr double kIdmExponent = 4.0;
constexpr double kCrossingBrakeShare = 0.5;  // of comfort_brake: when braking for crossings starts
constexpr double kAlignedCos = 0.7;          // cos of the largest heading difference of traffic on
                                             // the ego's own path (about 45 degrees)
constexpr double kHoldRoom = 0.3;            // m: this close to the waiting point the ego holds
constexpr double kMinPlanSpeed = 1.0;        // m/s: lowest top speed of the arrival-time estimate
constexpr double kMovingSpeed = 0.1;         // m/s: slower vehicles move along their heading

bool same_point(Vec2 a, Vec2 b) { return a.x == b.x && a.y == b.y; }

double distance(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

/// s to cover `d` m from speed `v` accelerating at `a` up to `v_max` (then constant).
double travel_time(double d, double v, double a, double v_max) {
  if (d <= 0.0) return 0.0;
  v_max = std::max(v_max, v);
  const double d_acc = (v_max * v_max - v * v) / (2.0 * a);
  if (d <= d_acc) return (-v + std::sqrt(v * v + 2.0 * a * d)) / a;
  return (v_max - v) / a + (d - d_acc) / v_max;
}

/// A vehicle's box points at its constant-velocity position t s on.
std::array<Vec2, 5> predicted_box_points(const AgentState& other, double t) {
  return box_points(other, {other.x + other.vx * t, other.y + other.vy * t});
}

/// A vehicle's box points t s on, moving along its direction of travel with its current
/// longitudinal acceleration: a braking vehicle stops (it never reverses), an accelerating one
/// gains speed up to `v_cap`.
std::array<Vec2, 5> accelerating_box_points(const AgentState& other, double t, double v_cap) {
  const double v = std::hypot(other.vx, other.vy);
  const Vec2 dir = v > kMovingSpeed ? Vec2{other.vx / v, other.vy / v}
                                    : Vec2{std::cos(other.yaw), std::sin(other.yaw)};
  const double a = other.ax * dir.x + other.ay * dir.y;
  double d = 0.0;
  if (a < 0.0) {
    const double tt = std::min(t, v / -a);
    d = v * tt + 0.5 * a * tt * tt;
  } else {
    const double top = std::max(v, v_cap);
    const double t_acc = a > 0.0 ? std::min(t, (top - v) / a) : 0.0;
    d = v * t_acc + 0.5 * a * t_acc * t_acc + (v + a * t_acc) * (t - t_acc);
  }
  return box_points(other, {other.x + dir.x * d, other.y + dir.y * d});
}

}  // namespace

RuleDriver::RuleDriver(const EnvOptions& env, const RoadNetwork& network, RuleDriverOptions options)
    : env_(env), network_(&network), options_(options) {
  GIN_CHECK(options_.cruise_speed > 0.0, "RuleDriver cruise_speed must be positive");
  GIN_CHECK(options_.comfort_brake > 0.0, "RuleDriver comfort_brake must be positive");
  GIN_CHECK(options_.prediction_step > 0.0, "RuleDriver prediction_step must be positive");
}

const features::Path& RuleDriver::path_for(const Polyline& route) {
  GIN_CHECK(route.size() >= 2, "RuleDriver needs a route of at least two points");
  if (route.data() != cached_data_ || route.size() != cached_size_ ||
      !same_point(route.front(), cached_front_) || !same_point(route.back(), cached_back_)) {
    path_ = features::Path(route);
    junctions_ = junction_spans(path_, *network_);
    cached_data_ = route.data();
    cached_size_ = route.size();
    cached_front_ = route.front();
    cached_back_ = route.back();
  }
  return path_;
}

bool RuleDriver::junction_conflict(const Observation& obs,
                                   const std::pair<double, double>& junction, double front,
                                   double v, double v_des) const {
  const AgentState& ego = obs.frame.ego;
  const double s = obs.route_progress;
  const double a = std::max(env_.max_accel, 1e-3);
  const double v_max = std::max(v_des, kMinPlanSpeed);
  const double corridor = 0.5 * ego.width + options_.corridor_margin;
  const double horizon = std::min(travel_time(junction.second - front + ego.length, v, a, v_max) +
                                      options_.junction_clear_margin,
                                  options_.junction_max_horizon);
  for (const AgentState& other : obs.frame.agents) {
    // Traffic on the ego's own path now (leaders, followers) is the gap keeping's business.
    const features::PathProjection now =
        path_.project({other.x, other.y}, std::max(0.0, s - options_.scan_distance),
                      std::min(path_.length(), s + options_.scan_distance));
    if (distance(now.point, {other.x, other.y}) <= corridor &&
        std::cos(other.yaw - now.heading) > kAlignedCos)
      continue;
    for (double t = 0.0; t <= horizon + 1e-9; t += options_.prediction_step) {
      for (const Vec2& p : accelerating_box_points(other, t, env_.max_speed)) {
        const features::PathProjection proj = path_.project(p, junction.first, junction.second);
        if (distance(proj.point, p) > corridor) continue;
        const double t_in = travel_time(proj.s - front, v, a, v_max);
        const double t_out = travel_time(proj.s - front + ego.length, v, a, v_max);
        if (t >= t_in - options_.junction_pass_margin &&
            t <= t_out + options_.junction_clear_margin)
          return true;
      }
    }
  }
  return false;
}

double RuleDriver::steering(const AgentState& ego, double v, double s) const {
  // Pure pursuit towards the path point one look-ahead distance further on.
  const double ld = options_.look_ahead_min + options_.look_ahead_time * v;
  const Vec2 target = path_.point_at(std::min(s + ld, path_.length()));
  const double dx = target.x - ego.x, dy = target.y - ego.y;
  const double c = std::cos(ego.yaw), si = std::sin(ego.yaw);
  const double local_x = c * dx + si * dy;
  const double local_y = -si * dx + c * dy;
  const double dist = std::max(std::hypot(local_x, local_y), 1e-3);
  const double alpha = std::atan2(local_y, local_x);
  const double delta = std::atan(2.0 * env_.wheelbase * std::sin(alpha) / dist);
  return std::clamp(delta / env_.max_steer, -1.0, 1.0);
}

double RuleDriver::desired_speed(double s) const {
  // Cruise, limited by bends ahead (reachable with comfortable braking). Full windows only: a
  // short window at the path's end would turn the small angle between its last segments into
  // a huge curvature.
  double v_des = std::min(options_.cruise_speed, env_.max_speed);
  for (double d = 0.0; d <= options_.bend_preview && s + d + kBendWindow <= path_.length();
       d += kBendSampleStep) {
    const double a = s + d;
    const double b = a + kBendWindow;
    const double turn = std::abs(features::wrap_angle(path_.heading_at(b) - path_.heading_at(a)));
    const double curvature = turn / (b - a);
    if (curvature < kMinCurvature) continue;
    const double v_bend = std::sqrt(options_.lateral_accel / curvature);
    v_des = std::min(v_des, std::sqrt(v_bend * v_bend + 2.0 * options_.comfort_brake * d));
  }
  return v_des;
}

RuleDriver::Gaps RuleDriver::scan_traffic(const Observation& obs, double v) const {
  // The nearest point of another vehicle's box that lies in the ego's corridor ahead, now (an
  // IDM leader with its speed along the path, the route leader of envs/route_corridor.h) or,
  // for crossing traffic, at a constant-velocity predicted time the ego could also be there (a
  // standing obstacle).
  const RouteCorridor corridor = corridor_for(obs);
  const RouteLeader leader = find_route_leader(corridor, obs.frame);
  Gaps gaps;
  gaps.leader = leader.gap;
  gaps.leader_speed = leader.speed;
  const double half_length = 0.5 * obs.frame.ego.length;
  for (const AgentState& other : obs.frame.agents) {
    // A vehicle in the corridor now is a leader, not crossing traffic.
    if (std::isfinite(corridor.nearest_ahead(box_points(other, {other.x, other.y})))) continue;
    for (double t = options_.prediction_step; t <= options_.prediction_horizon + 1e-9;
         t += options_.prediction_step) {
      // Predicted crossings inside junctions are the junction check's (before entering;
      // inside, the ego clears the junction).
      const double nearest = corridor.nearest_ahead(predicted_box_points(other, t), &junctions_);
      if (!std::isfinite(nearest)) continue;
      // Time the ego needs to get there at full acceleration: traffic predicted there well
      // before the ego could arrive will have cleared the path by then.
      const double a = std::max(env_.max_accel, 1e-3);
      const double t_reach = (-v + std::sqrt(v * v + 2.0 * a * nearest)) / a;
      if (t_reach > t + options_.arrival_slack) continue;
      gaps.crossing = std::min(gaps.crossing, nearest - half_length);
      break;
    }
  }
  return gaps;
}

RouteCorridor RuleDriver::corridor_for(const Observation& obs) const {
  return RouteCorridor(path_, obs.frame.ego, obs.route_progress, options_.scan_distance,
                       0.5 * obs.frame.ego.width + options_.corridor_margin);
}

double RuleDriver::junction_limit(const Observation& obs, double v, double v_des,
                                  double accel) const {
  // Wait before the entry while crossing traffic would meet the ego inside; once in, clear it.
  const double front = obs.route_progress + 0.5 * obs.frame.ego.length;
  for (const auto& junction : junctions_) {
    if (junction.second <= front) continue;  // passed (its front has left it)
    if (front > junction.first || junction.first - front > options_.scan_distance) break;
    if (!junction_conflict(obs, junction, front, v, v_des)) break;
    const double room = junction.first - options_.junction_stop_margin - front;
    const double needed = v * v / (2.0 * std::max(room, 1e-3));
    if (room < kHoldRoom)
      accel = std::min(accel, v > 0.0 && room > 0.0 ? -needed : -env_.max_brake);
    else if (needed <= env_.max_brake && needed >= kCrossingBrakeShare * options_.comfort_brake)
      accel = std::min(accel, -needed);
    // else: still far (keep going, the check is renewed every step) or too late to stop there.
    break;
  }
  return accel;
}

std::array<double, 2> RuleDriver::act(const Observation& obs, const Polyline& route) {
  path_for(route);
  const AgentState& ego = obs.frame.ego;
  const double v = std::hypot(ego.vx, ego.vy);
  const double steer = steering(ego, v, obs.route_progress);
  const double v_des = desired_speed(obs.route_progress);
  const Gaps gaps = scan_traffic(obs, v);
  const double a_max = env_.max_accel;
  double accel = a_max * (1.0 - std::pow(v / std::max(v_des, 0.1), kIdmExponent));
  if (std::isfinite(gaps.leader)) {
    const double dv = v - gaps.leader_speed;
    const double s_star =
        options_.min_gap +
        std::max(0.0, v * options_.time_headway +
                          v * dv / (2.0 * std::sqrt(a_max * options_.comfort_brake)));
    const double g = std::max(gaps.leader, 0.1);
    accel -= a_max * (s_star / g) * (s_star / g);
  }
  if (std::isfinite(gaps.crossing)) {
    // Crossing traffic: brake to stop before its predicted path once stopping needs at least
    // half the comfortable deceleration (earlier, keep going: the prediction is renewed every
    // step); creep up to it when already slow.
    const double room = std::max(gaps.crossing - options_.min_gap, 0.1);
    const double needed = v * v / (2.0 * room);
    if (needed >= kCrossingBrakeShare * options_.comfort_brake || gaps.crossing < options_.min_gap)
      accel = std::min(accel, gaps.crossing < options_.min_gap ? -env_.max_brake : -needed);
  }
  accel = junction_limit(obs, v, v_des, accel);
  const double acc = accel >= 0.0 ? accel / env_.max_accel : accel / env_.max_brake;
  return {std::clamp(acc, -1.0, 1.0), steer};
}

}  // namespace gin::envs
