#include "envs/sumo/in_process_env.h"

#include "envs/sumo/sumo_api.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "envs/ego_model.h"
#include "envs/probes.h"
#include "envs/route_corridor.h"
#include "envs/rule_driver.h"
#include "envs/sumo/ego_lanes.h"
#include "envs/sumo/sim_util.h"
#include "envs/sumo/sumo_session.h"
#include "envs/sumo/traffic_manager.h"
#include "gin/error.h"
#include "gin/geometry/box.h"
#include "gin/seed.h"

namespace gin::envs {
namespace {

constexpr const char* kEgoId = "ego";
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

struct InProcessEnv::Impl {
  explicit Impl(const std::string& owner) : session(owner) {}

  SumoSession session;
  Rng rng;
  std::unique_ptr<TrafficManager> traffic;  // once the network is read; draws from rng
  std::vector<std::string> sumo_options;    // without --seed
  std::vector<int> start_edges;             // drivable edges long enough to start on
  std::vector<int> destination_edges;       // drivable edges
  std::vector<Vec2> edge_midpoints;         // per edge
  features::PathTracker tracker;
  LanePath lane_path;   // of the current route (its lanes for the map matching)
  PathSpans junctions;  // of the current route (the leader block's junction distance)
  Bounds region;
  EgoState ego;
  double prev_abs_lateral = 0.0;
  int max_steps = 0;
  int fault_step = -1;
  FaultKind fault_kind = FaultKind::kSumoError;
  double npc_length = 5.0;
  double npc_width = 1.8;
};

void link_sumo_assertions();  // envs/sumo/sumo_assert.cpp

InProcessEnv::InProcessEnv(const EnvOptions& options, std::uint64_t root_seed)
    : impl_(std::make_unique<Impl>("InProcessEnv")), options_(options), root_seed_(root_seed) {
  link_sumo_assertions();  // keeps SUMO's assertions from aborting the process
  GIN_CHECK(options_.dt > 0.0, "env.dt must be positive, got " << options_.dt);
  GIN_CHECK(options_.route_length_min <= options_.route_length_max,
            "env.route_length_min must not exceed env.route_length_max");
  net_file_ = !options_.net_file.empty()          ? options_.net_file
              : options_.probe != ProbeKind::none ? probe_net_file()
                                                  : default_net_file();
  if (!std::ifstream(net_file_).good())
    throw DataError("env.net_file: cannot read the SUMO network '" + net_file_ + "'");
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

void InProcessEnv::inject_fault(int at_step, FaultKind kind) {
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

void InProcessEnv::place_ego() {
  Impl& m = *impl_;
  const double half = 0.5 * options_.ego_length;
  const Vec2 front{m.ego.x + half * std::cos(m.ego.yaw), m.ego.y + half * std::sin(m.ego.yaw)};
  EgoPlacement at;  // "sumo": SUMO matches
  if (options_.ego_placement == "route")
    at = place_on_route(*network_, m.lane_path, route_path_, m.tracker.last().s, front);
  else if (options_.ego_placement == "nearest")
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
    r.info.reason = "collision";
    r.info.collision_with = hit->id;
    r.info.collision_speed = std::hypot(obs.frame.ego.vx - hit->vx, obs.frame.ego.vy - hit->vy);
    r.cost = std::clamp(options_.collision_cost_per_speed * r.info.collision_speed,
                        options_.collision_cost_min, options_.collision_cost_max);
    r.terminated = true;
  } else if (at_goal) {
    r.info.reason = "goal";
    r.terminated = true;
  } else if (off_carriageway(*network_, m.lane_path, m.tracker.last().s, {m.ego.x, m.ego.y},
                             obs.path_features[1], options_.off_lane_threshold)) {
    r.info.reason = "off_carriageway";
    r.cost = options_.off_road_cost;
    r.terminated = true;
  } else if (!m.region.contains({m.ego.x, m.ego.y}, options_.region_margin)) {
    r.info.reason = "off_region";
    r.cost = options_.off_road_cost;
    r.terminated = true;
  } else if (step_count_ >= m.max_steps) {
    r.info.reason = "time_limit";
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
                       (r.info.reason == "goal" ? w.success : 0.0) - w.cost * r.cost;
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
    r.info.reason = "sim_error";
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
