// Hand-computed geometry cases: boxes, SAT, CCW segments (touching, collinear, degenerate),
// polyline-box, polyline-polyline and the Eq. 8 hazard. The random property tests against Boost.Geometry live in
// geometry_oracle_test.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "gin/error.h"
#include "gin/geometry/box.h"
#include "gin/geometry/hazard.h"

namespace gg = gin::geometry;
using gin::Vec2;

namespace {
constexpr double kPi = 3.14159265358979323846;

void expect_near(Vec2 a, Vec2 b, double tol = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
}
}  // namespace

TEST(Geometry, BoxCornersCounterClockwise) {
  const auto box = gg::make_box(1.0, 2.0, 0.0, 4.0, 2.0);
  const auto k = box.corners();
  expect_near(k[0], {3.0, 3.0});  // front-left
  expect_near(k[1], {-1.0, 3.0});
  expect_near(k[2], {-1.0, 1.0});
  expect_near(k[3], {3.0, 1.0});
  // Rotated by 90 degrees: the heading points to +y, the front-left corner is at -x.
  const auto r = gg::make_box(0.0, 0.0, kPi / 2, 4.0, 2.0).corners();
  expect_near(r[0], {-1.0, 2.0});
  expect_near(r[2], {1.0, -2.0});
}

TEST(Geometry, BoxFromAgentWithMargins) {
  gin::AgentState a;
  a.x = 5;
  a.y = -1;
  a.yaw = 0.3;
  a.length = 4.0;
  a.width = 2.0;
  const auto b = gg::box_from_agent(a, 0.5, 0.25);
  EXPECT_DOUBLE_EQ(b.half_length, 2.5);
  EXPECT_DOUBLE_EQ(b.half_width, 1.25);
  EXPECT_DOUBLE_EQ(b.yaw, 0.3);
  EXPECT_THROW(gg::make_box(0, 0, 0, -1.0, 1.0), gin::Error);
}

TEST(Geometry, HazardBoxMarginScale) {
  EXPECT_DOUBLE_EQ(gg::margin_scale(0.0, 5.0), 0.01 / 5.0);
  EXPECT_DOUBLE_EQ(gg::margin_scale(2.5, 5.0), 0.5);
  EXPECT_DOUBLE_EQ(gg::margin_scale(-2.5, 5.0), 0.5);
  EXPECT_DOUBLE_EQ(gg::margin_scale(12.0, 5.0), 1.0);
  gin::AgentState a;
  a.length = 4.0;
  a.width = 2.0;
  a.vx = 3.0;
  a.vy = 4.0;  // |v| = 5: full margins
  const auto b = gg::hazard_box(a, 0.8, 0.2, 5.0);
  EXPECT_DOUBLE_EQ(b.half_length, 2.8);
  EXPECT_DOUBLE_EQ(b.half_width, 1.2);
  a.vx = 1.5;
  a.vy = 2.0;  // |v| = 2.5: half margins
  const auto h = gg::hazard_box(a, 0.8, 0.2, 5.0);
  EXPECT_DOUBLE_EQ(h.half_length, 2.4);
  EXPECT_DOUBLE_EQ(h.half_width, 1.1);
}

TEST(Geometry, BoxContains) {
  const auto box = gg::make_box(0, 0, kPi / 4, 2.0 * std::sqrt(2.0), 2.0 * std::sqrt(2.0));
  // A square of side 2 sqrt 2 turned by 45 degrees: a diamond with vertices at distance 2.
  EXPECT_TRUE(box.contains({0.0, 0.0}));
  EXPECT_TRUE(box.contains({1.9, 0.0}));
  EXPECT_FALSE(box.contains({2.1, 0.0}));
  EXPECT_FALSE(box.contains({1.1, 1.1}));
  EXPECT_TRUE(box.contains({0.9, 0.9}));
}

TEST(Geometry, SatSeparatedOnlyByTheSecondBoxAxis) {
  // Box a is axis aligned [-1, 1]^2. Box b is a long thin box turned by 45 degrees whose
  // bounding boxes overlap a's and whose projections on a's axes overlap: only b's own width
  // axis separates them. Testing only one box's axes (the reference's bug) reports overlap.
  const auto a = gg::make_box(0, 0, 0, 2, 2);
  const auto b = gg::make_box(2.0, 2.0, -kPi / 4, 6.0, 0.4);
  // b's centre is at distance 2 sqrt 2 = 2.83 along (1,1)/sqrt2 (b's width axis); a's radius on
  // that axis is sqrt 2 = 1.41 and b's is 0.2: 2.83 > 1.61, separated.
  EXPECT_FALSE(gg::boxes_overlap(a, b));
  EXPECT_FALSE(gg::boxes_overlap(b, a));
  // Projections on a's axes alone overlap (b reaches x in [2 - 2.12 - 0.14, ...]).
  const auto bb = b.corners();
  double min_x = 1e9;
  for (const auto& p : bb) min_x = std::min(min_x, p.x);
  EXPECT_LT(min_x, 1.0);
}

TEST(Geometry, SatOverlapAndTouching) {
  const auto a = gg::make_box(0, 0, 0, 2, 2);
  EXPECT_TRUE(gg::boxes_overlap(a, gg::make_box(1.5, 0.0, 0.0, 2, 2)));
  EXPECT_TRUE(gg::boxes_overlap(a, gg::make_box(2.0, 0.0, 0.0, 2, 2)));  // edges touch
  EXPECT_TRUE(gg::boxes_overlap(a, gg::make_box(2.0, 2.0, 0.0, 2, 2)));  // corners touch
  EXPECT_FALSE(gg::boxes_overlap(a, gg::make_box(2.001, 0.0, 0.0, 2, 2)));
  // A diamond whose vertex just reaches a's edge at x = 1: centre at 1 + sqrt 2.
  const double s = std::sqrt(2.0);
  EXPECT_TRUE(gg::boxes_overlap(a, gg::make_box(1.0 + s - 1e-9, 0.0, kPi / 4, 2, 2)));
  EXPECT_FALSE(gg::boxes_overlap(a, gg::make_box(1.0 + s + 1e-9, 0.0, kPi / 4, 2, 2)));
  // Containment.
  EXPECT_TRUE(gg::boxes_overlap(a, gg::make_box(0.1, 0.1, 0.7, 0.2, 0.1)));
  EXPECT_TRUE(gg::boxes_overlap(gg::make_box(0.1, 0.1, 0.7, 0.2, 0.1), a));
}

TEST(Geometry, OrientationSign) {
  EXPECT_GT(gg::orientation({0, 0}, {1, 0}, {0, 1}), 0.0);
  EXPECT_LT(gg::orientation({0, 0}, {1, 0}, {0, -1}), 0.0);
  EXPECT_EQ(gg::orientation({0, 0}, {1, 1}, {3, 3}), 0.0);
  EXPECT_DOUBLE_EQ(gg::orientation({0, 0}, {2, 0}, {0, 3}), 6.0);
}

TEST(Geometry, SegmentsProperCrossingAndDisjoint) {
  EXPECT_TRUE(gg::segments_intersect({0, 0}, {2, 2}, {0, 2}, {2, 0}));
  EXPECT_FALSE(gg::segments_intersect({0, 0}, {1, 1}, {0, 2}, {0.9, 1.1}));
  // Lines cross but the segments do not.
  EXPECT_FALSE(gg::segments_intersect({0, 0}, {1, 0}, {2, -1}, {2, 1}));
  // Parallel, not collinear.
  EXPECT_FALSE(gg::segments_intersect({0, 0}, {2, 0}, {0, 1}, {2, 1}));
}

TEST(Geometry, SegmentsTouching) {
  // End point on the other segment's interior (T junction).
  EXPECT_TRUE(gg::segments_intersect({0, 0}, {2, 0}, {1, 0}, {1, 5}));
  // Shared end points.
  EXPECT_TRUE(gg::segments_intersect({0, 0}, {1, 1}, {1, 1}, {2, 0}));
  // Just short of touching.
  EXPECT_FALSE(gg::segments_intersect({0, 0}, {2, 0}, {1, 1e-9}, {1, 5}));
}

TEST(Geometry, SegmentsCollinear) {
  EXPECT_TRUE(gg::segments_intersect({0, 0}, {2, 0}, {1, 0}, {3, 0}));     // overlap
  EXPECT_TRUE(gg::segments_intersect({0, 0}, {2, 0}, {2, 0}, {3, 0}));     // touch at an end
  EXPECT_FALSE(gg::segments_intersect({0, 0}, {2, 0}, {2.5, 0}, {3, 0}));  // gap
  EXPECT_TRUE(gg::segments_intersect({0, 0}, {4, 4}, {1, 1}, {2, 2}));     // contained, diagonal
  EXPECT_FALSE(gg::segments_intersect({0, 0}, {1, 1}, {2, 2}, {3, 3}));
}

TEST(Geometry, SegmentsDegenerate) {
  // A point on, off, and at the end of a segment.
  EXPECT_TRUE(gg::segments_intersect({1, 1}, {1, 1}, {0, 0}, {2, 2}));
  EXPECT_FALSE(gg::segments_intersect({1, 1.5}, {1, 1.5}, {0, 0}, {2, 2}));
  EXPECT_TRUE(gg::segments_intersect({0, 0}, {2, 2}, {2, 2}, {2, 2}));
  // A point collinear with the segment but beyond it.
  EXPECT_FALSE(gg::segments_intersect({3, 3}, {3, 3}, {0, 0}, {2, 2}));
  // Two points.
  EXPECT_TRUE(gg::segments_intersect({1, 2}, {1, 2}, {1, 2}, {1, 2}));
  EXPECT_FALSE(gg::segments_intersect({1, 2}, {1, 2}, {1, 2.5}, {1, 2.5}));
}

TEST(Geometry, SegmentBox) {
  const auto box = gg::make_box(0, 0, 0, 4, 2);                         // [-2, 2] x [-1, 1]
  EXPECT_TRUE(gg::segment_intersects_box({-5, 0}, {5, 0}, box));        // crosses
  EXPECT_TRUE(gg::segment_intersects_box({-0.5, 0}, {0.5, 0.2}, box));  // inside
  EXPECT_TRUE(gg::segment_intersects_box({-5, 1}, {5, 1}, box));        // along the top edge
  EXPECT_TRUE(gg::segment_intersects_box({2, 1}, {4, 3}, box));         // touches a corner
  EXPECT_FALSE(gg::segment_intersects_box({-5, 1.01}, {5, 1.01}, box));
  EXPECT_FALSE(gg::segment_intersects_box({3, 3}, {4, -3}, box));
  // Diagonal passing the corner just outside: from (1.5, 3) to (3, 0.5) is at distance > 0.
  EXPECT_FALSE(gg::segment_intersects_box({1.5, 3.0}, {3.0, 0.0 + 1.6}, box));
}

TEST(Geometry, PolylineBox) {
  const auto box = gg::make_box(10, 0, kPi / 2, 4, 2);  // x in [9, 11], y in [-2, 2]
  const gin::Polyline miss{{0, 0}, {5, 0}, {8, 3}, {8.9, 10}};
  const gin::Polyline hit_last{{0, 0}, {5, 0}, {8, 0}, {9.5, 0}};
  const gin::Polyline u_turn{{0, 3}, {12, 3}, {12, -3}, {0, -3}};  // goes around the box
  const gin::Polyline inside{{9.5, -1}, {10.5, 1}};
  EXPECT_FALSE(gg::polyline_intersects_box(miss, box));
  EXPECT_TRUE(gg::polyline_intersects_box(hit_last, box));
  EXPECT_FALSE(gg::polyline_intersects_box(u_turn, box));
  EXPECT_TRUE(gg::polyline_intersects_box(inside, box));
  EXPECT_TRUE(gg::polyline_intersects_box(gin::Polyline{{10, 0}}, box));
  EXPECT_FALSE(gg::polyline_intersects_box(gin::Polyline{{0, 0}}, box));
  EXPECT_FALSE(gg::polyline_intersects_box(gin::Polyline{}, box));
}

TEST(Geometry, PolylinesEverySegmentTested) {
  const gin::Polyline a{{0, 0}, {10, 0}, {10, 10}, {20, 10}};
  // Crosses only a's last segment.
  const gin::Polyline b{{15, 20}, {15, 12}, {15, 5}};
  // Near misses everywhere.
  const gin::Polyline c{{0, 1}, {9, 1}, {9, 11}, {20, 11}};
  EXPECT_TRUE(gg::polylines_intersect(a, b));
  EXPECT_TRUE(gg::polylines_intersect(b, a));
  EXPECT_FALSE(gg::polylines_intersect(a, c));
  // Collinear overlap of one segment pair.
  EXPECT_TRUE(gg::polylines_intersect(a, gin::Polyline{{10, 5}, {10, 15}}));
  // Very short segments and repeated points.
  const gin::Polyline tiny{{5, -1}, {5, -1}, {5, -1e-12}, {5, 0}};
  EXPECT_TRUE(gg::polylines_intersect(a, tiny));
  // One-point polylines.
  EXPECT_TRUE(gg::polylines_intersect(a, gin::Polyline{{10, 3}}));
  EXPECT_FALSE(gg::polylines_intersect(a, gin::Polyline{{10.5, 3}}));
  EXPECT_TRUE(gg::polylines_intersect(gin::Polyline{{1, 1}}, gin::Polyline{{1, 1}}));
  EXPECT_FALSE(gg::polylines_intersect(a, gin::Polyline{}));
}

// ---- Eq. 8 hazard -------------------------------------------------------------------------

namespace {
// Ego box [-2, 2] x [-1, 1] heading +x, ego path straight ahead to x = 20.
const gg::OrientedBox kEgoBox = gg::make_box(0, 0, 0, 4, 2);
const gin::Polyline kEgoPath{{0, 0}, {10, 0}, {20, 0}};
}  // namespace

TEST(GeometryHazard, EachCaseFiresAlone) {
  // 0: its box overlaps the ego box (box_box).
  // 1: far box; its path enters the ego box without touching our path (box_path).
  // 2: box across our path ahead; its path leads away from our path (path_box).
  // 3: box and path off to the side; the path crosses ours at (17, 0) (path_path).
  // 4: nothing.
  const std::vector<gg::OrientedBox> boxes{
      gg::make_box(3.0, 1.5, 0.0, 4, 2),          // x [1, 5], y [0.5, 2.5]
      gg::make_box(0.0, 30.0, -M_PI / 2, 4, 2),   // far
      gg::make_box(15.0, 0.0, M_PI / 2, 4, 2),    // x [14, 16], y [-2, 2]
      gg::make_box(17.0, 20.0, -M_PI / 2, 4, 2),  // x [16, 18], y [18, 22]
      gg::make_box(-30.0, 30.0, 0.0, 4, 2)};
  const std::vector<gin::Polyline> paths{{{3.0, 1.5}, {8.0, 1.5}},
                                         {{0.0, 30.0}, {0.0, 0.5}, {-0.5, 0.5}},
                                         {{15.0, 1.0}, {15.0, 5.0}},
                                         {{17.0, 20.0}, {17.0, -20.0}},
                                         {{-30.0, 30.0}, {-25.0, 30.0}}};
  const auto r = gg::hazard(kEgoBox, kEgoPath, boxes, paths);
  ASSERT_EQ(r.vehicles.size(), 5u);
  EXPECT_TRUE(r.hazard);
  const auto only = [](const gg::VehicleHazard& v, bool bb, bool bp, bool pb, bool pp) {
    return v.box_box == bb && v.box_path == bp && v.path_box == pb && v.path_path == pp;
  };
  EXPECT_TRUE(r.vehicles[0].box_box);
  EXPECT_TRUE(only(r.vehicles[1], false, true, false, false));
  EXPECT_TRUE(only(r.vehicles[2], false, false, true, false));
  EXPECT_TRUE(only(r.vehicles[3], false, false, false, true));
  EXPECT_TRUE(only(r.vehicles[4], false, false, false, false));
  EXPECT_FALSE(r.vehicles[4].any());
}

TEST(GeometryHazard, NoHazardAndEveryVehicleChecked) {
  // The reference overwrote the ego box with the last vehicle's: a scene whose last vehicle
  // would "collide" with itself must stay hazard-free here.
  std::vector<gg::OrientedBox> boxes{gg::make_box(0, 10, 0, 4, 2), gg::make_box(0, -10, 0, 4, 2)};
  std::vector<gin::Polyline> paths{{{0, 10}, {20, 10}}, {{0, -10}, {20, -10}}};
  const auto r = gg::hazard(kEgoBox, kEgoPath, boxes, paths);
  EXPECT_FALSE(r.hazard);
  for (const auto& v : r.vehicles) EXPECT_FALSE(v.any());
  // Only the second of three vehicles is hazardous: it is found and reported at index 1.
  boxes.insert(boxes.begin() + 1, gg::make_box(12, 0, 0, 4, 2));
  paths.insert(paths.begin() + 1, gin::Polyline{{12, 0}, {14, 0}});
  const auto r2 = gg::hazard(kEgoBox, kEgoPath, boxes, paths);
  EXPECT_TRUE(r2.hazard);
  EXPECT_FALSE(r2.vehicles[0].any());
  EXPECT_TRUE(r2.vehicles[1].path_box);
  EXPECT_TRUE(r2.vehicles[1].path_path);
  EXPECT_FALSE(r2.vehicles[1].box_box);
  EXPECT_FALSE(r2.vehicles[2].any());
}

TEST(GeometryHazard, BoxesOnlyAndSizeMismatch) {
  std::vector<gg::OrientedBox> boxes{gg::make_box(3.9, 0, 0, 4, 2), gg::make_box(4.1, 0, 0, 4, 2)};
  const auto r = gg::hazard(kEgoBox, gin::Polyline{}, boxes, {});
  EXPECT_TRUE(r.hazard);
  EXPECT_TRUE(r.vehicles[0].box_box);
  EXPECT_FALSE(r.vehicles[1].box_box);
  std::vector<gin::Polyline> one{{{0, 0}}};
  EXPECT_THROW(gg::hazard(kEgoBox, kEgoPath, boxes, one), gin::Error);
  // Reuse of the result storage.
  gg::HazardResult out;
  gg::hazard_into(kEgoBox, kEgoPath, boxes, {}, out);
  gg::hazard_into(kEgoBox, gin::Polyline{}, {boxes[1]}, {}, out);  // box 1 only touches our path
  ASSERT_EQ(out.vehicles.size(), 1u);
  EXPECT_FALSE(out.hazard);
}
