#pragma once
// The state of an InProcessEnv beyond Env's (envs/sumo/in_process_env.cpp starts episodes,
// envs/sumo/in_process_step.cpp steps them). Only in the simulator process.
#include <memory>
#include <string>
#include <vector>

#include "envs/ego_model.h"
#include "envs/road_network.h"
#include "envs/route_corridor.h"
#include "envs/sumo/in_process_env.h"
#include "envs/sumo/sim_util.h"
#include "envs/sumo/sumo_session.h"
#include "envs/sumo/traffic_manager.h"
#include "gin/features/path_tracking.h"

namespace gin::envs {

inline constexpr const char* kEgoId = "ego";  ///< SUMO vehicle id of the ego

struct InProcessEnv::Impl {
  explicit Impl(const std::string& owner) : session(owner) {}

  SumoSession session;
  Rng rng;
  std::unique_ptr<TrafficManager> traffic;  // once the network is read; draws from rng
  std::vector<std::string> sumo_options;    // without --seed
  std::vector<int> start_edges;             // drivable edges long enough to start on
  std::vector<int> destination_edges;       // drivable edges
  std::vector<Vec2> edge_midpoints;         // per edge
  features::PathTracker tracker;
  LanePath lane_path;   // of the current route (its lanes for the map matching)
  PathSpans junctions;  // of the current route (the leader block's junction distance)
  Bounds region;
  EgoState ego;
  double prev_abs_lateral = 0.0;
  int max_steps = 0;
  int fault_step = -1;
  FaultKind fault_kind = FaultKind::kSumoError;
  double npc_length = 5.0;
  double npc_width = 1.8;
};

}  // namespace gin::envs
