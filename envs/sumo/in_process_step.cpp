// InProcessEnv's steps (see the header): the ego's move, SUMO's step, the observation, and the
// step's outcome (collision, end reason, reward).
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "envs/sumo/ego_lanes.h"
#include "envs/sumo/in_process_env.h"
#include "envs/sumo/in_process_impl.h"
#include "envs/sumo/sumo_api.h"
#include "envs/rule_driver.h"
#include "gin/error.h"
#include "gin/geometry/box.h"

namespace gin::envs {

void InProcessEnv::place_ego() {
  Impl& m = *impl_;
  const double half = 0.5 * options_.ego_length;
  const Vec2 front{m.ego.x + half * std::cos(m.ego.yaw), m.ego.y + half * std::sin(m.ego.yaw)};
  EgoPlacement at;  // "sumo": SUMO matches
  if (options_.ego_placement == gin::EgoPlacement::route)
    at = place_on_route(*network_, m.lane_path, route_path_, m.tracker.last().s, front);
  else if (options_.ego_placement == gin::EgoPlacement::nearest)
    at = place_on_nearest_lane(*network_, front, m.ego.yaw);
  sumo::Vehicle::moveToXY(kEgoId, at.edge, at.lane, front.x, front.y, yaw_to_deg(m.ego.yaw),
                          at.keep_route);
}

Observation InProcessEnv::observe(double time) {
  Impl& m = *impl_;
  Observation obs;
  obs.frame.time = time;
  obs.frame.ego = ego_agent_state(m.ego, options_.ego_length, options_.ego_width);
  const double r2 = options_.sensor_range * options_.sensor_range;
  for (const Npc& npc : m.traffic->npcs()) {
    if (!npc.inserted) continue;
    const double dx = npc.state.x - m.ego.x, dy = npc.state.y - m.ego.y;
    if (dx * dx + dy * dy <= r2) obs.frame.agents.push_back(npc.state);
  }
  const features::PathProjection& proj = m.tracker.last();
  const auto tracking =
      features::path_tracking_features(route_path_, proj, {m.ego.x, m.ego.y}, m.ego.yaw,
                                       m.ego.speed, options_.look_ahead)
          .to_array();
  // The leader block: the route leader as the rule driver's gap keeping finds it.
  const RuleDriverOptions driver;
  const RouteCorridor corridor(route_path_, obs.frame.ego, proj.s, driver.scan_distance,
                               0.5 * options_.ego_width + driver.corridor_margin);
  const RouteLeader leader = find_route_leader(corridor, obs.frame);
  const double front = proj.s + 0.5 * options_.ego_length;
  const auto block = features::leader_features(leader.gap, m.ego.speed, leader.speed,
                                               distance_to_junction(m.junctions, front))
                         .to_array();
  std::copy(tracking.begin(), tracking.end(), obs.path_features.begin());
  std::copy(block.begin(), block.end(), obs.path_features.begin() + features::kLeaderOffset);
  obs.leader_id = block[3] > 0.0 ? leader.id : -1;  // the block's leader (within its range)
  obs.route_progress = proj.s;
  return obs;
}

std::int64_t InProcessEnv::advance(const std::array<double, 2>& action, double time) {
  Impl& m = *impl_;
  m.ego = step_ego(m.ego, action,
                   EgoModelOptions{options_.max_accel, options_.max_brake, options_.max_steer,
                                   options_.max_speed, options_.wheelbase},
                   options_.dt);
  m.tracker.update({m.ego.x, m.ego.y});
  place_ego();
  m.traffic->before_step(ego_agent_state(m.ego, options_.ego_length, options_.ego_width), time);
  sumo::Simulation::step();
  m.traffic->read(time);
  const std::int64_t sumo_collision_with = m.traffic->read_collisions(kEgoId);
  npc_collisions_ = m.traffic->npc_collisions();
  m.traffic->manage({m.ego.x, m.ego.y}, time);
  return sumo_collision_with;
}

const AgentState* InProcessEnv::find_collision(const AgentState& ego,
                                               std::int64_t sumo_collision_with,
                                               bool* sumo_only) const {
  // The project's oriented-box test against every vehicle: the boxes the observation shows.
  // SUMO's list is only compared with it (sumo_only_contact): SUMO keeps the ego's body on the
  // lane its front was matched to, which in a junction can be another lane than the one its
  // box lies on.
  const geometry::OrientedBox ego_box = geometry::box_from_agent(ego);
  const double ego_reach = 0.5 * std::hypot(options_.ego_length, options_.ego_width);
  const AgentState* hit = nullptr;
  double hit_distance = std::numeric_limits<double>::infinity();
  for (const Npc& npc : impl_->traffic->npcs()) {
    if (!npc.inserted) continue;
    const double d = std::hypot(npc.state.x - ego.x, npc.state.y - ego.y);
    if (d > ego_reach + 0.5 * std::hypot(npc.length, npc.width) || d >= hit_distance) continue;
    if (geometry::boxes_overlap(ego_box, geometry::box_from_agent(npc.state))) {
      hit = &npc.state;
      hit_distance = d;
    }
  }
  *sumo_only = hit == nullptr && sumo_collision_with >= 0;
  return hit;
}

void InProcessEnv::end_reason(StepResult& r, const AgentState* hit) const {
  const Impl& m = *impl_;
  const Observation& obs = r.observation;
  const Vec2 goal = route_path_.points().back();
  const bool at_goal = std::hypot(m.ego.x - goal.x, m.ego.y - goal.y) <= options_.goal_radius;
  if (hit != nullptr) {
    r.info.reason = EndReason::collision;
    r.info.collision_with = hit->id;
    r.info.collision_speed = std::hypot(obs.frame.ego.vx - hit->vx, obs.frame.ego.vy - hit->vy);
    r.cost = std::clamp(options_.collision_cost_per_speed * r.info.collision_speed,
                        options_.collision_cost_min, options_.collision_cost_max);
    r.terminated = true;
  } else if (at_goal) {
    r.info.reason = EndReason::goal;
    r.terminated = true;
  } else if (off_carriageway(*network_, m.lane_path, m.tracker.last().s, {m.ego.x, m.ego.y},
                             obs.path_features[1], options_.off_lane_threshold)) {
    r.info.reason = EndReason::off_carriageway;
    r.cost = options_.off_road_cost;
    r.terminated = true;
  } else if (!m.region.contains({m.ego.x, m.ego.y}, options_.region_margin)) {
    r.info.reason = EndReason::off_region;
    r.cost = options_.off_road_cost;
    r.terminated = true;
  } else if (step_count_ >= m.max_steps) {
    r.info.reason = EndReason::time_limit;
    r.truncated = true;
  }
}

double InProcessEnv::reward(const StepResult& r, const std::array<double, 2>& action) {
  // Paper Eq. 9 in the authors' code's form: velocities along / across the path.
  Impl& m = *impl_;
  const double e_lat = r.observation.path_features[1];
  const double e_yaw = r.observation.path_features[2];
  const RewardOptions& w = options_.reward;
  const double v_lon = m.ego.speed * std::cos(e_yaw);
  const double v_lat = m.ego.speed * std::sin(e_yaw);
  const double steer = std::clamp(action[1], -1.0, 1.0);
  const double value = w.speed * std::abs(v_lon) - w.lateral_speed * std::abs(v_lat) -
                       w.lateral_error * std::abs(e_lat) +
                       w.lateral_progress * (m.prev_abs_lateral - std::abs(e_lat)) -
                       w.steer * std::abs(steer) * std::abs(v_lon) -
                       w.heading * std::abs(e_yaw) * std::abs(v_lon) +
                       (r.info.reason == EndReason::goal ? w.success : 0.0) - w.cost * r.cost;
  m.prev_abs_lateral = std::abs(e_lat);
  return value;
}

StepResult InProcessEnv::step(const std::array<double, 2>& action) {
  GIN_CHECK(!done_,
            "NavigationEnv::step() after the episode ended (or before reset()): "
            "call reset() first");
  Impl& m = *impl_;
  ++step_count_;
  const double time = step_count_ * options_.dt;
  StepResult r;
  r.info.step = step_count_;
  r.info.time = time;
  r.info.route_length = route_path_.length();

  const bool fault = m.fault_step == step_count_;
  if (fault) m.fault_step = -1;
  if (fault && m.fault_kind == FaultKind::kThrow) {
    done_ = true;
    m.session.mark_broken();
    throw SimulationError("injected fault at step " + std::to_string(step_count_));
  }
  std::int64_t sumo_collision_with = -1;
  try {
    if (fault)
      throw std::runtime_error("injected SUMO fault at step " + std::to_string(step_count_));
    sumo_collision_with = advance(action, time);
  } catch (const std::exception& e) {
    m.session.mark_broken();
    done_ = true;
    r.observation = last_obs_;
    r.truncated = true;
    r.info.reason = EndReason::sim_error;
    r.info.error = e.what();
    r.info.route_progress = last_obs_.route_progress;
    return r;
  }
  r.observation = observe(time);
  r.info.route_progress = r.observation.route_progress;
  r.info.npc_collisions = npc_collisions_;
  const double s_ego = m.tracker.last().s;
  for (const auto& span : m.lane_path.internal_spans)
    r.info.in_junction = r.info.in_junction || (s_ego >= span.first && s_ego < span.second);
  const AgentState* hit =
      find_collision(r.observation.frame.ego, sumo_collision_with, &r.info.sumo_only_contact);
  end_reason(r, hit);
  r.reward = reward(r, action);
  done_ = r.terminated || r.truncated;
  last_obs_ = r.observation;
  return r;
}

}  // namespace gin::envs
