#pragma once
/// The auxiliary cost's test on predicted trajectories (paper Eq. 8): the decoder's positions,
/// in the ego frame of the acting step, are taken to world coordinates, matched to the frame's
/// vehicles by id, and tested against the ego with gin::geometry::hazard.
#include <cstdint>
#include <vector>

#include <torch/types.h>

#include "gin/geometry/hazard.h"
#include "gin/options/features.h"
#include "gin/scene.h"

namespace gin::algos {

/// Predicted paths and hazard boxes in world coordinates, one entry per matched vehicle.
struct PredictedScene {
  geometry::OrientedBox ego_box;
  Polyline ego_path;              ///< current position, then the T predicted ones
  std::vector<std::int64_t> ids;  ///< AgentState::id of each matched vehicle
  std::vector<geometry::OrientedBox> boxes;
  std::vector<Polyline> paths;  ///< current position, then the T predicted ones
};

/// `predicted` [N, T, 2] positions in the ego frame of `frame` (origin at the ego, +x along its
/// heading), slot 0 the ego; `valid` [N] (1 = filled slot) and `ids` [N] int64 of the acting
/// graph's slots. A filled slot whose id is not among `frame.agents` is skipped. Boxes are
/// `hazard_box`es with the features' margins.
PredictedScene predicted_scene(const Frame& frame, const torch::Tensor& predicted,
                               const torch::Tensor& valid, const torch::Tensor& ids,
                               const FeatureOptions& features);

/// Eq. 8 on predicted_scene(...): true when any vehicle's box or path meets the ego's.
bool predicted_hazard(const Frame& frame, const torch::Tensor& predicted,
                      const torch::Tensor& valid, const torch::Tensor& ids,
                      const FeatureOptions& features);

}  // namespace gin::algos
