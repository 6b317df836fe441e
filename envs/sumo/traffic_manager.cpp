// The traffic manager (see the header): spawn points, insertion, what SUMO reports and the
// removal and replacement of NPCs. Paper traffic's look-out for the ego (before_step) is in
// envs/sumo/traffic_yield.cpp.
#include "envs/sumo/traffic_manager.h"

#include "envs/sumo/sumo_api.h"

#include <algorithm>
#include <cmath>

#include "gin/error.h"

namespace gin::envs {
namespace {

constexpr int kSpeedModeIgnoreRules = 7;  // safe speed, accel, decel; no right of way, no red
constexpr int kLaneChangeModeOff = 0;
constexpr int kSpawnTries = 40;              // draws per NPC insertion
constexpr int kNpcRouteTries = 4;            // random destinations per NPC
constexpr double kSpawnSpacing = 10.0;       // m between candidate spawn points along a lane
constexpr double kSpawnLaneEndMargin = 5.0;  // m kept free at both lane ends
constexpr double kSpawnVehicleGap = 10.0;    // m, bumper region kept free in the same lane
constexpr double kSpawnSameLaneWidth = 2.0;  // m across within which a vehicle shares the lane
constexpr double kSpawnSideGap = 3.0;        // m from vehicles in other lanes
constexpr int kSpawnFailuresAtReset = 10;    // failed insertions before giving up at reset ...
constexpr int kSpawnFailuresPerStep = 2;     // ... and in one step
constexpr double kMaxPendingSeconds = 3.0;   // an NPC not inserted by then is dropped
// A managed NPC that moves less than kStuckNpcDistance in kStuckNpcSeconds is removed and
// replaced. SUMO's own teleporting is off (envs/sumo/in_process_env.cpp says why), so this is
// what dissolves the gridlocks of dense grids, and it reaches the NPCs teleporting would not
// (vehicles queued behind a blocked one, or waiting for a gap the ego's presence never opens).
constexpr double kStuckNpcSeconds = 10.0;
constexpr double kStuckNpcDistance = 1.0;  // m
// With paper traffic an NPC standing ahead of the ego within the sensor range is removed only
// after this long: long enough to wait behind it, short enough to dissolve a gridlock of NPCs
// that ignore right of way (they wait for each other inside a junction).
constexpr double kStuckAheadSeconds = 30.0;
constexpr double kExtendRange = 80.0;  // m: NPCs this close to the ego never arrive

}  // namespace

TrafficManager::TrafficManager(const EnvOptions& options, const RoadNetwork& network, Rng& rng)
    : options_(options), network_(network), rng_(rng) {
  const auto& lanes = network_.lanes();
  const auto& edges = network_.edges();
  for (std::size_t e = 0; e < edges.size(); ++e)
    if (!edges[e].lanes.empty() && edges[e].drivable)
      destination_edges_.push_back(static_cast<int>(e));
  internal_next_.assign(lanes.size(), -1);
  for (const LaneInfo& l : lanes)
    for (const LaneLink& link : l.links)
      for (std::size_t k = 0; k < link.via.size(); ++k)
        internal_next_[link.via[k]] = k + 1 < link.via.size() ? link.via[k + 1] : link.to_lane;
  for (std::size_t i = 0; i < lanes.size(); ++i) {
    const LaneInfo& l = lanes[i];
    if (l.internal || !l.drivable) continue;
    const double len = polyline_length(l.shape);
    for (double s = kSpawnLaneEndMargin; s <= len - kSpawnLaneEndMargin; s += kSpawnSpacing) {
      const Vec2 a = point_along(l.shape, std::max(0.0, s - 0.5));
      const Vec2 b = point_along(l.shape, std::min(len, s + 0.5));
      all_spawn_points_.push_back(
          {static_cast<int>(i), s, point_along(l.shape, s), std::atan2(b.y - a.y, b.x - a.x)});
    }
  }
}

void TrafficManager::begin_episode(const Polyline& route, const Bounds& region, double npc_length,
                                   double npc_width, bool random_npcs) {
  npcs_.clear();
  index_.clear();
  next_id_ = 1;
  npc_length_ = npc_length;
  npc_width_ = npc_width;
  random_npcs_ = random_npcs;
  episode_spawn_points_.clear();
  for (const SpawnPoint& sp : all_spawn_points_) {
    const double dx = std::max({region.min_x - sp.xy.x, 0.0, sp.xy.x - region.max_x});
    const double dy = std::max({region.min_y - sp.xy.y, 0.0, sp.xy.y - region.max_y});
    if (std::hypot(dx, dy) > options_.npc_route_distance) continue;
    if (distance_to_polyline(sp.xy, route) <= options_.npc_route_distance)
      episode_spawn_points_.push_back(sp);
  }
}

Npc TrafficManager::new_npc(Vec2 at) {
  Npc npc;
  npc.id = next_id_++;
  npc.sumo_id = "npc." + std::to_string(npc.id);
  npc.length = npc_length_;
  npc.width = npc_width_;
  npc.state.id = npc.id;
  npc.state.x = at.x;
  npc.state.y = at.y;
  return npc;
}

void TrafficManager::add_to_sumo(const Npc& npc, const std::vector<std::string>& route,
                                 int lane_index, double pos, const std::string& speed) {
  const std::string route_id = npc.sumo_id + ".route";
  sumo::Route::add(route_id, route);
  sumo::Vehicle::add(npc.sumo_id, route_id, kNpcType, "now", std::to_string(lane_index),
                     std::to_string(pos), speed);
}

void TrafficManager::add_staged(const NpcSpec& spec) {
  const int lane = network_.lane_index(spec.lane);
  if (lane < 0) throw DataError("staged NPC: unknown lane '" + spec.lane + "'");
  const LaneInfo& l = network_.lanes()[lane];
  Npc npc = new_npc(point_along(l.shape, spec.pos));
  npc.managed = false;
  npc.hold = spec.hold;
  const std::vector<std::string> route =
      spec.route.empty() ? std::vector<std::string>{network_.edges()[l.edge].id} : spec.route;
  add_to_sumo(npc, route, l.index, spec.pos, std::to_string(spec.speed));
  if (!spec.lane_changes) sumo::Vehicle::setLaneChangeMode(npc.sumo_id, kLaneChangeModeOff);
  if (spec.max_speed > 0.0) sumo::Vehicle::setMaxSpeed(npc.sumo_id, spec.max_speed);
  if (options_.traffic == TrafficKind::paper)
    sumo::Vehicle::setSpeedMode(npc.sumo_id, kSpeedModeIgnoreRules);
  if (spec.hold) {
    sumo::Vehicle::setSpeed(npc.sumo_id, 0.0);
    npc.release_time = spec.hold_until;
  }
  index_[npc.sumo_id] = npcs_.size();
  npcs_.push_back(npc);
}

void TrafficManager::fill_at_reset(Vec2 ego) {
  if (random_npcs_) top_up(ego, options_.npc_start_clearance, 0.0, kSpawnFailuresAtReset);
}

void TrafficManager::drop_uninserted() {
  for (Npc& npc : npcs_)
    if (npc.managed && !npc.inserted) {
      sumo::Vehicle::remove(npc.sumo_id);
      npc.sumo_id.clear();
    }
  erase_marked();
}

bool TrafficManager::spawn_point_clear(const SpawnPoint& sp, Vec2 ego) const {
  // Clear of every vehicle: a long gap in the candidate's lane, a short one beside it.
  const double hc = std::cos(sp.heading), hs = std::sin(sp.heading);
  auto blocks = [&](Vec2 q) {
    const double dx = q.x - sp.xy.x, dy = q.y - sp.xy.y;
    const double along = dx * hc + dy * hs;
    const double across = -dx * hs + dy * hc;
    return std::abs(across) < kSpawnSameLaneWidth ? std::abs(along) < kSpawnVehicleGap
                                                  : std::hypot(along, across) < kSpawnSideGap;
  };
  if (blocks(ego)) return false;
  for (const Npc& other : npcs_)
    if (blocks({other.state.x, other.state.y})) return false;
  return true;
}

std::vector<std::string> TrafficManager::random_route(int from_edge) {
  const std::string& edge = network_.edges()[from_edge].id;
  for (int k = 0; k < kNpcRouteTries; ++k) {
    const int dest = destination_edges_[rng_.index(destination_edges_.size())];
    if (dest == from_edge) continue;
    const libsumo::TraCIStage r =
        sumo::Simulation::findRoute(edge, network_.edges()[dest].id, kNpcType);
    if (!r.edges.empty()) return r.edges;
  }
  return {edge};
}

bool TrafficManager::spawn(Vec2 ego, double min_distance, double time) {
  const std::vector<SpawnPoint>& points =
      episode_spawn_points_.empty() ? all_spawn_points_ : episode_spawn_points_;
  if (points.empty()) return false;
  for (int attempt = 0; attempt < kSpawnTries; ++attempt) {
    const SpawnPoint& sp = points[rng_.index(points.size())];
    const double d = distance(sp.xy, ego);
    if (d < min_distance || d > options_.npc_radius) continue;
    if (!spawn_point_clear(sp, ego)) continue;
    const LaneInfo& lane = network_.lanes()[sp.lane];
    Npc npc = new_npc(sp.xy);
    npc.added_time = time;
    add_to_sumo(npc, random_route(lane.edge), lane.index, sp.pos, "max");
    if (options_.traffic == TrafficKind::paper) {
      sumo::Vehicle::setSpeedMode(npc.sumo_id, kSpeedModeIgnoreRules);
      sumo::Vehicle::setSpeedFactor(
          npc.sumo_id, rng_.uniform(options_.npc_speed_factor_min, options_.npc_speed_factor_max));
    } else if (rng_.uniform() < options_.ignore_rules_probability) {
      sumo::Vehicle::setSpeedMode(npc.sumo_id, kSpeedModeIgnoreRules);
    }
    index_[npc.sumo_id] = npcs_.size();
    npcs_.push_back(std::move(npc));
    return true;
  }
  return false;
}

void TrafficManager::top_up(Vec2 ego, double min_distance, double time, int max_failures) {
  int managed = 0;
  for (const Npc& npc : npcs_) managed += npc.managed ? 1 : 0;
  int failures = 0;
  for (int k = managed; k < options_.npc_count && failures < max_failures; ++k)
    if (!spawn(ego, min_distance, time)) ++failures;
}

void TrafficManager::read(double time) {
  read_events();
  read_states(time);
}

void TrafficManager::read_events() {
  for (const std::string& id : sumo::Simulation::getDepartedIDList()) {
    const auto it = index_.find(id);
    if (it != index_.end()) npcs_[it->second].inserted = true;
  }
  bool arrived = false;
  for (const std::string& id : sumo::Simulation::getArrivedIDList()) {
    const auto it = index_.find(id);
    if (it == index_.end()) continue;
    npcs_[it->second].sumo_id.clear();
    arrived = true;
  }
  if (arrived) erase_marked();
  for (const std::string& id : sumo::Simulation::getStartingTeleportIDList()) {
    const auto it = index_.find(id);
    if (it == index_.end()) continue;
    Npc& npc = npcs_[it->second];
    npc.inserted = false;  // off the road while teleporting
    npc.have_prev = false;
    npc.collided = true;  // managed ones are removed and replaced by manage()
  }
  for (const std::string& id : sumo::Simulation::getEndingTeleportIDList()) {
    const auto it = index_.find(id);
    if (it != index_.end()) npcs_[it->second].inserted = true;
  }
}

void TrafficManager::read_states(double time) {
  const double dt = options_.dt;
  for (Npc& npc : npcs_) {
    if (!npc.inserted) continue;
    const libsumo::TraCIPosition front = sumo::Vehicle::getPosition(npc.sumo_id);
    const double yaw = deg_to_yaw(sumo::Vehicle::getAngle(npc.sumo_id));
    const double speed = sumo::Vehicle::getSpeed(npc.sumo_id);
    AgentState s;
    s.id = npc.id;
    const double c = std::cos(yaw), si = std::sin(yaw);
    s.x = front.x - 0.5 * npc.length * c;
    s.y = front.y - 0.5 * npc.length * si;
    s.yaw = yaw;
    s.vx = speed * c;
    s.vy = speed * si;
    s.length = npc.length;
    s.width = npc.width;
    if (npc.have_prev) {
      s.ax = (s.vx - npc.state.vx) / dt;
      s.ay = (s.vy - npc.state.vy) / dt;
      s.yaw_rate = features::wrap_angle(yaw - npc.state.yaw) / dt;
    } else {
      const double a = sumo::Vehicle::getAcceleration(npc.sumo_id);
      s.ax = a * c;
      s.ay = a * si;
    }
    npc.state = s;
    npc.have_prev = true;
    if (npc.anchor_time < 0.0 || distance({s.x, s.y}, npc.anchor) > kStuckNpcDistance) {
      npc.anchor = {s.x, s.y};
      npc.anchor_time = time;
    }
  }
}

bool TrafficManager::in_front_of_ego(const Npc& npc, Vec2 ego) const {
  const double dx = npc.state.x - ego.x, dy = npc.state.y - ego.y;
  return dx * ego_heading_.x + dy * ego_heading_.y > 0.0 &&
         std::hypot(dx, dy) <= options_.sensor_range;
}

void TrafficManager::extend_routes(Vec2 ego) {
  for (Npc& npc : npcs_) {
    if (!npc.inserted || !npc.managed || distance({npc.state.x, npc.state.y}, ego) > kExtendRange)
      continue;
    const int index = sumo::Vehicle::getRouteIndex(npc.sumo_id);
    const int last = static_cast<int>(sumo::Vehicle::getRoute(npc.sumo_id).size()) - 1;
    if (index < 0 || index < last || npc.extended_at == index) continue;
    npc.extended_at = index;
    const std::string edge = sumo::Vehicle::getRoadID(npc.sumo_id);
    const int from = network_.edge_index(edge);
    if (from < 0) continue;  // on a junction: tried again on the next edge
    const std::vector<std::string> route = random_route(from);
    if (route.size() < 2) continue;
    try {
      sumo::Vehicle::changeTarget(npc.sumo_id, route.back());
    } catch (const std::exception&) {
      // No route from here to there after all: it arrives at its old destination.
    }
  }
}

std::int64_t TrafficManager::read_collisions(const std::string& ego_id) {
  std::int64_t with_ego = -1;
  npc_collisions_ = 0;
  for (const libsumo::TraCICollision& c : sumo::Simulation::getCollisions()) {
    const bool ego_collider = c.collider == ego_id, ego_victim = c.victim == ego_id;
    if (ego_collider || ego_victim) {
      const auto it = index_.find(ego_collider ? c.victim : c.collider);
      if (it != index_.end()) with_ego = npcs_[it->second].id;
      continue;
    }
    ++npc_collisions_;
    for (const std::string* id : {&c.collider, &c.victim}) {
      const auto it = index_.find(*id);
      if (it != index_.end()) npcs_[it->second].collided = true;
    }
  }
  return with_ego;
}

void TrafficManager::manage(Vec2 ego, double time) {
  bool erased = false;
  for (Npc& npc : npcs_) {
    if (!npc.managed) continue;
    const bool far =
        npc.inserted && distance({npc.state.x, npc.state.y}, ego) > options_.npc_radius;
    const bool stuck = !npc.inserted && time - npc.added_time > kMaxPendingSeconds;
    // Paper traffic keeps a standing NPC ahead of the ego longer: it is part of the scene there.
    const double stuck_limit =
        options_.traffic == TrafficKind::paper && in_front_of_ego(npc, ego) ? kStuckAheadSeconds
                                                                            : kStuckNpcSeconds;
    const bool jammed =
        npc.inserted && npc.anchor_time >= 0.0 && time - npc.anchor_time > stuck_limit;
    if (!far && !stuck && !jammed && !npc.collided) continue;
    sumo::Vehicle::remove(npc.sumo_id);
    npc.sumo_id.clear();
    erased = true;
  }
  if (erased) erase_marked();
  if (options_.traffic == TrafficKind::paper) extend_routes(ego);
  if (random_npcs_) top_up(ego, options_.npc_min_spawn_distance, time, kSpawnFailuresPerStep);
}

int TrafficManager::live_count() const {
  int n = 0;
  for (const Npc& npc : npcs_) n += npc.inserted ? 1 : 0;
  return n;
}

std::vector<AgentState> TrafficManager::states() const {
  std::vector<AgentState> out;
  for (const Npc& npc : npcs_)
    if (npc.inserted) out.push_back(npc.state);
  return out;
}

void TrafficManager::erase_marked() {
  npcs_.erase(
      std::remove_if(npcs_.begin(), npcs_.end(), [](const Npc& n) { return n.sumo_id.empty(); }),
      npcs_.end());
  rebuild_index();
}

void TrafficManager::rebuild_index() {
  index_.clear();
  for (std::size_t i = 0; i < npcs_.size(); ++i) index_[npcs_[i].sumo_id] = i;
}

}  // namespace gin::envs
