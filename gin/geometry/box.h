#pragma once
/// Planar geometry for collision and hazard checks (paper Eq. 8): oriented boxes, the separating
/// axis test, orientation (CCW) segment tests, polyline-box and polyline-polyline intersection.
///
/// Every test here is on closed sets: boxes include their boundary and segments their end
/// points, so touching counts as intersecting. Orientation signs are exact floating-point
/// signs (no epsilon): a point that is exactly collinear is treated as collinear.
#include <array>

#include "gin/scene.h"

namespace gin::geometry {

/// A rectangle of half extents (half_length along the heading, half_width across) centred at
/// `center` and rotated by `yaw` (rad, counter-clockwise from +x).
struct OrientedBox {
  Vec2 center;
  double yaw = 0.0;
  double half_length = 0.0;
  double half_width = 0.0;

  /// Unit vector along the heading.
  Vec2 axis_length() const;
  /// Unit vector across the heading (the heading rotated by +90 degrees, i.e. to the left).
  Vec2 axis_width() const;
  /// Corners counter-clockwise: front-left, rear-left, rear-right, front-right.
  std::array<Vec2, 4> corners() const;
  /// True when `p` lies inside the box or on its boundary.
  bool contains(Vec2 p) const;
};

/// Box from a centre, heading and full length and width. `margin_length` is added at each end
/// (the length grows by 2 margin_length), `margin_width` at each side.
OrientedBox make_box(double x, double y, double yaw, double length, double width,
                     double margin_length = 0.0, double margin_width = 0.0);

/// Box of a vehicle (`AgentState::x, y, yaw, length, width`), with the margins of `make_box`.
OrientedBox box_from_agent(const AgentState& agent, double margin_length = 0.0,
                           double margin_width = 0.0);

/// Speed scale of the hazard margins (as in the authors' code): s = clip(|v|, 0.01, full_speed) / full_speed.
double margin_scale(double speed, double full_speed);

/// The hazard box of Eq. 8: the vehicle's box enlarged by (eps_length s) at each end and
/// (eps_width s) at each side, s = margin_scale(hypot(vx, vy), full_speed).
OrientedBox hazard_box(const AgentState& agent, double eps_length, double eps_width,
                       double full_speed);

/// Separating axis test on all four axes (both boxes' length and width axes). Touching boxes
/// overlap.
bool boxes_overlap(const OrientedBox& a, const OrientedBox& b);

/// Twice the signed area of the triangle (a, b, c): > 0 when c is left of a->b (counter-clockwise),
/// < 0 when right, 0 when collinear.
double orientation(Vec2 a, Vec2 b, Vec2 c);

/// Closed segments [a, b] and [c, d] share at least one point. Handles collinear overlap,
/// touching end points and zero-length segments (a == b is the point a).
bool segments_intersect(Vec2 a, Vec2 b, Vec2 c, Vec2 d);

/// Closed segment [a, b] meets the box (crosses its boundary or lies inside it).
bool segment_intersects_box(Vec2 a, Vec2 b, const OrientedBox& box);

/// Some segment of the polyline meets the box (a one-point polyline is that point; an empty one
/// meets nothing). A polyline entirely inside the box intersects it.
bool polyline_intersects_box(const Polyline& line, const OrientedBox& box);
/// Raw form: `count` points at `points`.
bool polyline_intersects_box(const Vec2* points, int count, const OrientedBox& box);

/// Some segment of `a` meets some segment of `b` (one-point polylines are points; empty ones meet
/// nothing). Every segment pair is tested, with bounding-box rejection first.
bool polylines_intersect(const Polyline& a, const Polyline& b);
/// Raw form.
bool polylines_intersect(const Vec2* a, int count_a, const Vec2* b, int count_b);

}  // namespace gin::geometry
