#pragma once
/// The paper's navigation metrics: per-episode summaries and their mean and std over episodes.
#include <string>
#include <vector>

namespace gin {

/// One finished episode.
struct EpisodeSummary {
  double episode_return = 0.0;  ///< sum of rewards
  double cost = 0.0;            ///< sum of costs (environment + auxiliary where used)
  double distance = 0.0;        ///< m of route progress
  int steps = 0;                ///< survival step: env steps in the episode
  bool success = false;         ///< reached the goal
  bool collision = false;       ///< ended by a collision
  std::string reason;           ///< termination reason ("goal", "collision", "time_limit", ...)
};

/// Mean and (population) standard deviation of one metric.
struct MeanStd {
  double mean = 0.0;
  double std = 0.0;
  int count = 0;
};

/// The seven metrics of the paper's Table I.
struct NavigationMetrics {
  MeanStd episode_return;
  MeanStd success_rate;
  MeanStd distance;
  MeanStd cost;
  MeanStd collision_rate;
  MeanStd survival_step;
  MeanStd success_step;  ///< over successful episodes only (count 0 when none succeeded)
  int episodes = 0;
};

MeanStd mean_std(const std::vector<double>& values);
NavigationMetrics aggregate(const std::vector<EpisodeSummary>& episodes);

/// Names and values in a fixed order: return, success_rate, distance, cost, collision_rate,
/// survival_step, success_step.
std::vector<std::pair<std::string, MeanStd>> metric_list(const NavigationMetrics& m);

/// "return=12.3+-4.5 success_rate=0.60+-0.49 ..." on one line.
std::string format_metrics_line(const NavigationMetrics& m);

/// A JSON object {"episodes": n, "return": {"mean": .., "std": ..}, ...}.
std::string metrics_to_json(const NavigationMetrics& m);

}  // namespace gin
