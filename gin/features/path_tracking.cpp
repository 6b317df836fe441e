#include "gin/features/path_tracking.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gin/error.h"

namespace gin::features {
namespace {

constexpr double kDuplicatePointDistance = 1e-9;  // m: points closer than this are one point
constexpr double kPi = 3.14159265358979323846;

double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

}  // namespace

double wrap_angle(double angle) {
  angle = std::fmod(angle + kPi, 2.0 * kPi);
  if (angle <= 0.0) angle += 2.0 * kPi;
  return angle - kPi;
}

Path::Path(const Polyline& points) {
  points_.reserve(points.size());
  for (const Vec2& p : points) {
    GIN_CHECK(std::isfinite(p.x) && std::isfinite(p.y), "path point is not finite");
    if (!points_.empty() &&
        std::hypot(p.x - points_.back().x, p.y - points_.back().y) <= kDuplicatePointDistance)
      continue;
    points_.push_back(p);
  }
  GIN_CHECK(points_.size() >= 2,
            "a path needs at least two distinct points, got " << points_.size());
  arc_.resize(points_.size());
  arc_[0] = 0.0;
  for (std::size_t i = 1; i < points_.size(); ++i)
    arc_[i] =
        arc_[i - 1] + std::hypot(points_[i].x - points_[i - 1].x, points_[i].y - points_[i - 1].y);
}

std::size_t Path::segment_at(double s) const {
  GIN_CHECK(!empty(), "empty path");
  const auto it = std::upper_bound(arc_.begin(), arc_.end(), s);
  const std::ptrdiff_t idx = (it - arc_.begin()) - 1;
  return static_cast<std::size_t>(
      std::clamp<std::ptrdiff_t>(idx, 0, static_cast<std::ptrdiff_t>(points_.size()) - 2));
}

Vec2 Path::point_at(double s) const {
  const std::size_t i = segment_at(s);
  const Vec2 a = points_[i];
  const Vec2 b = points_[i + 1];
  const double seg = arc_[i + 1] - arc_[i];
  const double t = (s - arc_[i]) / seg;  // unclamped: extends the end segments
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
}

double Path::heading_at(double s) const {
  const std::size_t i = segment_at(s);
  return std::atan2(points_[i + 1].y - points_[i].y, points_[i + 1].x - points_[i].x);
}

PathProjection Path::project_segments(Vec2 p, std::size_t first, std::size_t last) const {
  PathProjection best;
  double best_d2 = std::numeric_limits<double>::infinity();
  double best_t = 0.0;
  for (std::size_t i = first; i <= last; ++i) {
    const Vec2 a = points_[i];
    const Vec2 d{points_[i + 1].x - a.x, points_[i + 1].y - a.y};
    const double seg2 = d.x * d.x + d.y * d.y;
    const double t = std::clamp(((p.x - a.x) * d.x + (p.y - a.y) * d.y) / seg2, 0.0, 1.0);
    const Vec2 q{a.x + t * d.x, a.y + t * d.y};
    const double d2 = (p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y);
    if (d2 < best_d2) {
      best_d2 = d2;
      best_t = t;
      best.segment = i;
      best.point = q;
      best.s = arc_[i] + t * std::sqrt(seg2);
    }
  }
  const std::size_t i = best.segment;
  const Vec2 a = points_[i];
  const Vec2 d{points_[i + 1].x - a.x, points_[i + 1].y - a.y};
  const double seg = std::hypot(d.x, d.y);
  const Vec2 tangent{d.x / seg, d.y / seg};
  best.heading = std::atan2(d.y, d.x);
  const bool before_start = (i == 0 && best_t <= 0.0);
  const bool after_end = (i + 2 == points_.size() && best_t >= 1.0);
  const Vec2 rel{p.x - best.point.x, p.y - best.point.y};
  if (before_start || after_end) {
    // Beyond an end the path continues straight: the error is the distance from that line.
    best.lateral = cross(tangent, rel);
  } else {
    const double side = cross(tangent, rel);
    const double dist = std::sqrt(best_d2);
    best.lateral = side >= 0.0 ? dist : -dist;
    if (side == 0.0 && dist > 0.0) {
      // Exactly on the extension of the segment past a vertex: take the neighbour's side.
      const std::size_t j = best_t >= 1.0 ? i + 1 : (i > 0 ? i - 1 : i);
      const Vec2 dj{points_[j + 1].x - points_[j].x, points_[j + 1].y - points_[j].y};
      best.lateral = cross(dj, rel) >= 0.0 ? dist : -dist;
    }
  }
  return best;
}

PathProjection Path::project(Vec2 p) const {
  GIN_CHECK(!empty(), "empty path");
  return project_segments(p, 0, points_.size() - 2);
}

PathProjection Path::project(Vec2 p, double s_min, double s_max) const {
  GIN_CHECK(!empty(), "empty path");
  GIN_CHECK_LE(s_min, s_max);
  return project_segments(p, segment_at(s_min), segment_at(s_max));
}

PathTrackingFeatures path_tracking_features(const Path& path, const PathProjection& projection,
                                            Vec2 position, double yaw, double speed,
                                            double look_ahead) {
  PathTrackingFeatures f;
  f.speed = speed;
  f.lateral_error = projection.lateral;
  f.heading_error = wrap_angle(yaw - projection.heading);
  const double s_ahead = projection.s + look_ahead;
  const Vec2 ahead = path.point_at(s_ahead);
  const double heading_ahead = path.heading_at(s_ahead);
  const Vec2 tangent{std::cos(heading_ahead), std::sin(heading_ahead)};
  f.lateral_error_ahead = cross(tangent, Vec2{position.x - ahead.x, position.y - ahead.y});
  f.heading_error_ahead = wrap_angle(yaw - heading_ahead);
  return f;
}

LeaderFeatures leader_features(double gap, double ego_speed, double leader_speed,
                               double junction_distance) {
  LeaderFeatures f;
  f.junction = std::clamp(junction_distance, 0.0, kJunctionRange);
  if (!(gap <= kLeaderRange)) {  // none, or beyond the range (also NaN)
    f.gap = kLeaderRange;
    return f;
  }
  f.present = 1.0;
  f.gap = std::max(gap, 0.0);
  f.closing = ego_speed - leader_speed;
  f.inverse_ttc = std::clamp(f.closing / std::max(f.gap, kMinTtcGap), 0.0, kMaxInverseTtc);
  return f;
}

PathTracker::PathTracker(Path path, Options options) : path_(std::move(path)), options_(options) {
  GIN_CHECK(!path_.empty(), "PathTracker needs a path");
  GIN_CHECK(options_.search_back >= 0.0 && options_.search_ahead > 0.0,
            "PathTracker search window must be non-negative behind and positive ahead");
}

PathProjection PathTracker::reset(Vec2 p) {
  last_ = path_.project(p);
  return last_;
}

PathProjection PathTracker::update(Vec2 p) {
  last_ = path_.project(p, std::max(0.0, last_.s - options_.search_back),
                        std::min(path_.length(), last_.s + options_.search_ahead));
  return last_;
}

}  // namespace gin::features
