#include "envs/rule_driver.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gin/error.h"

namespace gin::envs {
namespace {

constexpr double kBendSampleStep = 2.0;   // m between heading samples when scanning bends
constexpr double kBendWindow = 6.0;       // m over which curvature is measured
constexpr double kMinCurvature = 1e-4;    // 1/m: straighter than this is straight
constexpr double kIdmExponent = 4.0;
constexpr double kCrossingBrakeShare = 0.5;  // of comfort_brake: when braking for crossings starts

bool same_point(Vec2 a, Vec2 b) { return a.x == b.x && a.y == b.y; }

}  // namespace

RuleDriver::RuleDriver(const EnvOptions& env, RuleDriverOptions options)
    : env_(env), options_(options) {
  GIN_CHECK(options_.cruise_speed > 0.0, "RuleDriver cruise_speed must be positive");
  GIN_CHECK(options_.comfort_brake > 0.0, "RuleDriver comfort_brake must be positive");
}

const features::Path& RuleDriver::path_for(const Polyline& route) {
  GIN_CHECK(route.size() >= 2, "RuleDriver needs a route of at least two points");
  if (route.data() != cached_data_ || route.size() != cached_size_ ||
      !same_point(route.front(), cached_front_) || !same_point(route.back(), cached_back_)) {
    path_ = features::Path(route);
    cached_data_ = route.data();
    cached_size_ = route.size();
    cached_front_ = route.front();
    cached_back_ = route.back();
  }
  return path_;
}

std::array<double, 2> RuleDriver::act(const Observation& obs, const Polyline& route) {
  const features::Path& path = path_for(route);
  const AgentState& ego = obs.frame.ego;
  const double v = std::hypot(ego.vx, ego.vy);
  const double s = obs.route_progress;

  // Steering: pure pursuit towards the path point one look-ahead distance further on.
  const double ld = options_.look_ahead_min + options_.look_ahead_time * v;
  const Vec2 target = path.point_at(std::min(s + ld, path.length()));
  const double dx = target.x - ego.x, dy = target.y - ego.y;
  const double c = std::cos(ego.yaw), si = std::sin(ego.yaw);
  const double local_x = c * dx + si * dy;
  const double local_y = -si * dx + c * dy;
  const double dist = std::max(std::hypot(local_x, local_y), 1e-3);
  const double alpha = std::atan2(local_y, local_x);
  const double delta = std::atan(2.0 * env_.wheelbase * std::sin(alpha) / dist);
  const double steer = std::clamp(delta / env_.max_steer, -1.0, 1.0);

  // Desired speed: cruise, limited by bends ahead (reachable with comfortable braking) and by
  // the distance left to the goal.
  double v_des = std::min(options_.cruise_speed, env_.max_speed);
  // Full windows only: a short window at the path's end would turn the small angle between its
  // last segments into a huge curvature.
  for (double d = 0.0; d <= options_.bend_preview && s + d + kBendWindow <= path.length();
       d += kBendSampleStep) {
    const double a = s + d;
    const double b = a + kBendWindow;
    const double turn = std::abs(features::wrap_angle(path.heading_at(b) - path.heading_at(a)));
    const double curvature = turn / (b - a);
    if (curvature < kMinCurvature) continue;
    const double v_bend = std::sqrt(options_.lateral_accel / curvature);
    v_des = std::min(v_des, std::sqrt(v_bend * v_bend + 2.0 * options_.comfort_brake * d));
  }

  // Gap keeping: the nearest point of another vehicle's box that lies in the ego's corridor
  // ahead, now (an IDM leader with its speed along the path) or, for crossing traffic, at a
  // constant-velocity predicted time the ego could also be there (a standing obstacle).
  double gap = std::numeric_limits<double>::infinity();           // to the leader now
  double crossing_gap = std::numeric_limits<double>::infinity();  // to predicted intrusions
  double leader_speed = 0.0;
  const double s_max = std::min(s + options_.scan_distance, path.length());
  const double corridor = 0.5 * ego.width + options_.corridor_margin;
  const double half_length = 0.5 * ego.length;
  for (const AgentState& other : obs.frame.agents) {
    const double oc = std::cos(other.yaw), os = std::sin(other.yaw);
    const double hl = 0.5 * other.length, hw = 0.5 * other.width;
    for (double t = 0.0; t <= options_.prediction_horizon + 1e-9; t += options_.prediction_step) {
      const Vec2 centre{other.x + other.vx * t, other.y + other.vy * t};
      const Vec2 points[5] = {centre,
                              {centre.x + hl * oc - hw * os, centre.y + hl * os + hw * oc},
                              {centre.x + hl * oc + hw * os, centre.y + hl * os - hw * oc},
                              {centre.x - hl * oc - hw * os, centre.y - hl * os + hw * oc},
                              {centre.x - hl * oc + hw * os, centre.y - hl * os - hw * oc}};
      double nearest = std::numeric_limits<double>::infinity();
      for (const Vec2& p : points) {
        // Only what is in front of the ego: vehicles behind it never block.
        if ((p.x - ego.x) * c + (p.y - ego.y) * si <= 0.0) continue;
        const features::PathProjection proj = path.project(p, s, s_max);
        if (std::abs(proj.lateral) > corridor || proj.s <= s) continue;
        nearest = std::min(nearest, proj.s - s);
      }
      if (!std::isfinite(nearest)) continue;
      if (t > 0.0) {
        // Time the ego needs to get there at full acceleration: traffic predicted there well
        // before the ego could arrive will have cleared the path by then.
        const double a = std::max(env_.max_accel, 1e-3);
        const double t_reach = (-v + std::sqrt(v * v + 2.0 * a * nearest)) / a;
        if (t_reach > t + options_.arrival_slack) continue;
      }
      const double g = nearest - half_length;
      if (t == 0.0) {
        if (g < gap) {
          gap = g;
          const double heading = path.heading_at(std::min(s + nearest, path.length()));
          leader_speed = std::max(0.0, other.vx * std::cos(heading) + other.vy * std::sin(heading));
        }
      } else {
        crossing_gap = std::min(crossing_gap, g);
      }
      break;
    }
  }
  const double a_max = env_.max_accel;
  double accel = a_max * (1.0 - std::pow(v / std::max(v_des, 0.1), kIdmExponent));
  if (std::isfinite(gap)) {
    const double dv = v - leader_speed;
    const double s_star = options_.min_gap + std::max(0.0, v * options_.time_headway +
                                                             v * dv / (2.0 * std::sqrt(
                                                                 a_max * options_.comfort_brake)));
    const double g = std::max(gap, 0.1);
    accel -= a_max * (s_star / g) * (s_star / g);
  }
  if (std::isfinite(crossing_gap)) {
    // Crossing traffic: brake to stop before its predicted path once stopping needs at least
    // half the comfortable deceleration (earlier, keep going: the prediction is renewed every
    // step); creep up to it when already slow.
    const double room = std::max(crossing_gap - options_.min_gap, 0.1);
    const double needed = v * v / (2.0 * room);
    if (needed >= kCrossingBrakeShare * options_.comfort_brake || crossing_gap < options_.min_gap)
      accel = std::min(accel, crossing_gap < options_.min_gap ? -env_.max_brake : -needed);
  }
  const double acc = accel >= 0.0 ? accel / env_.max_accel : accel / env_.max_brake;
  return {std::clamp(acc, -1.0, 1.0), steer};
}

}  // namespace gin::envs
