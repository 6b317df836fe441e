#include "envs/env_types.h"

#include <cmath>

#include "gin/features/path_tracking.h"

#ifndef GIN_DEFAULT_MAP
#define GIN_DEFAULT_MAP "data/maps/default.net.xml"
#endif

namespace gin::envs {

std::string default_net_file() { return GIN_DEFAULT_MAP; }

namespace {

/// The leader block's share of an episode summary: steps with a leader, with a standing one
/// close ahead, and how many observed vehicles were nearer to the ego than the leader.
void note_leader(EpisodeSummary& summary, const Observation& obs) {
  if (obs.leader_id < 0) return;
  const auto& p = obs.path_features;
  const double gap = p[features::kLeaderOffset];
  const double leader_speed = p[0] - p[features::kLeaderOffset + 1];  // ego speed - closing
  ++summary.leader_steps;
  if (gap <= kStandingAhead && leader_speed < kStandingSpeed) ++summary.standing_ahead_steps;
  const Frame& f = obs.frame;
  double leader_d2 = -1.0;
  for (const AgentState& a : f.agents)
    if (a.id == obs.leader_id) leader_d2 = std::pow(a.x - f.ego.x, 2) + std::pow(a.y - f.ego.y, 2);
  if (leader_d2 < 0.0) return;
  std::size_t nearer = 0;
  for (const AgentState& a : f.agents)
    if (a.id != obs.leader_id &&
        std::pow(a.x - f.ego.x, 2) + std::pow(a.y - f.ego.y, 2) < leader_d2)
      ++nearer;
  if (summary.leader_rank_steps.size() <= nearer) summary.leader_rank_steps.resize(nearer + 1, 0);
  ++summary.leader_rank_steps[nearer];
}

}  // namespace

bool add_step(EpisodeSummary& summary, const StepResult& r, double extra_cost) {
  summary.episode_return += r.reward;
  summary.cost += r.cost + extra_cost;
  summary.steps += 1;
  summary.distance = r.info.route_progress;
  summary.npc_collisions += r.info.npc_collisions;
  summary.sumo_only_contacts += r.info.sumo_only_contact ? 1 : 0;
  note_leader(summary, r.observation);
  if (!r.terminated && !r.truncated) return false;
  summary.reason = r.info.reason;
  summary.success = r.info.success();
  summary.collision = r.info.reason == EndReason::collision;
  if (summary.collision) {
    const Frame& f = r.observation.frame;
    CollisionDetail& d = summary.collision_detail;
    d.ego_speed = std::hypot(f.ego.vx, f.ego.vy);
    d.in_junction = r.info.in_junction;
    for (const AgentState& a : f.agents) {
      if (a.id != r.info.collision_with) continue;
      const double dx = a.x - f.ego.x, dy = a.y - f.ego.y;
      const double c = std::cos(f.ego.yaw), s = std::sin(f.ego.yaw);
      d.x = c * dx + s * dy;
      d.y = -s * dx + c * dy;
      d.other_speed = std::hypot(a.vx, a.vy);
      d.heading = features::wrap_angle(a.yaw - f.ego.yaw);
      d.side = collision_side(d.x, d.y);
      break;
    }
  }
  return true;
}

}  // namespace gin::envs
