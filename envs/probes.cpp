#include "envs/probes.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "gin/error.h"

#ifndef GIN_PROBE_MAP
#define GIN_PROBE_MAP "data/maps/probe.net.xml"
#endif

namespace gin::envs {
namespace {

// The probe map's names (scripts/make_probe_map.sh).
constexpr const char* kEntry = "A1B1";  // the ego's first edge, west of the junction
constexpr const char* kExit = "B1C1";   // its second edge, east of it
constexpr const char* kNorthbound[] = {"B0B1", "B1B2"};
constexpr const char* kSouthbound[] = {"B2B1", "B1B0"};

constexpr double kSpeedLimit = 13.89;                      // m/s on every probe lane
constexpr double kEgoStartPos = 10.0;                      // m along the entry edge
constexpr double kEgoSpeedMin = 5.0, kEgoSpeedMax = 12.0;  // m/s
constexpr double kNpcLength = 5.0;  // m, SUMO's default vehicle (the NPC type)
constexpr double kStandGapMin = 15.0, kStandGapMax = 60.0;      // m to the ego's front
constexpr double kStandMin = 5.0, kStandMax = 15.0;             // s before it drives off
constexpr double kLeaderGapMin = 20.0, kLeaderGapMax = 40.0;    // m
constexpr double kLeaderShareMin = 0.5, kLeaderShareMax = 0.8;  // of the limit
constexpr int kCrossersMin = 3, kCrossersMax = 5;
constexpr double kCrossSpeed = 10.0;      // m/s the crossing vehicles drive at most
constexpr double kCrossSpread = 1.0;      // s before the fastest and after the cruise arrival
constexpr double kCrossPlanSpeed = 10.0;  // m/s: the ego's slowest arrival considered
constexpr double kCrossSpacing = 15.0;    // m between crossing vehicles in one lane
constexpr double kLaneEndMargin = 1.0;    // m kept from a lane's start

double uniform(const std::function<double()>& draw, double lo, double hi) {
  return lo + (hi - lo) * draw();
}

const LaneInfo& lane_of(const RoadNetwork& net, const std::string& edge) {
  const int e = net.edge_index(edge);
  if (e < 0 || net.edges()[e].lanes.empty())
    throw DataError("env.probe needs the probe map " + probe_net_file() +
                    " (scripts/make_probe_map.sh): the network has no edge '" + edge +
                    "'; leave env.net_file empty or point it at that map");
  return net.lanes()[net.edges()[e].lanes.front()];
}

/// Crossing traffic on one direction of the middle column: vehicles at the speed kCrossSpeed
/// that reach the junction at the given times (s), spaced in their lane.
void add_crossers(ScenarioSpec& s, const RoadNetwork& net, const char* const (&edges)[2],
                  std::vector<double> arrivals) {
  const LaneInfo& lane = lane_of(net, edges[0]);
  lane_of(net, edges[1]);
  std::sort(arrivals.begin(), arrivals.end());
  double last_pos = 1e9;
  for (double t : arrivals) {
    const double pos = std::max(lane.length - kCrossSpeed * t, kNpcLength + kLaneEndMargin);
    if (last_pos - pos < kCrossSpacing) continue;
    NpcSpec n;
    n.lane = lane.id;
    n.pos = pos;
    n.speed = kCrossSpeed;
    n.max_speed = kCrossSpeed;
    n.route = {edges[0], edges[1]};
    s.npcs.push_back(n);
    last_pos = pos;
  }
}

}  // namespace

std::string probe_net_file() { return GIN_PROBE_MAP; }

ScenarioSpec probe_scenario(ProbeKind kind, const RoadNetwork& net,
                            const std::function<double()>& draw, const EnvOptions& env) {
  GIN_CHECK(kind != ProbeKind::none, "probe_scenario: no probe chosen");
  const LaneInfo& entry = lane_of(net, kEntry);
  lane_of(net, kExit);
  ScenarioSpec s;
  s.route_edges = {kEntry, kExit};
  s.start_lane = 0;
  s.start_pos = kEgoStartPos;
  s.ego_speed = uniform(draw, kEgoSpeedMin, kEgoSpeedMax);
  const double ego_front = kEgoStartPos + 0.5 * env.ego_length;
  if (kind == ProbeKind::standing || kind == ProbeKind::slow_leader) {
    const bool standing = kind == ProbeKind::standing;
    const double gap = standing ? uniform(draw, kStandGapMin, kStandGapMax)
                                : uniform(draw, kLeaderGapMin, kLeaderGapMax);
    NpcSpec n;
    n.lane = entry.id;
    n.pos = ego_front + gap + kNpcLength;  // its front bumper
    n.lane_changes = false;
    n.route = s.route_edges;
    if (standing) {
      n.hold = true;
      n.hold_until = uniform(draw, kStandMin, kStandMax);
    } else {
      n.max_speed = uniform(draw, kLeaderShareMin, kLeaderShareMax) * kSpeedLimit;
      n.speed = n.max_speed;
    }
    s.npcs.push_back(n);
    return s;
  }
  // crossing: arrivals spread over the times the ego could reach the junction, from full
  // throttle to the cruise speed of kCrossPlanSpeed, split over both directions.
  const double to_junction = entry.length - ego_front;
  const double v_top = std::max(env.max_speed, s.ego_speed);
  const double t_accel = (v_top - s.ego_speed) / env.max_accel;
  const double d_accel = s.ego_speed * t_accel + 0.5 * env.max_accel * t_accel * t_accel;
  const double fastest =
      d_accel >= to_junction
          ? (std::sqrt(s.ego_speed * s.ego_speed + 2.0 * env.max_accel * to_junction) -
             s.ego_speed) / env.max_accel
          : t_accel + (to_junction - d_accel) / v_top;
  const double cruise = to_junction / kCrossPlanSpeed;
  const int count = kCrossersMin + static_cast<int>(draw() * (kCrossersMax - kCrossersMin + 1));
  std::vector<double> north, south;
  for (int k = 0; k < std::min(count, kCrossersMax); ++k) {
    const double t = std::max(0.5, uniform(draw, fastest - kCrossSpread, cruise + kCrossSpread));
    (draw() < 0.5 ? north : south).push_back(t);
  }
  add_crossers(s, net, kNorthbound, north);
  add_crossers(s, net, kSouthbound, south);
  return s;
}

}  // namespace gin::envs
