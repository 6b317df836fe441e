#include "envs/env_types.h"

#include <cmath>

#include "gin/features/path_tracking.h"

#ifndef GIN_DEFAULT_MAP
#define GIN_DEFAULT_MAP "data/maps/default.net.xml"
#endif

namespace gin::envs {

std::string default_net_file() { return GIN_DEFAULT_MAP; }

bool add_step(EpisodeSummary& summary, const StepResult& r, double extra_cost) {
  summary.episode_return += r.reward;
  summary.cost += r.cost + extra_cost;
  summary.steps += 1;
  summary.distance = r.info.route_progress;
  if (!r.terminated && !r.truncated) return false;
  summary.reason = r.info.reason;
  summary.success = r.info.success();
  summary.collision = r.info.reason == "collision";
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
