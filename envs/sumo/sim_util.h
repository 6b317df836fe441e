#pragma once
/// Small helpers shared by the simulation's parts (envs/sumo/): angles in SUMO's convention, a
/// platform-independent random source, distances to polylines.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>

#include "gin/features/path_tracking.h"
#include "gin/random.h"
#include "gin/scene.h"

namespace gin::envs {

constexpr const char* kNpcType = "gin_npc";  ///< SUMO vehicle type of the NPCs

/// SUMO's compass angle (degrees, clockwise from north) to a yaw (rad, counter-clockwise from +x).
inline double deg_to_yaw(double compass_deg) {
  constexpr double kPi = 3.14159265358979323846;
  return features::wrap_angle(kPi / 2.0 - compass_deg * kPi / 180.0);
}

/// A yaw (rad) to SUMO's compass angle in [0, 360).
inline double yaw_to_deg(double yaw) {
  constexpr double kPi = 3.14159265358979323846;
  double deg = 90.0 - yaw * 180.0 / kPi;
  deg = std::fmod(deg, 360.0);
  if (deg < 0.0) deg += 360.0;
  return deg;
}

/// Uniform doubles (gin/random.h) and integers from a 64-bit engine.
struct Rng {
  std::mt19937_64 engine;
  double uniform() { return unit_uniform(engine); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  std::size_t index(std::size_t n) { return static_cast<std::size_t>(engine() % n); }
};

inline double distance(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

/// Distance from p to the nearest point of a polyline, and on which side it lies (> 0: left of
/// the polyline in its direction).
inline double signed_offset(Vec2 p, const Polyline& line) {
  double best = std::numeric_limits<double>::infinity(), sign = 1.0;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Vec2 a = line[i], b = line[i + 1];
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double l2 = dx * dx + dy * dy;
    const double t =
        l2 > 0.0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / l2, 0.0, 1.0) : 0.0;
    const double d = std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
    if (d < best) {
      best = d;
      sign = dx * (p.y - a.y) - dy * (p.x - a.x) >= 0.0 ? 1.0 : -1.0;
    }
  }
  return sign * best;
}

inline double distance_to_polyline(Vec2 p, const Polyline& line) {
  return std::abs(signed_offset(p, line));
}

}  // namespace gin::envs
