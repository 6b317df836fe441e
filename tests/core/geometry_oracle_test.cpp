// Property tests of gin/geometry against Boost.Geometry as an independent oracle: random
// box-box, segment-segment, polyline-box and polyline-polyline cases. Boost is used here only.
//
// Agreement is required except in near-touching cases, and each disagreement must be shown to
// be one: for boxes, growing the boxes by 1e-7 must make ours report an intersection and
// shrinking them by 1e-7 must make it report none; for segments, some orientation must be
// within 1e-9 (relative) of collinear. Integer-grid cases (segments, and axis-aligned boxes
// with integer extents, possibly zero: exact in double arithmetic, rich in collinear,
// touching and zero-length cases) must agree exactly.
#include <gtest/gtest.h>

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/linestring.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/geometries/segment.hpp>
#include <cmath>
#include <iostream>
#include <random>

#include "gin/geometry/box.h"

namespace bg = boost::geometry;
namespace gg = gin::geometry;
using gin::Vec2;

namespace {
using BPoint = bg::model::d2::point_xy<double>;
using BPolygon = bg::model::polygon<BPoint, /*ClockWise=*/false, /*Closed=*/true>;
using BSegment = bg::model::segment<BPoint>;
using BLine = bg::model::linestring<BPoint>;

constexpr int kCases = 100000;
constexpr double kTouchTolerance = 1e-7;

BPolygon to_boost(const gg::OrientedBox& b) {
  BPolygon p;
  for (const Vec2& c : b.corners()) bg::append(p.outer(), BPoint(c.x, c.y));
  const Vec2 first = b.corners()[0];
  bg::append(p.outer(), BPoint(first.x, first.y));
  return p;
}

BLine to_boost(const gin::Polyline& line) {
  BLine l;
  for (const Vec2& p : line) bg::append(l, BPoint(p.x, p.y));
  return l;
}

gg::OrientedBox grown(gg::OrientedBox b, double by) {
  b.half_length = std::max(0.0, b.half_length + by);
  b.half_width = std::max(0.0, b.half_width + by);
  return b;
}

struct Rng {
  std::mt19937_64 engine;
  explicit Rng(std::uint64_t seed) : engine(seed) {}
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(engine);
  }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(engine); }
  gg::OrientedBox box(double spread) {
    return gg::make_box(uniform(-spread, spread), uniform(-spread, spread), uniform(-M_PI, M_PI),
                        uniform(0.4, 8.0), uniform(0.4, 3.0));
  }
  /// Axis-aligned box with integer centre and half extents: every test on it is exact in
  /// double arithmetic, so touching cases must agree exactly.
  gg::OrientedBox grid_box() {
    return gg::make_box(integer(-3, 3), integer(-3, 3), 0.0, 2 * integer(0, 3), 2 * integer(0, 2));
  }
  /// A grid box when `grid`, else box(spread): the two kinds of case the box tests draw.
  gg::OrientedBox box_case(bool grid, double spread) { return grid ? grid_box() : box(spread); }
  gin::Polyline grid_walk(int points) {
    gin::Polyline line;
    for (int i = 0; i < points; ++i)
      line.push_back({double(integer(-5, 5)), double(integer(-5, 5))});
    return line;
  }
  gin::Polyline walk(int points, double spread, double step) {
    gin::Polyline line;
    Vec2 p{uniform(-spread, spread), uniform(-spread, spread)};
    double heading = uniform(-M_PI, M_PI);
    for (int i = 0; i < points; ++i) {
      line.push_back(p);
      heading += uniform(-1.5, 1.5);
      const double s = uniform(0.0, step);
      p = {p.x + s * std::cos(heading), p.y + s * std::sin(heading)};
    }
    return line;
  }
};

/// Smallest |orientation| of the four segment tests, relative to the squared length scale.
double near_collinearity(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double scale = 1.0 + std::max({std::abs(a.x), std::abs(a.y), std::abs(b.x), std::abs(b.y),
                                       std::abs(c.x), std::abs(c.y), std::abs(d.x), std::abs(d.y)});
  const double m =
      std::min({std::abs(gg::orientation(a, b, c)), std::abs(gg::orientation(a, b, d)),
                std::abs(gg::orientation(c, d, a)), std::abs(gg::orientation(c, d, b))});
  return m / (scale * scale);
}

/// Prints and checks a test's outcome: the sample hits between a fifth and four fifths of its
/// cases (both outcomes are exercised) and disagrees with Boost in at most 10 (near-touching).
void expect_agreement(int hits, int disagreements) {
  std::cout << "  " << hits << " intersecting of " << kCases << ", " << disagreements
            << " near-touching disagreements\n";
  EXPECT_GT(hits, kCases / 5);
  EXPECT_LT(hits, kCases * 4 / 5);
  EXPECT_LE(disagreements, 10);
}

/// Prints and checks that more than 100 exactly touching grid cases were among those agreed on.
void expect_touching_exercised(int touching) {
  std::cout << "  " << touching << " exactly touching grid cases agreed\n";
  EXPECT_GT(touching, 100);
}

/// The count of a box test's cases: Boost's hits, our disagreements, exactly touching cases.
struct BoxTally {
  int hits = 0, disagreements = 0, touching = 0;

  /// Counts case k. ours(d): our test with the box(es) grown by d m (0: as drawn); theirs:
  /// Boost's. An exact grid case must agree, any other case agree or be near-touching (ours
  /// meets at +kTouchTolerance and misses at -kTouchTolerance). False (a test failure) else.
  template <class Ours>
  bool count(int k, bool grid, const Ours& ours, bool theirs) {
    const bool mine = ours(0.0);
    touching += grid && mine && !ours(-kTouchTolerance);
    hits += theirs;
    if (mine == theirs) return true;
    ++disagreements;
    if (!grid && ours(kTouchTolerance) && !ours(-kTouchTolerance)) return true;
    ADD_FAILURE() << (grid ? "exact grid case " : "case ") << k << ": ours " << mine << ", boost "
                  << theirs;
    return false;
  }
  void expect_exercised() const {
    expect_agreement(hits, disagreements);
    expect_touching_exercised(touching);
  }
};
}  // namespace

TEST(GeometryOracle, BoxBoxAgreesWithBoostOn100kCases) {
  Rng rng(20261212);
  BoxTally tally;
  for (int k = 0; k < kCases; ++k) {
    const bool grid = k % 4 == 0;
    const auto a = rng.box_case(grid, 4.0);
    const auto b = rng.box_case(grid, 4.0);
    const auto ours = [&](double d) { return gg::boxes_overlap(grown(a, d), grown(b, d)); };
    ASSERT_TRUE(tally.count(k, grid, ours, bg::intersects(to_boost(a), to_boost(b))));
    ASSERT_EQ(gg::boxes_overlap(a, b), gg::boxes_overlap(b, a)) << "asymmetric at case " << k;
  }
  tally.expect_exercised();
}

TEST(GeometryOracle, SegmentSegmentAgreesWithBoostOn100kCases) {
  Rng rng(7);
  int hits = 0, disagreements = 0, degenerate = 0;
  for (int k = 0; k < kCases; ++k) {
    Vec2 p[4];
    const bool grid = k % 2 == 0;
    for (Vec2& q : p)
      q = grid ? Vec2{double(rng.integer(-3, 3)), double(rng.integer(-3, 3))}
               : Vec2{rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)};
    const bool ours = gg::segments_intersect(p[0], p[1], p[2], p[3]);
    const bool theirs = bg::intersects(BSegment(BPoint(p[0].x, p[0].y), BPoint(p[1].x, p[1].y)),
                                       BSegment(BPoint(p[2].x, p[2].y), BPoint(p[3].x, p[3].y)));
    hits += theirs;
    const bool zero_length =
        (p[0].x == p[1].x && p[0].y == p[1].y) || (p[2].x == p[3].x && p[2].y == p[3].y);
    degenerate += zero_length;
    if (ours != theirs) {
      ++disagreements;
      ASSERT_FALSE(grid) << "integer-grid case " << k << " (" << p[0].x << "," << p[0].y << ")-("
                         << p[1].x << "," << p[1].y << ") vs (" << p[2].x << "," << p[2].y << ")-("
                         << p[3].x << "," << p[3].y << "): ours " << ours << ", boost " << theirs;
      ASSERT_LT(near_collinearity(p[0], p[1], p[2], p[3]), 1e-9) << "case " << k;
    }
    ASSERT_EQ(ours, gg::segments_intersect(p[2], p[3], p[0], p[1])) << "asymmetric at case " << k;
  }
  expect_agreement(hits, disagreements);
  EXPECT_GT(degenerate, 1000);  // zero-length segments are exercised
}

TEST(GeometryOracle, PolylineBoxAgreesWithBoostOn100kCases) {
  Rng rng(99);
  BoxTally tally;
  for (int k = 0; k < kCases; ++k) {
    const bool grid = k % 4 == 0;
    const auto box = rng.box_case(grid, 2.0);
    const auto line =
        grid ? rng.grid_walk(rng.integer(2, 4)) : rng.walk(rng.integer(2, 10), 5.0, 3.0);
    const auto ours = [&](double d) { return gg::polyline_intersects_box(line, grown(box, d)); };
    ASSERT_TRUE(tally.count(k, grid, ours, bg::intersects(to_boost(line), to_boost(box))));
  }
  tally.expect_exercised();
}

TEST(GeometryOracle, PolylinePolylineAgreesWithBoostOn100kCases) {
  Rng rng(4242);
  int hits = 0, disagreements = 0;
  for (int k = 0; k < kCases; ++k) {
    const auto a = rng.walk(rng.integer(2, 8), 2.0, 4.0);
    const auto b = rng.walk(rng.integer(2, 8), 2.0, 4.0);
    const bool ours = gg::polylines_intersect(a, b);
    const bool theirs = bg::intersects(to_boost(a), to_boost(b));
    hits += theirs;
    if (ours != theirs) {
      ++disagreements;
      double closest = 1e300;
      for (std::size_t i = 0; i + 1 < a.size(); ++i)
        for (std::size_t j = 0; j + 1 < b.size(); ++j)
          closest = std::min(closest, near_collinearity(a[i], a[i + 1], b[j], b[j + 1]));
      ASSERT_LT(closest, 1e-9) << "case " << k << ": ours " << ours << ", boost " << theirs;
    }
  }
  expect_agreement(hits, disagreements);
}
