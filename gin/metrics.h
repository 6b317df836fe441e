#pragma once
/// The paper's navigation metrics: per-episode summaries and their mean and std over episodes.
#include <array>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "gin/config_rules.h"

namespace gin {

/// Why an episode ended (envs::StepInfo::reason, EpisodeSummary::reason). Terminations: goal,
/// collision, off_carriageway (the ego left the same-direction carriageway of its route),
/// off_region; truncations: time_limit, sim_error (the simulator failed); budget_end: the
/// training's step budget cut the episode (train.csv only, never an environment's). Written
/// everywhere by its name in config::Names<EndReason> ("goal", ...; none is "").
enum class EndReason {
  none,
  goal,
  collision,
  off_carriageway,
  off_region,
  time_limit,
  sim_error,
  budget_end,
};

/// Prints the reason's name (for test failures and logs).
std::ostream& operator<<(std::ostream& os, EndReason reason);

}  // namespace gin

namespace gin::config {
template <>
struct Names<EndReason> {
  static constexpr std::array<std::pair<EndReason, const char*>, 8> entries{
      {{EndReason::none, ""},
       {EndReason::goal, "goal"},
       {EndReason::collision, "collision"},
       {EndReason::off_carriageway, "off_carriageway"},
       {EndReason::off_region, "off_region"},
       {EndReason::time_limit, "time_limit"},
       {EndReason::sim_error, "sim_error"},
       {EndReason::budget_end, "budget_end"}}};
};
}  // namespace gin::config

namespace gin {

/// How an episode's collision happened, seen from the ego at the step it was detected.
struct CollisionDetail {
  double ego_speed = 0.0;    ///< m/s
  double other_speed = 0.0;  ///< m/s
  double x = 0.0;            ///< m, the other vehicle's centre in the ego frame (+x ahead)
  double y = 0.0;            ///< m (+y to the ego's left)
  double heading = 0.0;      ///< rad in (-pi, pi], the other's yaw minus the ego's
  bool in_junction = false;  ///< the ego's route position was on a junction internal lane
  /// Where the other vehicle's centre lay: "front" (within 45 degrees of the ego's heading),
  /// "rear" (within 45 degrees of its back), "left", "right"; "" when it was not observed.
  std::string side;
};

/// The side of a point (x, y) in the ego frame, as CollisionDetail::side defines it.
std::string collision_side(double x, double y);

/// Below this speed (m/s) the ego counts as standing in collision counts.
constexpr double kStandingSpeed = 0.5;

/// One finished episode.
struct EpisodeSummary {
  double episode_return = 0.0;         ///< sum of rewards
  double cost = 0.0;                   ///< sum of costs (environment + auxiliary where used)
  double distance = 0.0;               ///< m of route progress
  int steps = 0;                       ///< survival step: env steps in the episode
  bool success = false;                ///< reached the goal
  bool collision = false;              ///< ended by a collision
  EndReason reason = EndReason::none;  ///< why it ended
  CollisionDetail collision_detail;    ///< filled when collision
  // The scene as the ego met it (envs::add_step, from each step's observation):
  int leader_steps = 0;          ///< steps with a vehicle ahead in the ego's route corridor
  int standing_ahead_steps = 0;  ///< ... standing (below kStandingSpeed) within kStandingAhead
  int npc_collisions = 0;        ///< collisions between NPCs (SUMO's list)
  int sumo_only_contacts = 0;    ///< steps with a SUMO contact the boxes do not show
  /// [k]: steps whose leader had k observed vehicles nearer to the ego (centre distance) than
  /// itself; a graph of N nodes holds the leader when k < N - 1.
  std::vector<int> leader_rank_steps;
};

/// m ahead within which a standing route leader counts in EpisodeSummary::standing_ahead_steps.
constexpr double kStandingAhead = 30.0;

/// The scene of a set of episodes, per 1 000 steps.
struct SceneCounts {
  long steps = 0;
  double standing_ahead = 0.0;  ///< steps with a standing vehicle within 30 m ahead
  double leader = 0.0;          ///< steps with a route leader
  double leader_outside = 0.0;  ///< steps whose leader is not among the graph's slots
  double npc_collisions = 0.0;
  double sumo_only_contacts = 0.0;  ///< steps with a SUMO contact the boxes do not show
  int graph_slots = 0;  ///< N - 1 of the count
};
SceneCounts count_scene(const std::vector<EpisodeSummary>& episodes, int graph_slots);
/// "per 1000 steps: standing_ahead_30m=12.3 leader=456.0 leader_outside_9_slots=1.2
/// npc_collisions=0.4 sumo_only_contacts=0.1 (steps=12345)".
std::string format_scene_counts(const SceneCounts& c);

/// Collisions of a set of episodes, by where the other vehicle was and what the ego did.
struct CollisionCounts {
  int total = 0;
  int front = 0, rear = 0, left = 0, right = 0, unobserved = 0;
  int ego_standing = 0;  ///< ego slower than kStandingSpeed
  int in_junction = 0;
  int ego_faster_into_front = 0;  ///< front and the ego faster than the other (running into it)
};
CollisionCounts count_collisions(const std::vector<EpisodeSummary>& episodes);
/// "collisions=62 front=50 (ego faster 47) rear=3 left=5 right=4 ego_standing=6 in_junction=20".
std::string format_collision_counts(const CollisionCounts& c);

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
