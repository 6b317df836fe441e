#include <gtest/gtest.h>

#include <cmath>

#include "envs/ego_model.h"
#include "gin/error.h"

namespace {

using gin::envs::EgoModelOptions;
using gin::envs::EgoState;
using gin::envs::step_ego;

TEST(EgoModel, AcceleratesStraightAndCapsSpeed) {
  EgoModelOptions o;
  EgoState s;
  s = step_ego(s, {1.0, 0.0}, o, 0.1);
  EXPECT_NEAR(s.speed, 0.3, 1e-12);          // 3 m/s^2 for 0.1 s
  EXPECT_NEAR(s.x, 0.5 * 0.3 * 0.1, 1e-12);  // mid-step speed
  EXPECT_DOUBLE_EQ(s.y, 0.0);
  for (int k = 0; k < 200; ++k) s = step_ego(s, {2.0, 0.0}, o, 0.1);  // clipped to +1
  EXPECT_DOUBLE_EQ(s.speed, o.max_speed);
}

TEST(EgoModel, BrakesToRestWithoutReversing) {
  EgoModelOptions o;
  EgoState s;
  s.speed = 1.0;
  s = step_ego(s, {-1.0, 0.0}, o, 0.1);
  EXPECT_NEAR(s.speed, 0.4, 1e-12);  // 6 m/s^2
  s = step_ego(s, {-1.0, 0.0}, o, 0.1);
  EXPECT_DOUBLE_EQ(s.speed, 0.0);
  const double x = s.x;
  s = step_ego(s, {-1.0, 0.0}, o, 0.1);
  EXPECT_DOUBLE_EQ(s.x, x);
}

TEST(EgoModel, PositiveSteerTurnsLeft) {
  EgoModelOptions o;
  EgoState s;
  s.speed = 5.0;
  s = step_ego(s, {0.0, 1.0}, o, 0.1);
  EXPECT_NEAR(s.yaw_rate, 5.0 * std::tan(o.max_steer) / o.wheelbase, 1e-12);
  EXPECT_GT(s.yaw, 0.0);
  EXPECT_GT(s.y, 0.0);
  const auto a = gin::envs::ego_agent_state(s, 4.5, 1.8);
  EXPECT_EQ(a.id, 0);
  EXPECT_NEAR(std::hypot(a.vx, a.vy), 5.0, 1e-12);
  // Centripetal acceleration points left of the heading.
  EXPECT_GT(-std::sin(s.yaw) * a.ax + std::cos(s.yaw) * a.ay, 0.0);
  EXPECT_THROW(step_ego(s, {std::nan(""), 0.0}, o, 0.1), gin::Error);
}

}  // namespace
