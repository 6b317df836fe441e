#include "gin/metrics.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace gin {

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
