#include "gin/metrics.h"

#include <cmath>
#include <cstdio>
#include <ostream>
#include <sstream>

namespace gin {

std::ostream& operator<<(std::ostream& os, EndReason reason) {
  return os << config::name_of(reason);
}

MeanStd mean_std(const std::vector<double>& values) {
  MeanStd r;
  r.count = static_cast<int>(values.size());
  if (values.empty()) return r;
  double sum = 0.0;
  for (const double v : values) sum += v;
  r.mean = sum / values.size();
  double sq = 0.0;
  for (const double v : values) sq += (v - r.mean) * (v - r.mean);
  r.std = std::sqrt(sq / values.size());
  return r;
}

NavigationMetrics aggregate(const std::vector<EpisodeSummary>& episodes) {
  std::vector<double> ret, succ, dist, cost, coll, surv, succ_steps;
  for (const auto& e : episodes) {
    ret.push_back(e.episode_return);
    succ.push_back(e.success ? 1.0 : 0.0);
    dist.push_back(e.distance);
    cost.push_back(e.cost);
    coll.push_back(e.collision ? 1.0 : 0.0);
    surv.push_back(e.steps);
    if (e.success) succ_steps.push_back(e.steps);
  }
  NavigationMetrics m;
  m.episodes = static_cast<int>(episodes.size());
  m.episode_return = mean_std(ret);
  m.success_rate = mean_std(succ);
  m.distance = mean_std(dist);
  m.cost = mean_std(cost);
  m.collision_rate = mean_std(coll);
  m.survival_step = mean_std(surv);
  m.success_step = mean_std(succ_steps);
  return m;
}

std::string collision_side(double x, double y) {
  if (x >= std::abs(y)) return "front";
  if (-x >= std::abs(y)) return "rear";
  return y > 0.0 ? "left" : "right";
}

CollisionCounts count_collisions(const std::vector<EpisodeSummary>& episodes) {
  CollisionCounts c;
  for (const EpisodeSummary& e : episodes) {
    if (!e.collision) continue;
    const CollisionDetail& d = e.collision_detail;
    ++c.total;
    if (d.side == "front") {
      ++c.front;
      if (d.ego_speed > d.other_speed) ++c.ego_faster_into_front;
    } else if (d.side == "rear") {
      ++c.rear;
    } else if (d.side == "left") {
      ++c.left;
    } else if (d.side == "right") {
      ++c.right;
    } else {
      ++c.unobserved;
    }
    if (d.ego_speed < kStandingSpeed) ++c.ego_standing;
    if (d.in_junction) ++c.in_junction;
  }
  return c;
}

SceneCounts count_scene(const std::vector<EpisodeSummary>& episodes, int graph_slots) {
  SceneCounts c;
  c.graph_slots = graph_slots;
  long standing = 0, leader = 0, outside = 0, npc = 0, sumo_only = 0;
  for (const EpisodeSummary& e : episodes) {
    c.steps += e.steps;
    standing += e.standing_ahead_steps;
    leader += e.leader_steps;
    npc += e.npc_collisions;
    sumo_only += e.sumo_only_contacts;
    for (std::size_t k = 0; k < e.leader_rank_steps.size(); ++k)
      if (static_cast<int>(k) >= graph_slots) outside += e.leader_rank_steps[k];
  }
  const double per = c.steps > 0 ? 1000.0 / static_cast<double>(c.steps) : 0.0;
  c.standing_ahead = per * standing;
  c.leader = per * leader;
  c.leader_outside = per * outside;
  c.npc_collisions = per * npc;
  c.sumo_only_contacts = per * sumo_only;
  return c;
}

std::string format_scene_counts(const SceneCounts& c) {
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "per 1000 steps: standing_ahead_30m=%.1f leader=%.1f leader_outside_%d_slots=%.1f "
                "npc_collisions=%.2f sumo_only_contacts=%.2f (steps=%ld)",
                c.standing_ahead, c.leader, c.graph_slots, c.leader_outside, c.npc_collisions,
                c.sumo_only_contacts, c.steps);
  return buf;
}

std::string format_collision_counts(const CollisionCounts& c) {
  std::ostringstream os;
  os << "collisions=" << c.total << " front=" << c.front << " (ego faster "
     << c.ego_faster_into_front << ") rear=" << c.rear << " left=" << c.left
     << " right=" << c.right;
  if (c.unobserved > 0) os << " unobserved=" << c.unobserved;
  os << " ego_standing=" << c.ego_standing << " in_junction=" << c.in_junction;
  return os.str();
}

std::vector<std::pair<std::string, MeanStd>> metric_list(const NavigationMetrics& m) {
  return {{"return", m.episode_return},
          {"success_rate", m.success_rate},
          {"distance", m.distance},
          {"cost", m.cost},
          {"collision_rate", m.collision_rate},
          {"survival_step", m.survival_step},
          {"success_step", m.success_step}};
}

std::string format_metrics_line(const NavigationMetrics& m) {
  std::ostringstream os;
  os << "episodes=" << m.episodes;
  char buf[96];
  for (const auto& [name, v] : metric_list(m)) {
    std::snprintf(buf, sizeof buf, " %s=%.3f+-%.3f", name.c_str(), v.mean, v.std);
    os << buf;
  }
  return os.str();
}

std::string metrics_to_json(const NavigationMetrics& m) {
  std::ostringstream os;
  os.precision(10);
  os << "{\"episodes\": " << m.episodes;
  for (const auto& [name, v] : metric_list(m))
    os << ", \"" << name << "\": {\"mean\": " << v.mean << ", \"std\": " << v.std
       << ", \"count\": " << v.count << "}";
  os << "}";
  return os.str();
}

}  // namespace gin
