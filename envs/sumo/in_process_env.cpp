#include "envs/sumo/in_process_env.h"

#include <libsumo/libsumo.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <stdexcept>
#include <unordered_map>

#include "envs/ego_model.h"
#include "envs/sumo/sumo_session.h"
#include "gin/error.h"
#include "gin/geometry/box.h"
#include "gin/seed.h"

namespace gin::envs {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr const char* kEgoId = "ego";
constexpr const char* kEgoType = "gin_ego";
constexpr const char* kNpcType = "gin_npc";
constexpr const char* kEgoRoute = "gin_ego_route";
constexpr int kSpeedModeIgnoreRules = 7;  // safe speed, accel, decel; no right of way, no red
constexpr int kSpeedModeEgo = 0;          // the ego is moved by moveToXY only
constexpr int kLaneChangeModeOff = 0;
constexpr int kKeepRouteFree = 2;          // moveToXY: map onto any lane
constexpr int kRouteTries = 300;           // random start/goal draws before giving up
constexpr int kSpawnTries = 40;            // draws per NPC insertion
constexpr int kNpcRouteTries = 4;          // random destinations per NPC
constexpr double kSpawnSpacing = 10.0;     // m between candidate spawn points along a lane
constexpr double kSpawnLaneEndMargin = 5.0;  // m kept free at both lane ends
constexpr double kSpawnVehicleGap = 10.0;  // m, bumper region kept free in the same lane
constexpr double kSpawnSameLaneWidth = 2.0;  // m across within which a vehicle shares the lane
constexpr double kSpawnSideGap = 3.0;      // m from vehicles in other lanes
constexpr int kSpawnFailuresAtReset = 10;  // failed insertions before giving up at reset ...
constexpr int kSpawnFailuresPerStep = 2;   // ... and in one step
constexpr double kMaxPendingSeconds = 3.0; // an NPC not inserted by then is dropped
// s an NPC may stand blocked before SUMO teleports it away (dissolves the gridlocks of dense
// grids); a teleporting NPC is removed and replaced by the environment.
constexpr int kTeleportSeconds = 10;
// A managed NPC that moves less than kStuckNpcDistance in kStuckNpcSeconds is removed and
// replaced: the same remedy as SUMO's teleport, for the NPCs that teleporting does not reach
// (vehicles queued behind a blocked one, or waiting for a gap the ego's presence never opens).
constexpr double kStuckNpcSeconds = 10.0;
constexpr double kStuckNpcDistance = 1.0;  // m
constexpr double kGoalInternalMargin = 2.0;  // m: goals are moved out of junctions by this
constexpr double kMinStartEdgeLength = 15.0; // m: shorter edges are not used as route starts
constexpr double kStartPosMin = 0.05;      // share of the start lane before the start point ...
constexpr double kStartPosMax = 0.6;       // ... drawn uniformly in [min, max]
constexpr std::uint64_t kSumoSeedModulus = 1000000000ULL;

double deg_to_yaw(double compass_deg) {
  return features::wrap_angle(kPi / 2.0 - compass_deg * kPi / 180.0);
}
double yaw_to_deg(double yaw) {
  double deg = 90.0 - yaw * 180.0 / kPi;
  deg = std::fmod(deg, 360.0);
  if (deg < 0.0) deg += 360.0;
  return deg;
}

/// Uniform doubles and integers from a 64-bit engine, independent of the standard library's
/// distribution implementations (so sequences are the same on every platform).
struct Rng {
  std::mt19937_64 engine;
  double uniform() { return static_cast<double>(engine() >> 11) * (1.0 / 9007199254740992.0); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  std::size_t index(std::size_t n) { return static_cast<std::size_t>(engine() % n); }
};

struct SpawnPoint {
  int lane = -1;     // into RoadNetwork::lanes()
  double pos = 0.0;  // m along the lane
  Vec2 xy;
  double heading = 0.0;  // rad, lane direction there
};

struct Npc {
  std::string sumo_id;
  std::int64_t id = -1;
  double length = 5.0;
  double width = 1.8;
  double added_time = 0.0;
  bool inserted = false;
  bool managed = true;  // removed and re-inserted by the environment
  bool hold = false;
  bool have_prev = false;
  bool collided = false;  // with another NPC (SUMO's list): removed and replaced
  Vec2 anchor;               // where it was at anchor_time (jam detection)
  double anchor_time = -1.0;  // s; -1: not yet set
  AgentState state;  // latest, centre based
};

double distance(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

double distance_to_polyline(Vec2 p, const Polyline& line) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Vec2 a = line[i], b = line[i + 1];
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double l2 = dx * dx + dy * dy;
    const double t = l2 > 0.0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / l2, 0.0, 1.0)
                              : 0.0;
    best = std::min(best, std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy)));
  }
  return best;
}

}  // namespace

struct InProcessEnv::Impl {
  explicit Impl(const std::string& owner) : session(owner) {}

  SumoSession session;
  Rng rng;
  std::vector<std::string> sumo_options;  // without --seed
  std::vector<SpawnPoint> all_spawn_points;
  std::vector<SpawnPoint> episode_spawn_points;
  std::vector<int> start_edges;         // drivable edges long enough to start on
  std::vector<int> destination_edges;   // drivable edges
  std::vector<Vec2> edge_midpoints;     // per edge
  std::vector<Npc> npcs;                // sorted by id
  std::unordered_map<std::string, std::size_t> npc_index;  // sumo id -> position in npcs
  std::int64_t next_npc_id = 1;
  bool random_npcs = true;
  features::PathTracker tracker;
  Bounds region;
  EgoState ego;
  double prev_abs_lateral = 0.0;
  int max_steps = 0;
  int fault_step = -1;
  FaultKind fault_kind = FaultKind::kSumoError;
  double npc_length = 5.0;
  double npc_width = 1.8;

  void rebuild_npc_index() {
    npc_index.clear();
    for (std::size_t i = 0; i < npcs.size(); ++i) npc_index[npcs[i].sumo_id] = i;
  }
};

void link_sumo_assertions();  // envs/sumo/sumo_assert.cpp

InProcessEnv::InProcessEnv(const EnvOptions& options, std::uint64_t root_seed)
    : impl_(std::make_unique<Impl>("InProcessEnv")), options_(options), root_seed_(root_seed) {
  link_sumo_assertions();  // keeps SUMO's assertions from aborting the process
  GIN_CHECK(options_.dt > 0.0, "env.dt must be positive, got " << options_.dt);
  GIN_CHECK(options_.route_length_min <= options_.route_length_max,
            "env.route_length_min must not exceed env.route_length_max");
  net_file_ = options_.net_file.empty() ? default_net_file() : options_.net_file;
  if (!std::ifstream(net_file_).good())
    throw DataError("env.net_file: cannot read the SUMO network '" + net_file_ + "'");
  impl_->sumo_options = {"-n", net_file_,
                         "--step-length", std::to_string(options_.dt),
                         "--routing-algorithm", "astar",
                         "--collision.action", "warn",
                         "--collision.check-junctions", "true",
                         "--collision.mingap-factor", "0",
                         // No "--lanechange.duration": continuous lane changes are a known
                         // trigger of an assertion in MSVehicle::getBackPositionOnLane that
                         // aborts the process (Debian's SUMO 1.15 keeps asserts;
                         // eclipse-sumo/sumo#4580). The same assertion still fired once in a
                         // 3000-step GIN run without them, from a path not identified here;
                         // `gin train --restarts N` resumes such a run from its checkpoint.
                         "--time-to-teleport", std::to_string(kTeleportSeconds),
                         "--ignore-route-errors", "true",
                         "--no-step-log", "true",
                         "--no-warnings", "true",
                         "--duration-log.disable", "true"};
  std::vector<std::string> first = impl_->sumo_options;
  first.insert(first.end(), {"--seed", "1"});
  try {
    impl_->session.start(first);
    network_ = std::make_unique<RoadNetwork>(RoadNetwork::from_simulation());
  } catch (const SimulationError& e) {
    throw DataError("env.net_file '" + net_file_ + "': " + e.what());
  } catch (const DataError& e) {
    throw DataError("env.net_file '" + net_file_ + "': " + e.what());
  }
  lane_shapes_ = network_->lane_shapes();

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
  for (std::size_t i = 0; i < lanes.size(); ++i) {
    const LaneInfo& l = lanes[i];
    if (l.internal || !l.drivable) continue;
    const double len = polyline_length(l.shape);
    for (double s = kSpawnLaneEndMargin; s <= len - kSpawnLaneEndMargin; s += kSpawnSpacing)
    {
      const Vec2 a = point_along(l.shape, std::max(0.0, s - 0.5));
      const Vec2 b = point_along(l.shape, std::min(len, s + 0.5));
      impl_->all_spawn_points.push_back(
          {static_cast<int>(i), s, point_along(l.shape, s), std::atan2(b.y - a.y, b.x - a.x)});
    }
  }
  if (impl_->start_edges.empty())
    throw DataError("env.net_file '" + net_file_ + "': no drivable edge of at least " +
                    std::to_string(kMinStartEdgeLength) + " m to start a route on");
}

InProcessEnv::~InProcessEnv() = default;

int InProcessEnv::live_npc_count() const {
  int n = 0;
  for (const Npc& npc : impl_->npcs) n += npc.inserted ? 1 : 0;
  return n;
}

std::vector<AgentState> InProcessEnv::npc_states() const {
  std::vector<AgentState> out;
  for (const Npc& npc : impl_->npcs)
    if (npc.inserted) out.push_back(npc.state);
  return out;
}

void InProcessEnv::inject_fault(int at_step, FaultKind kind) {
  impl_->fault_step = at_step;
  impl_->fault_kind = kind;
}

Observation InProcessEnv::reset(std::uint64_t seed) { return reset(seed, ScenarioSpec{}); }

namespace {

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

}  // namespace

Observation InProcessEnv::reset(std::uint64_t seed, const ScenarioSpec& scenario) {
  Impl& m = *impl_;
  const std::uint64_t episode_seed = derive_seed(derive_seed(root_seed_, "env"), seed);
  m.rng.engine.seed(derive_seed(episode_seed, "scenario"));
  std::vector<std::string> opts = m.sumo_options;
  opts.insert(opts.end(),
              {"--seed", std::to_string(derive_seed(episode_seed, "sumo") % kSumoSeedModulus)});
  done_ = true;
  m.session.start(opts);
  m.npcs.clear();
  m.npc_index.clear();
  m.next_npc_id = 1;
  step_count_ = 0;
  m.max_steps = static_cast<int>(std::llround(options_.max_episode_seconds / options_.dt));

  try {
    libsumo::VehicleType::copy("DEFAULT_VEHTYPE", kEgoType);
    libsumo::VehicleType::setLength(kEgoType, options_.ego_length);
    libsumo::VehicleType::setWidth(kEgoType, options_.ego_width);
    libsumo::VehicleType::copy("DEFAULT_VEHTYPE", kNpcType);
    libsumo::VehicleType::setSpeedDeviation(kNpcType, options_.speed_factor_dev);
    m.npc_length = libsumo::VehicleType::getLength(kNpcType);
    m.npc_width = libsumo::VehicleType::getWidth(kNpcType);
  } catch (const std::exception& e) {
    m.session.mark_broken();
    throw SimulationError(std::string("SUMO: cannot set up vehicle types: ") + e.what());
  }

  const RoadNetwork& net = *network_;
  LanePath lane_path;
  double route_len = 0.0;
  if (!scenario.route_edges.empty()) {
    lane_path = net.lane_path(scenario.route_edges, scenario.start_pos, scenario.start_lane);
    route_len = scenario.route_length > 0.0 ? std::min(scenario.route_length, lane_path.length)
                                            : lane_path.length;
    m.random_npcs = scenario.random_npcs;
  } else {
    m.random_npcs = true;
    bool found = false;
    for (int attempt = 0; attempt < kRouteTries && !found; ++attempt) {
      const int e0 = m.start_edges[m.rng.index(m.start_edges.size())];
      const EdgeInfo& edge = net.edges()[e0];
      std::vector<int> drivable;
      for (int l : edge.lanes)
        if (net.lanes()[l].drivable) drivable.push_back(l);
      const LaneInfo& lane = net.lanes()[drivable[m.rng.index(drivable.size())]];
      const double start_pos = m.rng.uniform(kStartPosMin, kStartPosMax) * lane.length;
      const double target = m.rng.uniform(options_.route_length_min, options_.route_length_max);
      const int goal = m.destination_edges[m.rng.index(m.destination_edges.size())];
      if (goal == e0) continue;
      // The goal edge must be within reach of the target length as the crow flies.
      if (distance(m.edge_midpoints[goal], m.edge_midpoints[e0]) > target + lane.length) continue;
      libsumo::TraCIStage r;
      try {
        r = libsumo::Simulation::findRoute(edge.id, net.edges()[goal].id, kEgoType);
      } catch (const std::exception&) {
        continue;
      }
      if (r.edges.empty()) continue;
      LanePath candidate;
      try {
        candidate = net.lane_path(r.edges, start_pos, lane.index);
      } catch (const DataError&) {
        continue;
      }
      if (candidate.length < target) continue;
      const double len = goal_outside_junction(target, candidate, options_.route_length_min,
                                               options_.route_length_max);
      if (len < options_.route_length_min || len > options_.route_length_max) continue;
      lane_path = std::move(candidate);
      route_len = len;
      found = true;
    }
    if (!found)
      throw SimulationError("no route of length " + std::to_string(options_.route_length_min) +
                            ".." + std::to_string(options_.route_length_max) + " m found in " +
                            std::to_string(kRouteTries) + " draws on '" + net_file_ +
                            "' (env.route_length_min/max too large for this network?)");
  }
  route_path_ = features::Path(cut_polyline(lane_path.points, 0.0, route_len));
  route_edges_ = lane_path.edges;
  m.tracker = features::PathTracker(route_path_);
  m.region = Bounds{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                    -std::numeric_limits<double>::infinity(),
                    -std::numeric_limits<double>::infinity()};
  for (const Vec2& p : route_path_.points()) {
    m.region.min_x = std::min(m.region.min_x, p.x);
    m.region.min_y = std::min(m.region.min_y, p.y);
    m.region.max_x = std::max(m.region.max_x, p.x);
    m.region.max_y = std::max(m.region.max_y, p.y);
  }

  // Ego at the route start.
  const double h0 = route_path_.heading_at(0.0);
  const Vec2 p0 = route_path_.points().front();
  m.ego = EgoState{};
  m.ego.x = p0.x - std::sin(h0) * scenario.ego_lateral_offset;
  m.ego.y = p0.y + std::cos(h0) * scenario.ego_lateral_offset;
  m.ego.yaw = features::wrap_angle(h0 + scenario.ego_yaw_offset);
  m.ego.speed = std::clamp(scenario.ego_speed, 0.0, options_.max_speed);
  const LaneInfo& start_lane = net.lanes()[lane_path.start_lane];
  try {
    libsumo::Route::add(kEgoRoute, route_edges_);
    libsumo::Vehicle::add(kEgoId, kEgoRoute, kEgoType, "now", std::to_string(start_lane.index),
                          "0", "0");
    libsumo::Vehicle::setSpeedMode(kEgoId, kSpeedModeEgo);
    libsumo::Vehicle::setLaneChangeMode(kEgoId, kLaneChangeModeOff);
    const double half = 0.5 * options_.ego_length;
    libsumo::Vehicle::moveToXY(kEgoId, "", -1, m.ego.x + half * std::cos(m.ego.yaw),
                               m.ego.y + half * std::sin(m.ego.yaw), yaw_to_deg(m.ego.yaw),
                               kKeepRouteFree);
    if (m.ego.speed > 0.0) libsumo::Vehicle::setPreviousSpeed(kEgoId, m.ego.speed);
  } catch (const std::exception& e) {
    m.session.mark_broken();
    throw SimulationError(std::string("SUMO: cannot insert the ego: ") + e.what());
  }

  // Candidate NPC positions near the route.
  m.episode_spawn_points.clear();
  for (const SpawnPoint& sp : m.all_spawn_points) {
    const double dx = std::max({m.region.min_x - sp.xy.x, 0.0, sp.xy.x - m.region.max_x});
    const double dy = std::max({m.region.min_y - sp.xy.y, 0.0, sp.xy.y - m.region.max_y});
    if (std::hypot(dx, dy) > options_.npc_route_distance) continue;
    if (distance_to_polyline(sp.xy, route_path_.points()) <= options_.npc_route_distance)
      m.episode_spawn_points.push_back(sp);
  }

  try {
    for (const NpcSpec& spec : scenario.npcs) {
      const int lane = net.lane_index(spec.lane);
      if (lane < 0) throw DataError("staged NPC: unknown lane '" + spec.lane + "'");
      const LaneInfo& l = net.lanes()[lane];
      Npc npc;
      npc.id = m.next_npc_id++;
      npc.sumo_id = "npc." + std::to_string(npc.id);
      npc.length = m.npc_length;
      npc.width = m.npc_width;
      npc.managed = false;
      npc.hold = spec.hold;
      npc.state.id = npc.id;
      const Vec2 at = point_along(l.shape, spec.pos);
      npc.state.x = at.x;
      npc.state.y = at.y;
      const std::string route_id = npc.sumo_id + ".route";
      libsumo::Route::add(route_id, spec.route.empty()
                                        ? std::vector<std::string>{net.edges()[l.edge].id}
                                        : spec.route);
      libsumo::Vehicle::add(npc.sumo_id, route_id, kNpcType, "now", std::to_string(l.index),
                            std::to_string(spec.pos), std::to_string(spec.speed));
      if (!spec.lane_changes) libsumo::Vehicle::setLaneChangeMode(npc.sumo_id, kLaneChangeModeOff);
      if (spec.hold) libsumo::Vehicle::setSpeed(npc.sumo_id, 0.0);
      m.npcs.push_back(npc);
    }
  } catch (const DataError&) {
    throw;
  } catch (const std::exception& e) {
    m.session.mark_broken();
    throw SimulationError(std::string("SUMO: cannot insert a staged NPC: ") + e.what());
  }
  m.rebuild_npc_index();
  if (m.random_npcs) top_up_npcs(options_.npc_start_clearance, 0.0, kSpawnFailuresAtReset);

  try {
    libsumo::Simulation::step();
  } catch (const std::exception& e) {
    m.session.mark_broken();
    throw SimulationError(std::string("SUMO failed on the first step: ") + e.what());
  }
  read_npcs(0.0);
  // NPCs SUMO could not insert at once are dropped: later ones enter far from the ego.
  for (Npc& npc : m.npcs)
    if (npc.managed && !npc.inserted) {
      libsumo::Vehicle::remove(npc.sumo_id);
      npc.sumo_id.clear();
    }
  m.npcs.erase(std::remove_if(m.npcs.begin(), m.npcs.end(),
                              [](const Npc& n) { return n.sumo_id.empty(); }),
               m.npcs.end());
  m.rebuild_npc_index();
  m.tracker.reset({m.ego.x, m.ego.y});
  last_obs_ = observe(0.0);
  m.prev_abs_lateral = std::abs(last_obs_.path_features[1]);
  done_ = false;
  return last_obs_;
}

bool InProcessEnv::spawn_npc(double min_distance, double time) {
  Impl& m = *impl_;
  const RoadNetwork& net = *network_;
  const std::vector<SpawnPoint>& points =
      m.episode_spawn_points.empty() ? m.all_spawn_points : m.episode_spawn_points;
  if (points.empty()) return false;
  const Vec2 ego{m.ego.x, m.ego.y};
  for (int attempt = 0; attempt < kSpawnTries; ++attempt) {
    const SpawnPoint& sp = points[m.rng.index(points.size())];
    const double d = distance(sp.xy, ego);
    if (d < min_distance || d > options_.npc_radius) continue;
    // Clear of every vehicle: a long gap in the candidate's lane, a short one beside it.
    const double hc = std::cos(sp.heading), hs = std::sin(sp.heading);
    auto blocks = [&](Vec2 q) {
      const double dx = q.x - sp.xy.x, dy = q.y - sp.xy.y;
      const double along = dx * hc + dy * hs;
      const double across = -dx * hs + dy * hc;
      return std::abs(across) < kSpawnSameLaneWidth ? std::abs(along) < kSpawnVehicleGap
                                                    : std::hypot(along, across) < kSpawnSideGap;
    };
    bool clear = !blocks(ego);
    for (const Npc& other : m.npcs)
      if (clear && blocks({other.state.x, other.state.y})) clear = false;
    if (!clear) continue;
    const LaneInfo& lane = net.lanes()[sp.lane];
    const std::string& edge = net.edges()[lane.edge].id;
    std::vector<std::string> route{edge};
    for (int k = 0; k < kNpcRouteTries; ++k) {
      const int dest = m.destination_edges[m.rng.index(m.destination_edges.size())];
      if (dest == lane.edge) continue;
      const libsumo::TraCIStage r =
          libsumo::Simulation::findRoute(edge, net.edges()[dest].id, kNpcType);
      if (!r.edges.empty()) {
        route = r.edges;
        break;
      }
    }
    Npc npc;
    npc.id = m.next_npc_id++;
    npc.sumo_id = "npc." + std::to_string(npc.id);
    npc.length = m.npc_length;
    npc.width = m.npc_width;
    npc.added_time = time;
    npc.state.id = npc.id;
    npc.state.x = sp.xy.x;
    npc.state.y = sp.xy.y;
    const std::string route_id = npc.sumo_id + ".route";
    libsumo::Route::add(route_id, route);
    libsumo::Vehicle::add(npc.sumo_id, route_id, kNpcType, "now", std::to_string(lane.index),
                          std::to_string(sp.pos), "max");
    if (m.rng.uniform() < options_.ignore_rules_probability)
      libsumo::Vehicle::setSpeedMode(npc.sumo_id, kSpeedModeIgnoreRules);
    m.npc_index[npc.sumo_id] = m.npcs.size();
    m.npcs.push_back(std::move(npc));
    return true;
  }
  return false;
}

void InProcessEnv::top_up_npcs(double min_distance, double time, int max_failures) {
  Impl& m = *impl_;
  int managed = 0;
  for (const Npc& npc : m.npcs) managed += npc.managed ? 1 : 0;
  int failures = 0;
  for (int k = managed; k < options_.npc_count && failures < max_failures; ++k)
    if (!spawn_npc(min_distance, time)) ++failures;
}

void InProcessEnv::read_npcs(double time) {
  Impl& m = *impl_;
  for (const std::string& id : libsumo::Simulation::getDepartedIDList()) {
    const auto it = m.npc_index.find(id);
    if (it != m.npc_index.end()) m.npcs[it->second].inserted = true;
  }
  bool erased = false;
  for (const std::string& id : libsumo::Simulation::getArrivedIDList()) {
    const auto it = m.npc_index.find(id);
    if (it == m.npc_index.end()) continue;
    m.npcs[it->second].sumo_id.clear();  // marks for erasure
    erased = true;
  }
  if (erased) {
    m.npcs.erase(std::remove_if(m.npcs.begin(), m.npcs.end(),
                                [](const Npc& n) { return n.sumo_id.empty(); }),
                 m.npcs.end());
    m.rebuild_npc_index();
  }
  for (const std::string& id : libsumo::Simulation::getStartingTeleportIDList()) {
    const auto it = m.npc_index.find(id);
    if (it == m.npc_index.end()) continue;
    Npc& npc = m.npcs[it->second];
    npc.inserted = false;  // off the road while teleporting
    npc.have_prev = false;
    npc.collided = true;   // managed ones are removed and replaced by manage_npcs
  }
  for (const std::string& id : libsumo::Simulation::getEndingTeleportIDList()) {
    const auto it = m.npc_index.find(id);
    if (it != m.npc_index.end()) m.npcs[it->second].inserted = true;
  }
  const double dt = options_.dt;
  for (Npc& npc : m.npcs) {
    if (!npc.inserted) continue;
    const libsumo::TraCIPosition front = libsumo::Vehicle::getPosition(npc.sumo_id);
    const double yaw = deg_to_yaw(libsumo::Vehicle::getAngle(npc.sumo_id));
    const double speed = libsumo::Vehicle::getSpeed(npc.sumo_id);
    AgentState s;
    s.id = npc.id;
    const double c = std::cos(yaw), si = std::sin(yaw);
    s.x = front.x - 0.5 * npc.length * c;
    s.y = front.y - 0.5 * npc.length * si;
    s.yaw = yaw;
    s.vx = speed * c;
    s.vy = speed * si;
    s.length = npc.length;
    s.width = npc.width;
    if (npc.have_prev) {
      s.ax = (s.vx - npc.state.vx) / dt;
      s.ay = (s.vy - npc.state.vy) / dt;
      s.yaw_rate = features::wrap_angle(yaw - npc.state.yaw) / dt;
    } else {
      const double a = libsumo::Vehicle::getAcceleration(npc.sumo_id);
      s.ax = a * c;
      s.ay = a * si;
    }
    npc.state = s;
    npc.have_prev = true;
    if (npc.anchor_time < 0.0 || distance({s.x, s.y}, npc.anchor) > kStuckNpcDistance) {
      npc.anchor = {s.x, s.y};
      npc.anchor_time = time;
    }
  }
}

void InProcessEnv::manage_npcs(double time) {
  Impl& m = *impl_;
  const Vec2 ego{m.ego.x, m.ego.y};
  bool erased = false;
  for (Npc& npc : m.npcs) {
    if (!npc.managed) continue;
    const bool far = npc.inserted && distance({npc.state.x, npc.state.y}, ego) > options_.npc_radius;
    const bool stuck = !npc.inserted && time - npc.added_time > kMaxPendingSeconds;
    const bool jammed =
        npc.inserted && npc.anchor_time >= 0.0 && time - npc.anchor_time > kStuckNpcSeconds;
    if (!far && !stuck && !jammed && !npc.collided) continue;
    libsumo::Vehicle::remove(npc.sumo_id);
    npc.sumo_id.clear();
    erased = true;
  }
  if (erased) {
    m.npcs.erase(std::remove_if(m.npcs.begin(), m.npcs.end(),
                                [](const Npc& n) { return n.sumo_id.empty(); }),
                 m.npcs.end());
    m.rebuild_npc_index();
  }
  if (m.random_npcs)
    top_up_npcs(options_.npc_min_spawn_distance, time, kSpawnFailuresPerStep);
}

Observation InProcessEnv::observe(double time) {
  Impl& m = *impl_;
  Observation obs;
  obs.frame.time = time;
  obs.frame.ego = ego_agent_state(m.ego, options_.ego_length, options_.ego_width);
  const double r2 = options_.sensor_range * options_.sensor_range;
  for (const Npc& npc : m.npcs) {
    if (!npc.inserted) continue;
    const double dx = npc.state.x - m.ego.x, dy = npc.state.y - m.ego.y;
    if (dx * dx + dy * dy <= r2) obs.frame.agents.push_back(npc.state);
  }
  const features::PathProjection& proj = m.tracker.last();
  obs.path_features = features::path_tracking_features(route_path_, proj, {m.ego.x, m.ego.y},
                                                       m.ego.yaw, m.ego.speed,
                                                       options_.look_ahead)
                          .to_array();
  obs.route_progress = proj.s;
  return obs;
}

StepResult InProcessEnv::step(const std::array<double, 2>& action) {
  GIN_CHECK(!done_, "NavigationEnv::step() after the episode ended (or before reset()): "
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
    if (fault) throw std::runtime_error("injected SUMO fault at step " + std::to_string(step_count_));
    m.ego = step_ego(m.ego, action,
                     EgoModelOptions{options_.max_accel, options_.max_brake, options_.max_steer,
                                     options_.max_speed, options_.wheelbase},
                     options_.dt);
    const double half = 0.5 * options_.ego_length;
    libsumo::Vehicle::moveToXY(kEgoId, "", -1, m.ego.x + half * std::cos(m.ego.yaw),
                               m.ego.y + half * std::sin(m.ego.yaw), yaw_to_deg(m.ego.yaw),
                               kKeepRouteFree);
    libsumo::Simulation::step();
    read_npcs(time);
    for (const libsumo::TraCICollision& c : libsumo::Simulation::getCollisions()) {
      const bool ego_collider = c.collider == kEgoId, ego_victim = c.victim == kEgoId;
      if (ego_collider || ego_victim) {
        const auto it = m.npc_index.find(ego_collider ? c.victim : c.collider);
        if (it != m.npc_index.end()) sumo_collision_with = m.npcs[it->second].id;
        continue;
      }
      for (const std::string* id : {&c.collider, &c.victim}) {
        const auto it = m.npc_index.find(*id);
        if (it != m.npc_index.end()) m.npcs[it->second].collided = true;
      }
    }
    manage_npcs(time);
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

  m.tracker.update({m.ego.x, m.ego.y});
  r.observation = observe(time);
  const Observation& obs = r.observation;
  const double e_lat = obs.path_features[1];
  const double e_yaw = obs.path_features[2];
  r.info.route_progress = obs.route_progress;

  // Collision: the project's oriented-box test against every vehicle; SUMO's list as backstop.
  const geometry::OrientedBox ego_box = geometry::box_from_agent(obs.frame.ego);
  const double ego_reach = 0.5 * std::hypot(options_.ego_length, options_.ego_width);
  const AgentState* hit = nullptr;
  double hit_distance = std::numeric_limits<double>::infinity();
  for (const Npc& npc : m.npcs) {
    if (!npc.inserted) continue;
    const double d = std::hypot(npc.state.x - m.ego.x, npc.state.y - m.ego.y);
    if (d > ego_reach + 0.5 * std::hypot(npc.length, npc.width) || d >= hit_distance) continue;
    if (geometry::boxes_overlap(ego_box, geometry::box_from_agent(npc.state))) {
      hit = &npc.state;
      hit_distance = d;
    }
  }
  if (hit == nullptr && sumo_collision_with >= 0) {
    for (const Npc& npc : m.npcs)
      if (npc.id == sumo_collision_with) hit = &npc.state;
    r.info.collision_from_sumo = hit != nullptr;
  }

  const Vec2 goal = route_path_.points().back();
  const bool at_goal = std::hypot(m.ego.x - goal.x, m.ego.y - goal.y) <= options_.goal_radius;
  if (hit != nullptr) {
    r.info.reason = "collision";
    r.info.collision_with = hit->id;
    r.info.collision_speed =
        std::hypot(obs.frame.ego.vx - hit->vx, obs.frame.ego.vy - hit->vy);
    r.cost = std::clamp(options_.collision_cost_per_speed * r.info.collision_speed,
                        options_.collision_cost_min, options_.collision_cost_max);
    r.terminated = true;
  } else if (at_goal) {
    r.info.reason = "goal";
    r.terminated = true;
  } else if (std::abs(e_lat) > options_.off_lane_threshold) {
    r.info.reason = "off_lane";
    r.terminated = true;
  } else if (!m.region.contains({m.ego.x, m.ego.y}, options_.region_margin)) {
    r.info.reason = "off_region";
    r.terminated = true;
  } else if (step_count_ >= m.max_steps) {
    r.info.reason = "time_limit";
    r.truncated = true;
  }

  // Reward (REFERENCE.md): velocities along / across the path.
  const RewardOptions& w = options_.reward;
  const double v_lon = m.ego.speed * std::cos(e_yaw);
  const double v_lat = m.ego.speed * std::sin(e_yaw);
  const double steer = std::clamp(action[1], -1.0, 1.0);
  r.reward = w.speed * std::abs(v_lon) - w.lateral_speed * std::abs(v_lat) -
             w.lateral_error * std::abs(e_lat) +
             w.lateral_progress * (m.prev_abs_lateral - std::abs(e_lat)) -
             w.steer * std::abs(steer) * std::abs(v_lon) -
             w.heading * std::abs(e_yaw) * std::abs(v_lon) +
             (r.info.reason == "goal" ? w.success : 0.0);
  m.prev_abs_lateral = std::abs(e_lat);

  done_ = r.terminated || r.truncated;
  last_obs_ = r.observation;
  return r;
}

}  // namespace gin::envs
