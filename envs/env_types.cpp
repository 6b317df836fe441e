#include "envs/env_types.h"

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
  return true;
}

}  // namespace gin::envs
