#pragma once
/// The ego's kinematic bicycle model (reference point: the vehicle centre).
#include <array>

#include "gin/scene.h"

namespace gin::envs {

struct EgoModelOptions {
  double max_accel = 3.0;   ///< m/s^2 at acc = +1
  double max_brake = 6.0;   ///< m/s^2 at acc = -1
  double max_steer = 0.5;   ///< rad at steer = +-1
  double max_speed = 15.0;  ///< m/s; the model never reverses
  double wheelbase = 2.7;   ///< m
};

/// State of the ego model.
struct EgoState {
  double x = 0.0, y = 0.0;  ///< m, centre
  double yaw = 0.0;         ///< rad, counter-clockwise from +x
  double speed = 0.0;       ///< m/s, >= 0
  double accel = 0.0;       ///< m/s^2 applied in the last step (longitudinal)
  double yaw_rate = 0.0;    ///< rad/s of the last step
  double steer = 0.0;       ///< rad, front wheel angle of the last step
};

/// action [acc, steer] in [-1, 1]^2 (clipped): acc >= 0 accelerates with max_accel * acc,
/// acc < 0 brakes with max_brake * |acc|; steer is the front wheel angle max_steer * steer
/// (> 0 turns left). Semi-implicit Euler over dt: speed first (clamped to [0, max_speed]),
/// then yaw with yaw_rate = v tan(delta) / wheelbase, then position with the mid-step heading.
EgoState step_ego(const EgoState& state, const std::array<double, 2>& action,
                  const EgoModelOptions& options, double dt);

/// The ego as an AgentState (id 0), world-frame velocities and accelerations (the latter
/// including the centripetal part v * yaw_rate).
AgentState ego_agent_state(const EgoState& state, double length, double width);

}  // namespace gin::envs
