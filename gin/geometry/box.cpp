#include "gin/geometry/box.h"

#include <algorithm>
#include <cmath>

#include "gin/error.h"

namespace gin::geometry {
namespace {

inline Vec2 sub(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }

/// Axis-aligned bounds, for cheap rejection before exact tests.
struct Bounds {
  double min_x, min_y, max_x, max_y;
  bool overlaps(const Bounds& o) const {
    return min_x <= o.max_x && o.min_x <= max_x && min_y <= o.max_y && o.min_y <= max_y;
  }
};

inline Bounds segment_bounds(Vec2 a, Vec2 b) {
  return {std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y)};
}

Bounds polyline_bounds(const Vec2* p, int n) {
  Bounds b{p[0].x, p[0].y, p[0].x, p[0].y};
  for (int i = 1; i < n; ++i) {
    b.min_x = std::min(b.min_x, p[i].x);
    b.min_y = std::min(b.min_y, p[i].y);
    b.max_x = std::max(b.max_x, p[i].x);
    b.max_y = std::max(b.max_y, p[i].y);
  }
  return b;
}

Bounds box_bounds(const OrientedBox& box) {
  // Half extents of the rotated rectangle along x and y.
  const double c = std::abs(std::cos(box.yaw));
  const double s = std::abs(std::sin(box.yaw));
  const double ex = box.half_length * c + box.half_width * s;
  const double ey = box.half_length * s + box.half_width * c;
  return {box.center.x - ex, box.center.y - ey, box.center.x + ex, box.center.y + ey};
}

/// p is collinear with [a, b]: does it lie within the segment's bounds?
inline bool on_segment(Vec2 a, Vec2 b, Vec2 p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

inline int sign(double v) { return (v > 0.0) - (v < 0.0); }

/// Projection radius of a box onto a unit axis n.
inline double radius_on(const OrientedBox& b, Vec2 u, Vec2 v, Vec2 n) {
  return b.half_length * std::abs(dot(u, n)) + b.half_width * std::abs(dot(v, n));
}

/// Segment against box with the box's corners and bounds precomputed.
bool segment_box_impl(Vec2 a, Vec2 b, const OrientedBox& box, const std::array<Vec2, 4>& k,
                      const Bounds& bb) {
  if (!segment_bounds(a, b).overlaps(bb)) return false;
  if (box.contains(a) || box.contains(b)) return true;
  for (int i = 0; i < 4; ++i)
    if (segments_intersect(a, b, k[i], k[(i + 1) % 4])) return true;
  return false;
}

}  // namespace

Vec2 OrientedBox::axis_length() const { return {std::cos(yaw), std::sin(yaw)}; }
Vec2 OrientedBox::axis_width() const { return {-std::sin(yaw), std::cos(yaw)}; }

std::array<Vec2, 4> OrientedBox::corners() const {
  const Vec2 u = axis_length();
  const Vec2 v = axis_width();
  const double lx = half_length * u.x, ly = half_length * u.y;
  const double wx = half_width * v.x, wy = half_width * v.y;
  return {{{center.x + lx + wx, center.y + ly + wy},
           {center.x - lx + wx, center.y - ly + wy},
           {center.x - lx - wx, center.y - ly - wy},
           {center.x + lx - wx, center.y + ly - wy}}};
}

bool OrientedBox::contains(Vec2 p) const {
  const Vec2 d = sub(p, center);
  return std::abs(dot(d, axis_length())) <= half_length &&
         std::abs(dot(d, axis_width())) <= half_width;
}

OrientedBox make_box(double x, double y, double yaw, double length, double width,
                     double margin_length, double margin_width) {
  GIN_CHECK(length >= 0.0 && width >= 0.0,
            "box size must be non-negative, got length " << length << " width " << width);
  GIN_CHECK(margin_length >= 0.0 && margin_width >= 0.0,
            "box margins must be non-negative, got " << margin_length << ", " << margin_width);
  return {{x, y}, yaw, 0.5 * length + margin_length, 0.5 * width + margin_width};
}

OrientedBox box_from_agent(const AgentState& agent, double margin_length, double margin_width) {
  return make_box(agent.x, agent.y, agent.yaw, agent.length, agent.width, margin_length,
                  margin_width);
}

double margin_scale(double speed, double full_speed) {
  GIN_CHECK(full_speed > 0.0, "margin full speed must be positive, got " << full_speed);
  constexpr double kMinSpeed = 0.01;  // m/s: the lower clip of the authors' code
  return std::clamp(std::abs(speed), std::min(kMinSpeed, full_speed), full_speed) / full_speed;
}

OrientedBox hazard_box(const AgentState& agent, double eps_length, double eps_width,
                       double full_speed) {
  const double s = margin_scale(std::hypot(agent.vx, agent.vy), full_speed);
  return box_from_agent(agent, eps_length * s, eps_width * s);
}

bool boxes_overlap(const OrientedBox& a, const OrientedBox& b) {
  const Vec2 ua = a.axis_length(), va = a.axis_width();
  const Vec2 ub = b.axis_length(), vb = b.axis_width();
  const Vec2 d = sub(b.center, a.center);
  const Vec2 axes[4] = {ua, va, ub, vb};
  for (const Vec2& n : axes) {
    if (std::abs(dot(d, n)) > radius_on(a, ua, va, n) + radius_on(b, ub, vb, n)) return false;
  }
  return true;
}

double orientation(Vec2 a, Vec2 b, Vec2 c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

bool segments_intersect(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const int o1 = sign(orientation(a, b, c));
  const int o2 = sign(orientation(a, b, d));
  const int o3 = sign(orientation(c, d, a));
  const int o4 = sign(orientation(c, d, b));
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;  // proper crossing
  // Touching and collinear cases; a zero-length segment has every orientation 0 and reduces
  // to a point-on-segment test.
  if (o1 == 0 && on_segment(a, b, c)) return true;
  if (o2 == 0 && on_segment(a, b, d)) return true;
  if (o3 == 0 && on_segment(c, d, a)) return true;
  if (o4 == 0 && on_segment(c, d, b)) return true;
  return false;
}

bool segment_intersects_box(Vec2 a, Vec2 b, const OrientedBox& box) {
  return segment_box_impl(a, b, box, box.corners(), box_bounds(box));
}

bool polyline_intersects_box(const Vec2* points, int count, const OrientedBox& box) {
  if (count <= 0) return false;
  if (count == 1) return box.contains(points[0]);
  const auto k = box.corners();
  const Bounds bb = box_bounds(box);
  if (!polyline_bounds(points, count).overlaps(bb)) return false;
  for (int i = 0; i + 1 < count; ++i)
    if (segment_box_impl(points[i], points[i + 1], box, k, bb)) return true;
  return false;
}

bool polyline_intersects_box(const Polyline& line, const OrientedBox& box) {
  return polyline_intersects_box(line.data(), static_cast<int>(line.size()), box);
}

bool polylines_intersect(const Vec2* a, int na, const Vec2* b, int nb) {
  if (na <= 0 || nb <= 0) return false;
  if (!polyline_bounds(a, na).overlaps(polyline_bounds(b, nb))) return false;
  // A one-point polyline is the zero-length segment [p, p].
  const int sa = std::max(na - 1, 1);
  const int sb = std::max(nb - 1, 1);
  for (int i = 0; i < sa; ++i) {
    const Vec2 p0 = a[i], p1 = a[std::min(i + 1, na - 1)];
    const Bounds bi = segment_bounds(p0, p1);
    for (int j = 0; j < sb; ++j) {
      const Vec2 q0 = b[j], q1 = b[std::min(j + 1, nb - 1)];
      if (!bi.overlaps(segment_bounds(q0, q1))) continue;
      if (segments_intersect(p0, p1, q0, q1)) return true;
    }
  }
  return false;
}

bool polylines_intersect(const Polyline& a, const Polyline& b) {
  return polylines_intersect(a.data(), static_cast<int>(a.size()), b.data(),
                             static_cast<int>(b.size()));
}

}  // namespace gin::geometry
