#include "gin/geometry/hazard.h"

#include "gin/error.h"

namespace gin::geometry {

void hazard_into(const OrientedBox& ego_box, const Polyline& ego_path,
                 const std::vector<OrientedBox>& boxes, const std::vector<Polyline>& paths,
                 HazardResult& out) {
  GIN_CHECK(paths.empty() || paths.size() == boxes.size(),
            "hazard: " << paths.size() << " polylines for " << boxes.size()
                       << " boxes (give none or one per box)");
  out.hazard = false;
  out.vehicles.assign(boxes.size(), VehicleHazard{});
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    VehicleHazard& v = out.vehicles[i];
    v.box_box = boxes_overlap(ego_box, boxes[i]);
    v.path_box = polyline_intersects_box(ego_path, boxes[i]);
    if (!paths.empty()) {
      v.box_path = polyline_intersects_box(paths[i], ego_box);
      v.path_path = polylines_intersect(ego_path, paths[i]);
    }
    out.hazard = out.hazard || v.any();
  }
}

HazardResult hazard(const OrientedBox& ego_box, const Polyline& ego_path,
                    const std::vector<OrientedBox>& boxes, const std::vector<Polyline>& paths) {
  HazardResult out;
  hazard_into(ego_box, ego_path, boxes, paths, out);
  return out;
}

}  // namespace gin::geometry
