// InProcessEnv (see the header): construction and the start of an episode (SUMO's reload, the
// route, the ego and the traffic). The steps are in envs/sumo/in_process_step.cpp.
#include "envs/sumo/in_process_env.h"

#include "envs/sumo/sumo_api.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "envs/ego_model.h"
#include "envs/probes.h"
#include "envs/route_corridor.h"
#include "envs/sumo/in_process_impl.h"
#include "envs/sumo/sim_util.h"
#include "envs/sumo/sumo_session.h"
#include "envs/sumo/traffic_manager.h"
#include "gin/error.h"
#include "gin/seed.h"

namespace gin::envs {
namespace {

constexpr const char* kEgoType = "gin_ego";
constexpr const char* kEgoRoute = "gin_ego_route";
constexpr int kSpeedModeEgo = 0;  // the ego is moved by moveToXY only
constexpr int kLaneChangeModeOff = 0;
constexpr int kRouteTries = 300;  // random start/goal draws before giving up
// SUMO's teleporting is off ("--time-to-teleport -1"): it also teleported the ego once it had
// stood still for that long (SUMO has no per-vehicle switch), after which moveToXY put back a
// vehicle that SUMO's lanes no longer listed consistently: standing-ego runs ended in the
// getBackPositionOnLane assertion (docs/RESULTS.md, "The standing ego and the
// getBackPositionOnLane assertion"), or the ego vanished ("Vehicle 'ego' is not known"). The traffic manager's jam
// removal dissolves the gridlocks that teleporting dissolved.
constexpr int kTeleportSeconds = -1;
constexpr double kGoalInternalMargin = 2.0;   // m: goals are moved out of junctions by this
constexpr double kMinStartEdgeLength = 15.0;  // m: shorter edges are not used as route starts
constexpr double kStartPosMin = 0.05;         // share of the start lane before the start point ...
constexpr double kStartPosMax = 0.6;          // ... drawn uniformly in [min, max]
constexpr std::uint64_t kSumoSeedModulus = 1000000000ULL;

/// Moves a goal that falls on a junction internal lane out of the junction (after it when that
/// stays within the allowed length, else before it).
double goal_outside_junction(double target, const LanePath& path, double min_len, double max_len) {
  for (const auto& span : path.internal_spans) {
    if (target < span.first || target >= span.second) continue;
    const double after = span.second + kGoalInternalMargin;
    if (after <= max_len && after <= path.length) return after;
    const double before = span.first - kGoalInternalMargin;
    if (before >= min_len) return before;
  }
  return target;
}

Bounds bounds_of(const Polyline& line) {
  Bounds b{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
           -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const Vec2& p : line) {
    b.min_x = std::min(b.min_x, p.x);
    b.min_y = std::min(b.min_y, p.y);
    b.max_x = std::max(b.max_x, p.x);
    b.max_y = std::max(b.max_y, p.y);
  }
  return b;
}

}  // namespace

void link_sumo_assertions();  // envs/sumo/sumo_assert.cpp

InProcessEnv::InProcessEnv(const EnvOptions& options, std::uint64_t root_seed)
    : Env(options, root_seed), impl_(std::make_unique<Impl>("InProcessEnv")) {
  link_sumo_assertions();  // keeps SUMO's assertions from aborting the process
  net_file_ = readable_net_file(options_);
  std::vector<std::string> sumo_options = {
      "-n", net_file_, "--step-length", std::to_string(options_.dt), "--routing-algorithm", "astar",
      "--collision.action", "warn", "--collision.check-junctions", "true",
      "--collision.mingap-factor", "0",
      // No "--lanechange.duration" and no sublane model ("--lateral-resolution"): continuous
      // lane changes are a known trigger of the getBackPositionOnLane assertion
      // (eclipse-sumo/sumo#4580, #18009, #18013; Debian's SUMO 1.15 keeps asserts).
      "--time-to-teleport", std::to_string(kTeleportSeconds), "--ignore-route-errors", "true",
      "--no-step-log", "true",
      // SUMO's warnings go to the simulator process's stderr, which NavigationEnv appends to
      // the run's sumo.log: the lines before a fault name the vehicles and lanes involved.
      "--duration-log.disable", "true"};
  std::vector<std::string> first = sumo_options;
  first.insert(first.end(), {"--seed", "1"});
  try {
    impl_->session.start(first);
    network_ = std::make_unique<RoadNetwork>(RoadNetwork::from_simulation());
  } catch (const SimulationError& e) {
    throw DataError("env.net_file '" + net_file_ + "': " + e.what());
  } catch (const DataError& e) {
    throw DataError("env.net_file '" + net_file_ + "': " + e.what());
  }
  impl_->traffic = std::make_unique<TrafficManager>(options_, *network_, impl_->rng);
  impl_->sumo_options = std::move(sumo_options);
  lane_shapes_ = network_->lane_shapes();
  index_edges();
}

void InProcessEnv::index_edges() {
  const auto& lanes = network_->lanes();
  const auto& edges = network_->edges();
  impl_->edge_midpoints.resize(edges.size());
  for (std::size_t e = 0; e < edges.size(); ++e) {
    if (edges[e].lanes.empty()) continue;
    const LaneInfo& l = lanes[edges[e].lanes.front()];
    impl_->edge_midpoints[e] = point_along(l.shape, 0.5 * polyline_length(l.shape));
    if (!edges[e].drivable) continue;
    impl_->destination_edges.push_back(static_cast<int>(e));
    if (l.length >= kMinStartEdgeLength) impl_->start_edges.push_back(static_cast<int>(e));
  }
  if (impl_->start_edges.empty())
    throw DataError("env.net_file '" + net_file_ + "': no drivable edge of at least " +
                    std::to_string(kMinStartEdgeLength) + " m to start a route on");
}

InProcessEnv::~InProcessEnv() = default;

int InProcessEnv::live_npc_count() const { return impl_->traffic->live_count(); }

std::vector<AgentState> InProcessEnv::npc_states() const { return impl_->traffic->states(); }

void InProcessEnv::arm_fault(int at_step, FaultKind kind) {
  impl_->fault_step = at_step;
  impl_->fault_kind = kind;
}

Observation InProcessEnv::reset(std::uint64_t seed) {
  if (options_.probe == ProbeKind::none) return reset(seed, ScenarioSpec{});
  // The probe's scene from the episode's own random source (drawn before the rest of it).
  Rng draws;
  draws.engine.seed(derive_seed(episode_seed(seed), "probe"));
  return reset(seed, probe_scenario(
                         options_.probe, *network_, [&] { return draws.uniform(); }, options_));
}

std::uint64_t InProcessEnv::episode_seed(std::uint64_t seed) const {
  return derive_seed(derive_seed(root_seed_, "env"), seed);
}

std::string InProcessEnv::sumo_seed(std::uint64_t seed) const {
  return std::to_string(derive_seed(episode_seed(seed), "sumo") % kSumoSeedModulus);
}

void InProcessEnv::setup_vehicle_types() {
  Impl& m = *impl_;
  try {
    sumo::VehicleType::copy("DEFAULT_VEHTYPE", kEgoType);
    sumo::VehicleType::setLength(kEgoType, options_.ego_length);
    sumo::VehicleType::setWidth(kEgoType, options_.ego_width);
    // Followers keep the gap a leader braking this hard needs: the ego brakes at up to
    // env.max_brake, above SUMO's default 4.5 m/s^2 that they would otherwise assume.
    sumo::VehicleType::setEmergencyDecel(
        kEgoType, std::max(options_.max_brake, sumo::VehicleType::getEmergencyDecel(kEgoType)));
    sumo::VehicleType::setDecel(kEgoType, options_.max_brake);
    sumo::VehicleType::copy("DEFAULT_VEHTYPE", kNpcType);
    if (options_.traffic == TrafficKind::paper) {
      sumo::VehicleType::setSpeedDeviation(kNpcType, 0.0);  // per NPC, uniform (TrafficManager)
      sumo::VehicleType::setImperfection(kNpcType, 0.0);    // no dawdling
      sumo::VehicleType::setTau(kNpcType, options_.npc_headway);
    } else {
      sumo::VehicleType::setSpeedDeviation(kNpcType, options_.speed_factor_dev);
    }
    m.npc_length = sumo::VehicleType::getLength(kNpcType);
    m.npc_width = sumo::VehicleType::getWidth(kNpcType);
  } catch (const std::exception& e) {
    m.session.mark_broken();
    throw SimulationError(std::string("SUMO: cannot set up vehicle types: ") + e.what());
  }
}

bool InProcessEnv::try_random_route(LanePath* path, double* length) {
  Impl& m = *impl_;
  const RoadNetwork& net = *network_;
  const int e0 = m.start_edges[m.rng.index(m.start_edges.size())];
  const EdgeInfo& edge = net.edges()[e0];
  std::vector<int> drivable;
  for (int l : edge.lanes)
    if (net.lanes()[l].drivable) drivable.push_back(l);
  const LaneInfo& lane = net.lanes()[drivable[m.rng.index(drivable.size())]];
  const double start_pos = m.rng.uniform(kStartPosMin, kStartPosMax) * lane.length;
  const double target = m.rng.uniform(options_.route_length_min, options_.route_length_max);
  const int goal = m.destination_edges[m.rng.index(m.destination_edges.size())];
  if (goal == e0) return false;
  // The goal edge must be within reach of the target length as the crow flies.
  if (distance(m.edge_midpoints[goal], m.edge_midpoints[e0]) > target + lane.length) return false;
  libsumo::TraCIStage r;
  try {
    r = sumo::Simulation::findRoute(edge.id, net.edges()[goal].id, kEgoType);
  } catch (const std::exception&) {
    return false;
  }
  if (r.edges.empty()) return false;
  LanePath candidate;
  try {
    candidate = net.lane_path(r.edges, start_pos, lane.index);
  } catch (const DataError&) {
    return false;
  }
  if (candidate.length < target) return false;
  const double len = goal_outside_junction(target, candidate, options_.route_length_min,
                                           options_.route_length_max);
  if (len < options_.route_length_min || len > options_.route_length_max) return false;
  *path = std::move(candidate);
  *length = len;
  return true;
}

void InProcessEnv::choose_route(const ScenarioSpec& scenario) {
  Impl& m = *impl_;
  LanePath lane_path;
  double route_len = 0.0;
  if (!scenario.route_edges.empty()) {
    lane_path = network_->lane_path(scenario.route_edges, scenario.start_pos, scenario.start_lane);
    route_len = scenario.route_length > 0.0 ? std::min(scenario.route_length, lane_path.length)
                                            : lane_path.length;
  } else {
    bool found = false;
    for (int attempt = 0; attempt < kRouteTries && !found; ++attempt)
      found = try_random_route(&lane_path, &route_len);
    if (!found)
      throw SimulationError("no route of length " + std::to_string(options_.route_length_min) +
                            ".." + std::to_string(options_.route_length_max) + " m found in " +
                            std::to_string(kRouteTries) + " draws on '" + net_file_ +
                            "' (env.route_length_min/max too large for this network?)");
  }
  route_path_ = features::Path(cut_polyline(lane_path.points, 0.0, route_len));
  route_edges_ = lane_path.edges;
  m.lane_path = std::move(lane_path);
  m.tracker = features::PathTracker(route_path_);
  m.region = bounds_of(route_path_.points());
  m.junctions = junction_spans(route_path_, *network_);
}

void InProcessEnv::insert_ego(const ScenarioSpec& scenario) {
  Impl& m = *impl_;
  const double h0 = route_path_.heading_at(0.0);
  const Vec2 p0 = route_path_.points().front();
  m.ego = EgoState{};
  m.ego.x = p0.x - std::sin(h0) * scenario.ego_lateral_offset;
  m.ego.y = p0.y + std::cos(h0) * scenario.ego_lateral_offset;
  m.ego.yaw = features::wrap_angle(h0 + scenario.ego_yaw_offset);
  m.ego.speed = std::clamp(scenario.ego_speed, 0.0, options_.max_speed);
  const LaneInfo& start_lane = network_->lanes()[m.lane_path.start_lane];
  try {
    sumo::Route::add(kEgoRoute, route_edges_);
    sumo::Vehicle::add(kEgoId, kEgoRoute, kEgoType, "now", std::to_string(start_lane.index), "0",
                       "0");
    sumo::Vehicle::setSpeedMode(kEgoId, kSpeedModeEgo);
    sumo::Vehicle::setLaneChangeMode(kEgoId, kLaneChangeModeOff);
    m.tracker.reset({m.ego.x, m.ego.y});
    place_ego();
    if (m.ego.speed > 0.0) sumo::Vehicle::setPreviousSpeed(kEgoId, m.ego.speed);
  } catch (const std::exception& e) {
    m.session.mark_broken();
    throw SimulationError(std::string("SUMO: cannot insert the ego: ") + e.what());
  }
}

Observation InProcessEnv::reset(std::uint64_t seed, const ScenarioSpec& scenario) {
  Impl& m = *impl_;
  m.rng.engine.seed(derive_seed(episode_seed(seed), "scenario"));
  std::vector<std::string> opts = m.sumo_options;
  opts.insert(opts.end(), {"--seed", sumo_seed(seed)});
  done_ = true;
  m.session.start(opts);
  step_count_ = 0;
  m.max_steps = static_cast<int>(std::llround(options_.max_episode_seconds / options_.dt));
  setup_vehicle_types();
  choose_route(scenario);
  insert_ego(scenario);
  const bool random_npcs = scenario.route_edges.empty() || scenario.random_npcs;
  m.traffic->begin_episode(route_path_.points(), m.region, m.npc_length, m.npc_width, random_npcs);
  try {
    for (const NpcSpec& spec : scenario.npcs) m.traffic->add_staged(spec);
  } catch (const DataError&) {
    throw;
  } catch (const std::exception& e) {
    m.session.mark_broken();
    throw SimulationError(std::string("SUMO: cannot insert a staged NPC: ") + e.what());
  }
  m.traffic->fill_at_reset({m.ego.x, m.ego.y});
  try {
    sumo::Simulation::step();
  } catch (const std::exception& e) {
    m.session.mark_broken();
    throw SimulationError(std::string("SUMO failed on the first step: ") + e.what());
  }
  m.traffic->read(0.0);
  m.traffic->drop_uninserted();
  m.tracker.reset({m.ego.x, m.ego.y});
  last_obs_ = observe(0.0);
  m.prev_abs_lateral = std::abs(last_obs_.path_features[1]);
  done_ = false;
  return last_obs_;
}

}  // namespace gin::envs
