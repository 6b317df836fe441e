#pragma once
/// The auxiliary hazard of paper Eq. 8: the OR, over the other vehicles, of four intersection
/// tests between the ego and each other vehicle:
///   box_box    G ∩ G_i   ego box (with margins) overlaps the vehicle's box (SAT, all four axes)
///   box_path   G ∩ L_i   ego box meets the vehicle's (predicted) polyline
///   path_box   L ∩ G_i   ego polyline meets the vehicle's box
///   path_path  L ∩ L_i   ego polyline meets the vehicle's polyline (every segment pair)
/// Boxes are usually `hazard_box`es (margins scaled by speed); polylines are predicted
/// trajectories, which should start at the vehicle's current position. Polyline tests count a
/// polyline lying inside a box (the reference tested only box sides, which misses it).
#include <vector>

#include "gin/geometry/box.h"

namespace gin::geometry {

/// Which of the four cases fired for one other vehicle.
struct VehicleHazard {
  bool box_box = false;
  bool box_path = false;
  bool path_box = false;
  bool path_path = false;
  bool any() const { return box_box || box_path || path_box || path_path; }
};

/// The hazard and, for debugging and rendering, the cases per vehicle (same order as the input).
struct HazardResult {
  bool hazard = false;                  ///< Eq. 8: OR of every case over every vehicle
  std::vector<VehicleHazard> vehicles;  ///< one per other vehicle
};

/// Eq. 8. `paths` must be empty (no polylines: only box_box is tested) or hold one polyline per
/// box (an empty polyline disables the path tests of that vehicle). An empty `ego_path` disables
/// the ego's path tests. Every case is evaluated for every vehicle (no early exit), so the
/// per-vehicle report is complete.
HazardResult hazard(const OrientedBox& ego_box, const Polyline& ego_path,
                    const std::vector<OrientedBox>& boxes, const std::vector<Polyline>& paths);

/// The same, reusing `out`'s storage (no allocation once it has grown to the vehicle count).
void hazard_into(const OrientedBox& ego_box, const Polyline& ego_path,
                 const std::vector<OrientedBox>& boxes, const std::vector<Polyline>& paths,
                 HazardResult& out);

}  // namespace gin::geometry
