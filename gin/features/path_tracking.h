#pragma once
/// Path tracking (phi_k of the paper): the ego's errors with respect to the global path.
///
/// F_k = [speed, e_lat, e_yaw, e_lat_ahead, e_yaw_ahead] (paper Sec. III-A, as the authors' code computes it):
///   speed        m/s, the ego's speed (non-negative)
///   e_lat        m, signed cross-track error at the ego's projection onto the path:
///                > 0 when the ego is LEFT of the path (right-hand rule, counter-clockwise)
///   e_yaw        rad in (-pi, pi], ego yaw minus the path heading at the projection:
///                > 0 when the ego points to the left of the path direction
///   e_lat_ahead  m, signed distance of the ego from the path's tangent line at the look-ahead
///                point, the path point `look_ahead` metres further along the path than the
///                projection (> 0 when the ego is left of that line)
///   e_yaw_ahead  rad, ego yaw minus the path heading at the look-ahead point
/// On a straight path the look-ahead errors equal the current ones; before a left bend the path
/// heading ahead is larger, so e_yaw_ahead < e_yaw (the ego must turn left).
/// Beyond the path's end the last segment is extended as a straight line.
#include <array>
#include <cstddef>
#include <vector>

#include "gin/scene.h"

namespace gin::features {

/// Where a point projects onto a path.
struct PathProjection {
  double s = 0.0;           ///< m of arc length from the path's start, in [0, length]
  Vec2 point;               ///< the closest path point
  double lateral = 0.0;     ///< m, signed distance (> 0 left of the path)
  double heading = 0.0;     ///< rad, path heading at the projection
  std::size_t segment = 0;  ///< index of the segment holding the projection
};

/// A polyline with cumulative arc lengths: projection, interpolation and headings.
class Path {
 public:
  Path() = default;
  /// Consecutive duplicate points are dropped; throws gin::Error when fewer than two distinct
  /// points remain.
  explicit Path(const Polyline& points);

  const Polyline& points() const { return points_; }
  /// Cumulative arc length at each point (same size as points()).
  const std::vector<double>& arc_lengths() const { return arc_; }
  double length() const { return arc_.empty() ? 0.0 : arc_.back(); }
  bool empty() const { return points_.size() < 2; }

  /// Index of the segment holding arc length s (clamped to the path).
  std::size_t segment_at(double s) const;
  /// Point at arc length s; beyond the ends the first / last segment is extended.
  Vec2 point_at(double s) const;
  /// Heading of the segment at arc length s (rad, counter-clockwise from +x).
  double heading_at(double s) const;

  /// Closest point over the whole path.
  PathProjection project(Vec2 p) const;
  /// Closest point among the segments that overlap [s_min, s_max] (a search window that keeps
  /// the projection from jumping to another part of a route that passes near itself).
  PathProjection project(Vec2 p, double s_min, double s_max) const;

 private:
  PathProjection project_segments(Vec2 p, std::size_t first, std::size_t last) const;

  Polyline points_;
  std::vector<double> arc_;
};

/// The five path-tracking features (see the file comment for signs and units).
struct PathTrackingFeatures {
  double speed = 0.0;
  double lateral_error = 0.0;
  double heading_error = 0.0;
  double lateral_error_ahead = 0.0;
  double heading_error_ahead = 0.0;

  /// [speed, e_lat, e_yaw, e_lat_ahead, e_yaw_ahead]
  std::array<double, 5> to_array() const {
    return {speed, lateral_error, heading_error, lateral_error_ahead, heading_error_ahead};
  }
};

/// The leader block that follows F_k in an observation's path features (the environment fills
/// it from the route corridor of envs/route_corridor.h, the rule driver's gap keeping):
///   gap           m from the ego's front bumper to the nearest vehicle in its corridor ahead
///                 along the route, in [0, kLeaderRange]; kLeaderRange when there is none
///   closing       m/s, the ego's speed minus the leader's along the path (> 0: closing in);
///                 0 without a leader
///   inverse_ttc   1/s, max(closing, 0) / gap clipped to [0, kMaxInverseTtc]; 0 without a leader
///   present       1 with a leader within kLeaderRange, else 0
///   junction      m from the front bumper to the entry of the next junction on the route, 0
///                 inside one, clipped to kJunctionRange (also when none is ahead)
struct LeaderFeatures {
  double gap = 0.0;
  double closing = 0.0;
  double inverse_ttc = 0.0;
  double present = 0.0;
  double junction = 0.0;

  std::array<double, 5> to_array() const { return {gap, closing, inverse_ttc, present, junction}; }
};

constexpr double kLeaderRange = 40.0;     ///< m: the rule driver's scan distance
constexpr double kMaxInverseTtc = 2.0;    ///< 1/s: a time to collision of 0.5 s
constexpr double kJunctionRange = 100.0;  ///< m
constexpr double kMinTtcGap = 0.1;        ///< m: the smallest gap 1/TTC divides by

/// The leader block from a leader's gap (infinity: none) and both speeds along the path, and the
/// distance to the next junction (infinity: none).
LeaderFeatures leader_features(double gap, double ego_speed, double leader_speed,
                               double junction_distance);

/// How many values F_k (the paper's path tracking) and the leader block have, and the path
/// features an observation and the replay carry: F_k, then the leader block.
constexpr int kPathTrackingCount = 5;
constexpr int kLeaderFeatureCount = 5;
constexpr int kPathFeatureCount = kPathTrackingCount + kLeaderFeatureCount;
/// Index of the leader block's first value in the path features.
constexpr int kLeaderOffset = kPathTrackingCount;
/// The path features a state reads: all of them with the leader block, else F_k.
constexpr int state_path_features(bool leader) {
  return leader ? kPathFeatureCount : kPathTrackingCount;
}

/// Wraps an angle to (-pi, pi].
double wrap_angle(double angle);

/// F_k of a vehicle at `position` with `yaw` and `speed`, given its projection onto `path`.
PathTrackingFeatures path_tracking_features(const Path& path, const PathProjection& projection,
                                            Vec2 position, double yaw, double speed,
                                            double look_ahead);

/// Follows a vehicle along a path: each update searches a window around the previous
/// projection, so progress never jumps to a distant part of the route.
class PathTracker {
 public:
  struct Options {
    double search_back = 5.0;    ///< m behind the previous projection
    double search_ahead = 25.0;  ///< m ahead of the previous projection
  };

  PathTracker() = default;
  explicit PathTracker(Path path, Options options);
  explicit PathTracker(Path path) : PathTracker(std::move(path), Options{}) {}

  const Path& path() const { return path_; }
  /// Starts over from the global projection of `p`.
  PathProjection reset(Vec2 p);
  /// Projects `p` within the window around the last projection and remembers it.
  PathProjection update(Vec2 p);
  /// The last projection.
  const PathProjection& last() const { return last_; }

 private:
  Path path_;
  Options options_;
  PathProjection last_;
};

}  // namespace gin::features
