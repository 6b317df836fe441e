#pragma once
/// Options of the `env` section: the SUMO navigation environment.
#include <stdexcept>
#include <string>
#include <vector>

#include "gin/config_rules.h"
#include "gin/io/host_port.h"

namespace gin {

/// env.traffic: how the NPCs drive.
///  paper     the paper's CARLA traffic manager as SUMO can give it: no stop for lights or right
///            of way (SUMO speed mode 7: they still regard foes already inside a junction and
///            keep a safe speed behind their leader), no dawdling (Krauss sigma 0), speed
///            factors uniform in [npc_speed_factor_min, npc_speed_factor_max], time headway
///            npc_headway; each NPC brakes for the ego when its path ahead meets the ego's
///            predicted box (also a standing ego, also in junctions); NPCs near the ego are
///            neither removed for standing still nor let arrive in front of it
///  yielding  SUMO's own drivers: right of way and lights kept (but for
///            ignore_rules_probability of them), Krauss dawdling sigma 0.5, speed factors
///            N(1, speed_factor_dev); jammed NPCs are replaced wherever they are. Queues form at
///            the junction entries: the harder scene
enum class TrafficKind { paper, yielding };

namespace config {
template <>
struct Names<TrafficKind> {
  static constexpr std::array<std::pair<TrafficKind, const char*>, 2> entries{
      {{TrafficKind::paper, "paper"}, {TrafficKind::yielding, "yielding"}}};
};
}  // namespace config

/// env.probe: a staged scene that isolates one skill (envs/probes.h), drawn anew for every
/// episode from its seed, on the probe map (data/maps/probe.net.xml); none: random routes and
/// traffic on env.net_file.
enum class ProbeKind { none, standing, slow_leader, crossing };

namespace config {
template <>
struct Names<ProbeKind> {
  static constexpr std::array<std::pair<ProbeKind, const char*>, 4> entries{
      {{ProbeKind::none, "none"},
       {ProbeKind::standing, "standing"},
       {ProbeKind::slow_leader, "slow_leader"},
       {ProbeKind::crossing, "crossing"}}};
};
}  // namespace config

/// env.ego_placement: how the ego's pose reaches SUMO (EnvOptions::ego_placement).
enum class EgoPlacement { sumo, route, nearest };

namespace config {
template <>
struct Names<EgoPlacement> {
  static constexpr std::array<std::pair<EgoPlacement, const char*>, 3> entries{
      {{EgoPlacement::sumo, "sumo"}, {EgoPlacement::route, "route"}, {EgoPlacement::nearest, "nearest"}}};
};
}  // namespace config

/// Reward weights (paper Eq. 9 in the authors' code's form).
struct RewardOptions {
  double success = 10.0;           ///< bonus on reaching the goal
  double speed = 1.0;              ///< per m/s of speed along the path
  double lateral_speed = 1.0;      ///< penalty per m/s across the path
  double lateral_error = 0.2;      ///< penalty per m of cross-track error
  double lateral_progress = 10.0;  ///< reward per m of reduction of |e_lat|
  double steer = 0.5;              ///< penalty per |steer| * |v_lon|
  double heading = 0.5;            ///< penalty per |e_yaw| * |v_lon|
  /// Penalty per unit of the step's cost. 2 makes stopping behind a standing vehicle and waiting
  /// up to 43 s worth more than running into it at 8 m/s (docs/REWARD.md); 0: the paper's.
  double cost = 2.0;

  template <class V>
  void visit(V& v) {
    v("success", success, "bonus on reaching the goal", config::non_negative());
    v("speed", speed, "reward per m/s along the path", config::non_negative());
    v("lateral_speed", lateral_speed, "penalty per m/s across the path", config::non_negative());
    v("lateral_error", lateral_error, "penalty per m of cross-track error", config::non_negative());
    v("lateral_progress", lateral_progress, "reward per m that |e_lat| shrinks in a step",
      config::non_negative());
    v("steer", steer, "penalty per |steer| * |v_lon|", config::non_negative());
    v("heading", heading, "penalty per |e_yaw| * |v_lon|", config::non_negative());
    v("cost", cost,
      "penalty per unit of the step's cost (a collision's, 1-50 by impact speed, or "
      "env.off_road_cost); 0 = the paper's reward, where ending the episode is the only loss",
      config::non_negative());
  }
  std::vector<config::Problem> cross_check() const { return {}; }
};

struct EnvOptions {
  std::string net_file;        ///< SUMO .net.xml; empty = the built-in default map
  double dt = 0.1;             ///< s per step
  double sensor_range = 40.0;  ///< m
  /// Truncation. 100 s: the scene's junction waits (SUMO keeps right of way) need it; at 50 s
  /// (the reference's 1 000 steps of 20 Hz, experiments/configs/paper/) the rule driver ended
  /// 18-24 % of its episodes at the limit, at 100 s none (docs/RESULTS.md, "The rule driver on
  /// the SUMO-traffic scenes").
  double max_episode_seconds = 100.0;
  int npc_count = 40;         ///< NPC vehicles kept near the route
  double npc_radius = 120.0;  ///< m: NPCs farther than this from the ego are re-inserted
  double npc_min_spawn_distance =
      50.0;  ///< m: re-inserted NPCs start at least this far from the ego
  double npc_start_clearance =
      20.0;  ///< m: NPCs placed at reset start at least this far from the ego
  double npc_route_distance =
      50.0;  ///< m: NPCs are placed on lanes within this distance of the route
  TrafficKind traffic = TrafficKind::paper;  ///< how the NPCs drive (see TrafficKind)
  ProbeKind probe = ProbeKind::none;         ///< a staged probe scene instead of random ones
  double npc_speed_factor_min = 1.0;         ///< paper traffic: speed factors uniform in ...
  double npc_speed_factor_max = 1.2;         ///< ... [min, max] of the lane's limit
  double npc_headway = 1.5;                  ///< s: paper traffic's time headway (SUMO tau)
  double speed_factor_dev = 0.2;             ///< yielding traffic: SUMO speedDev of NPCs
  double ignore_rules_probability = 0.1;     ///< yielding: share ignoring lights and right of way
  double route_length_min = 150.0;           ///< m
  double route_length_max = 250.0;           ///< m
  double goal_radius = 3.5;                  ///< m
  /// m of |e_lat| that ends the episode in junctions and on one-lane roads; on multi-lane
  /// roads the episode ends only when the ego's centre leaves the same-direction lanes (at
  /// least this far from the route lane's centre).
  double off_lane_threshold = 1.75;
  double region_margin = 10.0;       ///< m around the route's bounding box
  double look_ahead = 5.0;           ///< m for the second half of F_k
  double max_accel = 3.0;            ///< m/s^2 at action acc = +1
  double max_brake = 6.0;            ///< m/s^2 at action acc = -1
  double max_steer = 0.5;            ///< rad at action steer = +-1
  double max_speed = 15.0;           ///< m/s cap of the ego model
  double wheelbase = 2.7;            ///< m
  double ego_length = 4.5;           ///< m
  double ego_width = 1.8;            ///< m
  double collision_cost_min = 1.0;   ///< cost of the gentlest collision
  double collision_cost_max = 50.0;  ///< cost of the hardest collision
  /// Cost per m/s of relative speed at impact, clipped to [collision_cost_min, collision_cost_max].
  /// 7.5 is the reference's clip(50 * impulse / 10000) with impulse = 1500 kg * relative speed.
  double collision_cost_per_speed = 7.5;
  /// Cost of an episode that ends off the carriageway or off the route's region, as the
  /// hardest collision: free (0, the authors'), leaving the road is an escape from every later
  /// cost under a cost constraint (docs/RESULTS.md, "The episode cost limit and the off-road
  /// escape") and, with reward.cost, from a crash.
  double off_road_cost = 50.0;
  /// s a request to the simulator process (a step, a reset with SUMO's reload) may take before
  /// the process counts as hung: it is killed and the call fails as "sim_error". A step takes
  /// well under 1 ms, a reset up to about a second; start-up is allowed at least 30 s.
  double sim_timeout_s = 30.0;
  /// How the ego's pose is handed to SUMO every step (Vehicle::moveToXY); measured in
  /// docs/RESULTS.md ("The ego's placement in SUMO (map matching)"):
  ///   "sumo": edge "" and lane -1, keepRoute 2 (SUMO matches; the route becomes the matched
  ///           edge). The default: no simulator fault in the measured runs;
  ///   "route": the environment's own map matching onto the route (the route's lane at the
  ///            front bumper, or the lane of that edge beside it), keepRoute 1 (the ego keeps
  ///            its route); SUMO still matched the ego onto a junction lane off its route and
  ///            then failed an assertion in its lane-change model (MSLCM_LC2013.cpp:1188);
  ///   "nearest": the nearest drivable lane (own search), keepRoute 2.
  EgoPlacement ego_placement = EgoPlacement::sumo;
  /// Remote simulators: "HOST:PORT,HOST:PORT,..." of `gin-env-worker --listen` processes
  /// (docs/SCALING.md, "Remote simulators"). Environment k of a pool (train.envs, --workers)
  /// connects to address k mod n; one address may serve several environments (one simulator
  /// process per connection there). Empty: every environment starts a local worker.
  std::string workers_at;
  /// s a remote simulator that cannot be reached is retried (every 0.25 s, doubling to 5 s)
  /// before a reset fails with an error naming its address.
  double workers_reconnect_s = 60.0;
  RewardOptions reward;

  template <class V>
  void visit(V& v) {
    v("net_file", net_file, "SUMO .net.xml; empty = the built-in default map");
    v("dt", dt, "simulation step, s", config::left_open(0.0, 1.0));
    v("sensor_range", sensor_range, "m: vehicles within it are observed", config::positive());
    v("max_episode_seconds", max_episode_seconds, "s: episodes are truncated after it",
      config::positive());
    v("npc_count", npc_count, "NPC vehicles kept near the route", config::non_negative());
    v("npc_radius", npc_radius, "m: NPCs farther than this from the ego are re-inserted",
      config::positive());
    v("npc_min_spawn_distance", npc_min_spawn_distance,
      "m: re-inserted NPCs start at least this far from the ego", config::non_negative());
    v("npc_start_clearance", npc_start_clearance,
      "m: NPCs placed at reset start at least this far from the ego", config::non_negative());
    v("npc_route_distance", npc_route_distance,
      "m: NPCs are placed on lanes within this distance of the route", config::positive());
    v("traffic", traffic,
      "how NPCs drive: paper (no stop for lights or right of way, brake for vehicles and the "
      "ego in their path, speed factors npc_speed_factor_min..max, headway npc_headway) or "
      "yielding (SUMO's drivers keep right of way and dawdle: queues at junctions)");
    v("probe", probe,
      "a staged scene per episode on the probe map (envs/probes.h): standing (a vehicle stands "
      "in the ego's lane 15-60 m ahead and drives off after 5-15 s), slow_leader (a leader at "
      "50-80 % of the limit on a one-lane road), crossing (a junction with cross traffic); none "
      "= random routes and traffic on env.net_file");
    v("npc_speed_factor_min", npc_speed_factor_min,
      "paper traffic: lowest NPC speed factor (share of the lane's limit)", config::closed(0.1, 3));
    v("npc_speed_factor_max", npc_speed_factor_max,
      "paper traffic: highest NPC speed factor (share of the lane's limit)",
      config::closed(0.1, 3));
    v("npc_headway", npc_headway, "s: paper traffic's desired time headway (SUMO tau)",
      config::closed(0.1, 10));
    v("speed_factor_dev", speed_factor_dev,
      "yielding traffic: deviation of NPC speed factors N(1, dev)", config::closed(0, 1));
    v("ignore_rules_probability", ignore_rules_probability,
      "yielding traffic: share of NPCs ignoring traffic lights and right of way",
      config::closed(0, 1));
    v("route_length_min", route_length_min, "m", config::positive());
    v("route_length_max", route_length_max, "m", config::positive());
    v("goal_radius", goal_radius, "m: success when the ego is this close to the goal",
      config::positive());
    v("off_lane_threshold", off_lane_threshold,
      "m of cross-track error that ends the episode (off_carriageway) in junctions and on "
      "one-lane roads; on multi-lane roads only leaving the same-direction lanes ends it",
      config::positive());
    v("region_margin", region_margin, "m around the route's bounding box", config::non_negative());
    v("look_ahead", look_ahead, "m along the path for the look-ahead errors of F_k",
      config::positive());
    v("max_accel", max_accel, "m/s^2 at acc = +1", config::positive());
    v("max_brake", max_brake, "m/s^2 at acc = -1", config::positive());
    v("max_steer", max_steer, "rad at steer = +-1", config::open(0.0, 1.5));
    v("max_speed", max_speed, "m/s cap of the ego model", config::positive());
    v("wheelbase", wheelbase, "m", config::positive());
    v("ego_length", ego_length, "m", config::positive());
    v("ego_width", ego_width, "m", config::positive());
    v("collision_cost_min", collision_cost_min, "cost of the gentlest collision",
      config::non_negative());
    v("collision_cost_max", collision_cost_max, "cost of the hardest collision",
      config::non_negative());
    v("collision_cost_per_speed", collision_cost_per_speed,
      "collision cost per m/s of relative speed at impact (then clipped to [min, max])",
      config::non_negative());
    v("off_road_cost", off_road_cost,
      "cost of ending the episode off the carriageway or off the route's region; 0 = free (the "
      "authors'), which a cost constraint can use as an escape from later costs",
      config::non_negative());
    v("sim_timeout_s", sim_timeout_s,
      "s a simulator request may take before the simulator process counts as hung and is "
      "killed (the episode ends as sim_error)",
      config::left_open(0.0, 3600.0));
    v("ego_placement", ego_placement,
      "how the ego's pose reaches SUMO: sumo (SUMO matches, keepRoute 2), route (own map "
      "matching onto the route, keepRoute 1), nearest (own nearest lane, keepRoute 2)");
    v("workers_at", workers_at,
      "remote simulators: HOST:PORT,... of gin-env-worker --listen processes, environment k "
      "uses address k mod n; empty = a local simulator process per environment");
    v("workers_reconnect_s", workers_reconnect_s,
      "s a remote simulator that cannot be reached is retried (backoff 0.25 s doubling to 5 s) "
      "before the reset fails",
      config::closed(0.0, 86400.0));
    v.group("reward", reward);
  }
  std::vector<config::Problem> cross_check() const {
    std::vector<config::Problem> p;
    if (route_length_min > route_length_max)
      p.push_back({"route_length_min", "must not exceed env.route_length_max (" +
                                           std::to_string(route_length_max) + ")"});
    if (npc_speed_factor_min > npc_speed_factor_max)
      p.push_back({"npc_speed_factor_min", "must not exceed env.npc_speed_factor_max (" +
                                               std::to_string(npc_speed_factor_max) + ")"});
    if (collision_cost_min > collision_cost_max)
      p.push_back({"collision_cost_min", "must not exceed env.collision_cost_max (" +
                                             std::to_string(collision_cost_max) + ")"});
    try {
      io::parse_host_port_list(workers_at);
    } catch (const std::invalid_argument& e) {
      p.push_back({"workers_at", e.what()});
    }
    return p;
  }
};

}  // namespace gin
