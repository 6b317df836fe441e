#include "envs/ego_model.h"

#include <algorithm>
#include <cmath>

#include "gin/error.h"
#include "gin/features/path_tracking.h"

namespace gin::envs {

EgoState step_ego(const EgoState& s, const std::array<double, 2>& action, const EgoModelOptions& o,
                  double dt) {
  GIN_CHECK(std::isfinite(action[0]) && std::isfinite(action[1]),
            "action is not finite: [" << action[0] << ", " << action[1] << "]");
  const double acc_cmd = std::clamp(action[0], -1.0, 1.0);
  const double steer_cmd = std::clamp(action[1], -1.0, 1.0);
  EgoState n = s;
  const double accel = acc_cmd >= 0.0 ? acc_cmd * o.max_accel : acc_cmd * o.max_brake;
  n.speed = std::clamp(s.speed + accel * dt, 0.0, o.max_speed);
  n.accel = (n.speed - s.speed) / dt;
  n.steer = steer_cmd * o.max_steer;
  const double v_mid = 0.5 * (s.speed + n.speed);
  n.yaw_rate = v_mid * std::tan(n.steer) / o.wheelbase;
  const double yaw_end = s.yaw + n.yaw_rate * dt;
  const double yaw_mid = 0.5 * (s.yaw + yaw_end);
  n.yaw = features::wrap_angle(yaw_end);
  n.x = s.x + v_mid * std::cos(yaw_mid) * dt;
  n.y = s.y + v_mid * std::sin(yaw_mid) * dt;
  return n;
}

AgentState ego_agent_state(const EgoState& s, double length, double width) {
  AgentState a;
  a.id = 0;
  a.x = s.x;
  a.y = s.y;
  a.yaw = s.yaw;
  const double c = std::cos(s.yaw), si = std::sin(s.yaw);
  a.vx = s.speed * c;
  a.vy = s.speed * si;
  // Longitudinal acceleration along the heading plus the centripetal term to the left.
  const double centripetal = s.speed * s.yaw_rate;
  a.ax = s.accel * c - centripetal * si;
  a.ay = s.accel * si + centripetal * c;
  a.yaw_rate = s.yaw_rate;
  a.length = length;
  a.width = width;
  return a;
}

}  // namespace gin::envs
