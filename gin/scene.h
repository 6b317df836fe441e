#pragma once
/// Plain scene types shared by the environment, the features and the replay buffer.
///
/// World coordinates in metres, yaw in radians counter-clockwise from +x (right-hand rule),
/// velocities and accelerations in the world frame. SUMO's compass angle is converted at the
/// envs/ boundary only.
#include <cstdint>
#include <vector>

namespace gin {

/// A 2-D point or vector in metres.
struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

/// A polyline (global path, lane shape or predicted trajectory), in order of travel.
using Polyline = std::vector<Vec2>;

/// One vehicle at one instant.
struct AgentState {
  std::int64_t id = -1;   ///< stable id within an episode; the ego has id 0
  double x = 0.0;         ///< m
  double y = 0.0;         ///< m
  double yaw = 0.0;       ///< rad, counter-clockwise from +x
  double vx = 0.0;        ///< m/s, world frame
  double vy = 0.0;        ///< m/s, world frame
  double ax = 0.0;        ///< m/s^2, world frame
  double ay = 0.0;        ///< m/s^2, world frame
  double yaw_rate = 0.0;  ///< rad/s
  double length = 4.5;    ///< m
  double width = 1.8;     ///< m
};

/// What the ego senses at one step: itself and every vehicle within the sensor range.
struct Frame {
  double time = 0.0;               ///< s since the episode started
  AgentState ego;                  ///< the controlled vehicle (id 0)
  std::vector<AgentState> agents;  ///< other vehicles, any order
};

}  // namespace gin
