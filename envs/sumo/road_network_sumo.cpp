// RoadNetwork::from_simulation: the network read from the running libsumo simulation (runs in
// the simulator worker process; the learner gets the result through the worker protocol).
#include "envs/sumo/sumo_api.h"

#include <algorithm>
#include <string>
#include <vector>

#include "envs/road_network.h"
#include "gin/error.h"

namespace gin::envs {
namespace {

constexpr const char* kVehicleClass = "passenger";
constexpr int kMaxInternalChain = 16;  // internal lanes a connection may cross

bool lane_allows_passenger(const std::string& lane) {
  const std::vector<std::string> allowed = sumo::Lane::getAllowed(lane);
  if (!allowed.empty())
    return std::find(allowed.begin(), allowed.end(), kVehicleClass) != allowed.end();
  const std::vector<std::string> disallowed = sumo::Lane::getDisallowed(lane);
  return std::find(disallowed.begin(), disallowed.end(), kVehicleClass) == disallowed.end();
}

}  // namespace

RoadNetwork RoadNetwork::from_simulation() {
  RoadNetwork net;
  for (const std::string& id : sumo::Edge::getIDList()) {
    EdgeInfo e;
    e.id = id;
    e.internal = !id.empty() && id[0] == ':';
    net.edge_ids_[id] = static_cast<int>(net.edges_.size());
    net.edges_.push_back(std::move(e));
  }
  // Lanes by edge (lane ids are "<edge>_<index>"; Lane::getEdgeID gives the edge).
  for (const std::string& id : sumo::Lane::getIDList()) {
    LaneInfo l;
    l.id = id;
    const auto it = net.edge_ids_.find(sumo::Lane::getEdgeID(id));
    if (it == net.edge_ids_.end()) continue;
    l.edge = it->second;
    const std::size_t us = id.rfind('_');
    l.index = us == std::string::npos ? 0 : std::stoi(id.substr(us + 1));
    for (const libsumo::TraCIPosition& p : sumo::Lane::getShape(id).value)
      l.shape.push_back({p.x, p.y});
    l.width = sumo::Lane::getWidth(id);
    l.length = sumo::Lane::getLength(id);
    l.internal = net.edges_[l.edge].internal;
    l.drivable = lane_allows_passenger(id);
    net.lane_ids_[id] = static_cast<int>(net.lanes_.size());
    net.lanes_.push_back(std::move(l));
  }
  for (std::size_t i = 0; i < net.lanes_.size(); ++i) {
    EdgeInfo& e = net.edges_[net.lanes_[i].edge];
    e.lanes.push_back(static_cast<int>(i));
  }
  for (EdgeInfo& e : net.edges_) {
    std::sort(e.lanes.begin(), e.lanes.end(),
              [&](int a, int b) { return net.lanes_[a].index < net.lanes_[b].index; });
    e.drivable = !e.internal && std::any_of(e.lanes.begin(), e.lanes.end(),
                                            [&](int l) { return net.lanes_[l].drivable; });
  }
  // Connections of drivable normal lanes, with the internal lanes they cross.
  for (LaneInfo& lane : net.lanes_) {
    if (lane.internal || !lane.drivable) continue;
    for (const libsumo::TraCIConnection& c : sumo::Lane::getLinks(lane.id)) {
      const int to = net.lane_index(c.approachedLane);
      if (to < 0 || !net.lanes_[to].drivable) continue;
      LaneLink link;
      link.to_lane = to;
      std::string via = c.approachedInternal;
      bool ok = true;
      for (int k = 0; !via.empty(); ++k) {
        const int v = net.lane_index(via);
        if (v < 0 || k >= kMaxInternalChain) {
          ok = false;
          break;
        }
        link.via.push_back(v);
        std::string next;
        for (const libsumo::TraCIConnection& ic : sumo::Lane::getLinks(via))
          if (ic.approachedLane == c.approachedLane || net.lane_index(ic.approachedLane) == to) {
            next = ic.approachedInternal;
            break;
          }
        via = next;
      }
      if (ok) lane.links.push_back(std::move(link));
    }
  }
  net.finish();
  return net;
}

}  // namespace gin::envs
