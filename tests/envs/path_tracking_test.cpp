#include <gtest/gtest.h>

#include <cmath>

#include "gin/error.h"
#include "gin/features/path_tracking.h"

namespace {

using gin::Polyline;
using gin::Vec2;
using gin::features::Path;
using gin::features::path_tracking_features;
using gin::features::PathTracker;
using gin::features::wrap_angle;

constexpr double kPi = 3.14159265358979323846;

/// A quarter circle of radius r turning left (counter-clockwise), centred at (0, r), starting at
/// the origin heading +x, then a straight continuation heading +y.
Polyline left_bend(double r, int pieces) {
  Polyline p;
  for (int k = 0; k <= pieces; ++k) {
    const double a = -kPi / 2 + (kPi / 2) * k / pieces;
    p.push_back({r * std::cos(a), r + r * std::sin(a)});
  }
  p.push_back({r, r + 50.0});
  return p;
}

TEST(PathTracking, WrapAngle) {
  EXPECT_NEAR(wrap_angle(0.0), 0.0, 1e-12);
  EXPECT_NEAR(wrap_angle(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(-3 * kPi / 2), kPi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(-kPi), kPi, 1e-12);
}

TEST(PathTracking, PathNeedsTwoDistinctPoints) {
  EXPECT_THROW(Path(Polyline{{1, 1}, {1, 1}}), gin::Error);
  const Path p(Polyline{{0, 0}, {0, 0}, {3, 4}});
  EXPECT_EQ(p.points().size(), 2u);
  EXPECT_DOUBLE_EQ(p.length(), 5.0);
}

TEST(PathTracking, StraightSigns) {
  const Path path(Polyline{{0, 0}, {10, 0}, {100, 0}});
  // Left of the path (+y for a path along +x), pointing 0.2 rad to the left.
  const Vec2 pos{20.0, 1.5};
  const auto proj = path.project(pos);
  EXPECT_NEAR(proj.s, 20.0, 1e-12);
  EXPECT_NEAR(proj.lateral, 1.5, 1e-12);
  const auto f = path_tracking_features(path, proj, pos, 0.2, 7.0, 5.0);
  EXPECT_DOUBLE_EQ(f.speed, 7.0);
  EXPECT_NEAR(f.lateral_error, 1.5, 1e-12);
  EXPECT_NEAR(f.heading_error, 0.2, 1e-12);
  // Straight: the look-ahead errors equal the current ones.
  EXPECT_NEAR(f.lateral_error_ahead, 1.5, 1e-12);
  EXPECT_NEAR(f.heading_error_ahead, 0.2, 1e-12);
  // Right of the path, pointing right.
  const Vec2 right{50.0, -0.7};
  const auto fr = path_tracking_features(path, path.project(right), right, -0.1, 3.0, 5.0);
  EXPECT_NEAR(fr.lateral_error, -0.7, 1e-12);
  EXPECT_NEAR(fr.heading_error, -0.1, 1e-12);
  const auto arr = fr.to_array();
  EXPECT_DOUBLE_EQ(arr[0], 3.0);
  EXPECT_DOUBLE_EQ(arr[1], fr.lateral_error);
  EXPECT_DOUBLE_EQ(arr[4], fr.heading_error_ahead);
}

TEST(PathTracking, CurvedSignsAndLookAhead) {
  const double r = 20.0;
  const Path path(left_bend(r, 90));
  // On the arc at angle 45 degrees: inside of the bend (towards the centre) is left.
  const double a = -kPi / 4;
  const double s_true = r * (kPi / 4);
  const Vec2 on{r * std::cos(a), r + r * std::sin(a)};
  const Vec2 inside{on.x + 1.0 * (0 - on.x) / r, on.y + 1.0 * (r - on.y) / r};
  const double tangent_yaw = kPi / 4;
  const auto proj = path.project(inside);
  EXPECT_NEAR(proj.s, s_true, 0.05);
  EXPECT_NEAR(proj.lateral, 1.0, 0.01);
  const auto f = path_tracking_features(path, proj, inside, tangent_yaw, 5.0, 5.0);
  EXPECT_NEAR(f.heading_error, 0.0, 0.02);
  // Ahead, the path has turned further left: heading error ahead is negative, about -5/r rad.
  EXPECT_NEAR(f.heading_error_ahead, -5.0 / r, 0.03);
  EXPECT_LT(f.heading_error_ahead, 0.0);
  // Outside of the bend is right: negative lateral error.
  const Vec2 outside{on.x - 1.0 * (0 - on.x) / r, on.y - 1.0 * (r - on.y) / r};
  EXPECT_NEAR(path.project(outside).lateral, -1.0, 0.01);
  // A right bend (mirror image) flips the look-ahead heading sign.
  Polyline mirrored = left_bend(r, 90);
  for (Vec2& p : mirrored) p.y = -p.y;
  const Path right_path(mirrored);
  const Vec2 m{inside.x, -inside.y};
  const auto fm =
      path_tracking_features(right_path, right_path.project(m), m, -tangent_yaw, 5.0, 5.0);
  EXPECT_NEAR(fm.lateral_error, -1.0, 0.01);
  EXPECT_GT(fm.heading_error_ahead, 0.0);
}

TEST(PathTracking, BeyondTheEndsExtendsStraight) {
  const Path path(Polyline{{0, 0}, {10, 0}});
  const Vec2 past{14.0, 2.0};
  const auto proj = path.project(past);
  EXPECT_DOUBLE_EQ(proj.s, 10.0);
  EXPECT_NEAR(proj.lateral, 2.0, 1e-12);  // distance from the extended line, not the end point
  EXPECT_NEAR(path.point_at(12.0).x, 12.0, 1e-12);
  const auto f = path_tracking_features(path, proj, past, 0.0, 1.0, 5.0);
  EXPECT_NEAR(f.lateral_error_ahead, 2.0, 1e-12);
}

TEST(PathTracking, TrackerDoesNotJumpAcrossALoop) {
  // A U-shaped path whose two legs are 4 m apart: points slightly closer to the second leg,
  // tracked from the first leg, stay on the first leg.
  const Path path(Polyline{{0, 0}, {50, 0}, {50, 4}, {0, 4}});
  PathTracker tracker(path);
  tracker.reset({1.0, 0.5});
  EXPECT_NEAR(tracker.last().s, 1.0, 1e-12);
  for (double x = 2.0; x <= 10.0; x += 1.0) tracker.update({x, 2.1});
  EXPECT_NEAR(tracker.last().s, 10.0, 1e-9);
  EXPECT_NEAR(tracker.last().lateral, 2.1, 1e-9);
  // The global projection of the same point picks the other leg (it is closer).
  EXPECT_GT(path.project({10.0, 2.1}).s, 54.0);
}

}  // namespace
