// The route corridor and its leader (envs/route_corridor.h) and the leader block built from it
// (gin/features/path_tracking.h), on hand-made scenes (no SUMO).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "envs/route_corridor.h"
#include "gin/features/path_tracking.h"
#include "tests/fixtures/scene_builders.h"

namespace {

using gin::AgentState;
using gin::Frame;
using gin::envs::find_route_leader;
using gin::envs::RouteCorridor;
namespace gf = gin::features;

AgentState vehicle(std::int64_t id, double x, double y, double vx = 0.0) {
  AgentState a = gin_test::vehicle_at(id, x, y);
  a.vx = vx;
  a.length = 5.0;
  return a;
}

/// An eastbound straight route along y = 0; the ego at x = 10 (length 4.5, width 1.8).
struct Scene {
  gf::Path path{gin::Polyline{{0.0, 0.0}, {200.0, 0.0}}};
  Frame frame;
  Scene() {
    frame.ego = vehicle(0, 10.0, 0.0, 8.0);
    frame.ego.length = 4.5;
  }
  RouteCorridor corridor() const { return RouteCorridor(path, frame.ego, 10.0, 40.0, 1.5); }
};

TEST(RouteCorridor, TheLeaderIsTheNearestVehicleInTheCorridorAhead) {
  Scene s;
  s.frame.agents = {vehicle(1, 40.0, 0.2, 3.0),   // in the lane, 30 m ahead (centre)
                    vehicle(2, 25.0, 3.5, 8.0),   // beside, in the next lane
                    vehicle(3, 2.0, 0.0, 9.0),    // behind
                    vehicle(4, 60.0, 0.0, 0.0)};  // in the lane, farther
  const auto leader = find_route_leader(s.corridor(), s.frame);
  ASSERT_TRUE(leader.present());
  EXPECT_EQ(leader.id, 1);
  // Its rear (x 37.5) minus the ego's front (x 12.25).
  EXPECT_NEAR(leader.gap, 25.25, 1e-9);
  EXPECT_NEAR(leader.speed, 3.0, 1e-12);
}

TEST(RouteCorridor, NothingAheadWithinTheScanDistanceIsNoLeader) {
  Scene s;
  s.frame.agents = {vehicle(1, 30.0, 3.5), vehicle(2, 5.0, 0.0)};  // beside, behind
  EXPECT_FALSE(find_route_leader(s.corridor(), s.frame).present());
  // A vehicle farther than the leader block's range is no leader in the block.
  s.frame.agents = {vehicle(3, 60.0, 0.0)};  // rear at 57.5: 45.25 m from the ego's front
  const auto far = find_route_leader(s.corridor(), s.frame);
  EXPECT_EQ(gf::leader_features(far.gap, 8.0, far.speed, 100.0).present, 0.0);
  const gf::LeaderFeatures f = gf::leader_features(std::numeric_limits<double>::infinity(), 8.0,
                                                   0.0, std::numeric_limits<double>::infinity());
  EXPECT_EQ(f.present, 0.0);
  EXPECT_EQ(f.gap, gf::kLeaderRange);
  EXPECT_EQ(f.closing, 0.0);
  EXPECT_EQ(f.inverse_ttc, 0.0);
  EXPECT_EQ(f.junction, gf::kJunctionRange);
}

TEST(LeaderFeatures, ClosingSpeedAndInverseTimeToCollision) {
  // 20 m to a standing vehicle at 8 m/s: closing 8, 1/TTC 0.4; to one moving away faster: no
  // collision course (1/TTC 0); a touching gap clips at kMaxInverseTtc.
  const gf::LeaderFeatures standing = gf::leader_features(20.0, 8.0, 0.0, 35.0);
  EXPECT_EQ(standing.present, 1.0);
  EXPECT_DOUBLE_EQ(standing.gap, 20.0);
  EXPECT_DOUBLE_EQ(standing.closing, 8.0);
  EXPECT_DOUBLE_EQ(standing.inverse_ttc, 0.4);
  EXPECT_DOUBLE_EQ(standing.junction, 35.0);
  const gf::LeaderFeatures away = gf::leader_features(20.0, 8.0, 10.0, 0.0);
  EXPECT_DOUBLE_EQ(away.closing, -2.0);
  EXPECT_EQ(away.inverse_ttc, 0.0);
  EXPECT_EQ(gf::leader_features(0.0, 5.0, 0.0, 0.0).inverse_ttc, gf::kMaxInverseTtc);
  EXPECT_EQ(gf::leader_features(-0.5, 5.0, 0.0, 0.0).gap, 0.0);
}

TEST(RouteCorridor, DistanceToTheNextJunction) {
  const gin::envs::PathSpans junctions = {{50.0, 60.0}, {150.0, 162.0}};
  EXPECT_DOUBLE_EQ(gin::envs::distance_to_junction(junctions, 12.25), 37.75);
  EXPECT_DOUBLE_EQ(gin::envs::distance_to_junction(junctions, 55.0), 0.0);   // inside
  EXPECT_DOUBLE_EQ(gin::envs::distance_to_junction(junctions, 60.0), 90.0);  // just left one
  EXPECT_TRUE(std::isinf(gin::envs::distance_to_junction(junctions, 170.0)));
}

}  // namespace
