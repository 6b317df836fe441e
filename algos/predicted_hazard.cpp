#include "algos/predicted_hazard.h"

#include <cmath>

#include "gin/error.h"

namespace gin::algos {

PredictedScene predicted_scene(const Frame& frame, const torch::Tensor& predicted,
                               const torch::Tensor& valid, const torch::Tensor& ids,
                               const FeatureOptions& f) {
  GIN_CHECK(predicted.dim() == 3 && predicted.size(2) == 2,
            "predicted_scene: predicted must be [N, T, 2], got " << predicted.sizes());
  GIN_CHECK(valid.dim() == 1 && ids.dim() == 1 && valid.size(0) == predicted.size(0) &&
                ids.size(0) == predicted.size(0),
            "predicted_scene: valid and ids must be [N] with N = " << predicted.size(0));
  const torch::Tensor positions = predicted.to(torch::kFloat).contiguous();
  const torch::Tensor filled = valid.to(torch::kFloat).contiguous();
  const torch::Tensor slot_ids = ids.to(torch::kLong).contiguous();
  const auto p = positions.accessor<float, 3>();
  const auto v = filled.accessor<float, 1>();
  const auto id = slot_ids.accessor<int64_t, 1>();
  const int64_t horizon = positions.size(1);
  const double c = std::cos(frame.ego.yaw), s = std::sin(frame.ego.yaw);
  auto world_path = [&](int64_t slot, const AgentState& start) {
    Polyline line;
    line.reserve(horizon + 1);
    line.push_back({start.x, start.y});
    for (int64_t k = 0; k < horizon; ++k) {
      const double x = p[slot][k][0], y = p[slot][k][1];
      line.push_back({frame.ego.x + c * x - s * y, frame.ego.y + s * x + c * y});
    }
    return line;
  };
  PredictedScene scene;
  scene.ego_box = geometry::hazard_box(frame.ego, f.eps_length, f.eps_width, f.margin_speed);
  scene.ego_path = world_path(0, frame.ego);
  for (int64_t n = 1; n < positions.size(0); ++n) {
    if (v[n] <= 0.f) continue;
    for (const AgentState& a : frame.agents) {
      if (a.id != id[n]) continue;
      scene.ids.push_back(a.id);
      scene.boxes.push_back(geometry::hazard_box(a, f.eps_length, f.eps_width, f.margin_speed));
      scene.paths.push_back(world_path(n, a));
      break;
    }
  }
  return scene;
}

bool predicted_hazard(const Frame& frame, const torch::Tensor& predicted,
                      const torch::Tensor& valid, const torch::Tensor& ids,
                      const FeatureOptions& features) {
  const PredictedScene scene = predicted_scene(frame, predicted, valid, ids, features);
  return geometry::hazard(scene.ego_box, scene.ego_path, scene.boxes, scene.paths).hazard;
}

}  // namespace gin::algos
