#pragma once
/// The road network as the environment needs it: lanes with shapes and connections (junction
/// internal lanes included), read once from the running SUMO simulation, and lane-level paths
/// along an edge route. Only from_simulation() needs libsumo (envs/sumo/road_network_sumo.cpp).
/// visit() lists a struct's fields for the worker protocol (envs/worker_codec.h): a field added
/// to LaneLink, LaneInfo or EdgeInfo goes into its visit() too.
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "gin/scene.h"

namespace gin::envs {

/// A lane shape for drawing: centre line in world coordinates and width.
struct LaneShape {
  std::string id;
  Polyline shape;         ///< centre line, in the direction of travel
  double width = 0.0;     ///< m
  bool internal = false;  ///< a junction internal lane
};

/// A connection from one lane to a lane of the next edge, through the junction's internal lanes.
struct LaneLink {
  int to_lane = -1;      ///< index into RoadNetwork::lanes()
  std::vector<int> via;  ///< internal lanes crossed, in order (may be empty)

  template <class V>
  void visit(V& v) {
    v("to_lane", to_lane);
    v("via", via);
  }
};

struct LaneInfo {
  std::string id;
  int edge = -1;  ///< index into RoadNetwork::edges()
  int index = 0;  ///< SUMO lane index within its edge (0 = rightmost)
  Polyline shape;
  double width = 0.0;
  double length = 0.0;  ///< m, SUMO's lane length
  bool internal = false;
  bool drivable = false;        ///< allows SUMO's vehicle class "passenger"
  std::vector<LaneLink> links;  ///< only for drivable non-internal lanes

  template <class V>
  void visit(V& v) {
    v("id", id);
    v("edge", edge);
    v("index", index);
    v("shape", shape);
    v("width", width);
    v("length", length);
    v("internal", internal);
    v("drivable", drivable);
    v("links", links);
  }
};

struct EdgeInfo {
  std::string id;
  std::vector<int> lanes;  ///< lane indices, by SUMO lane index
  bool internal = false;
  bool drivable = false;  ///< has a drivable lane and is not internal

  template <class V>
  void visit(V& v) {
    v("id", id);
    v("lanes", lanes);
    v("internal", internal);
    v("drivable", drivable);
  }
};

/// Axis-aligned bounds in metres.
struct Bounds {
  double min_x = 0.0, min_y = 0.0, max_x = 0.0, max_y = 0.0;
  bool contains(Vec2 p, double margin = 0.0) const {
    return p.x >= min_x - margin && p.x <= max_x + margin && p.y >= min_y - margin &&
           p.y <= max_y + margin;
  }
};

/// The lane a stretch of a LanePath lies on.
struct LaneSpan {
  double begin = 0.0;  ///< m of arc length along the path
  double end = 0.0;    ///< m (exclusive)
  int lane = -1;       ///< index into RoadNetwork::lanes()
};

/// A lane-level path along an edge route: the polyline the ego should follow.
struct LanePath {
  Polyline points;                 ///< centre lines, junction internal lanes included
  std::vector<std::string> edges;  ///< the (non-internal) edges, in order
  int start_lane = -1;             ///< lane index (into lanes()) the path starts on
  double length = 0.0;             ///< m
  int lane_changes = 0;            ///< lane changes the path makes within edges
  /// [begin, end) arc-length spans on junction internal lanes.
  std::vector<std::pair<double, double>> internal_spans;
  /// The lanes along the path, in order and without gaps: a lane change switches lanes at the
  /// middle of its blend.
  std::vector<LaneSpan> lane_spans;

  /// The lane (index into RoadNetwork::lanes()) at arc length s (clamped to the path); -1 for a
  /// path without lanes.
  int lane_at(double s) const;
};

class RoadNetwork {
 public:
  /// Reads every lane and connection from the running simulation (envs/sumo/, libsumo: only
  /// in the simulator process). Throws gin::DataError when the network has no drivable lane.
  static RoadNetwork from_simulation();
  /// The network from its lanes and edges as from_simulation() made them (indices into each
  /// other), e.g. received from the simulator process; rebuilds the id lookups and bounds.
  /// Throws gin::DataError when the network has no drivable lane.
  static RoadNetwork from_parts(std::vector<LaneInfo> lanes, std::vector<EdgeInfo> edges);

  const std::vector<LaneInfo>& lanes() const { return lanes_; }
  const std::vector<EdgeInfo>& edges() const { return edges_; }
  /// -1 when unknown.
  int edge_index(const std::string& id) const;
  int lane_index(const std::string& id) const;
  const Bounds& bounds() const { return bounds_; }
  /// Every lane's shape (normal and internal), for rendering.
  std::vector<LaneShape> lane_shapes() const;

  /// The lane-level path along `edges` (consecutive edges must be connected), starting
  /// `start_pos` metres along the first edge. Lanes are chosen to minimise lane changes;
  /// `preferred_start_lane` (a SUMO lane index of the first edge) wins ties. Where a lane
  /// change is needed the path blends between the two centre lines over the middle half of the
  /// edge. Throws gin::DataError when two consecutive edges are not connected.
  LanePath lane_path(const std::vector<std::string>& edges, double start_pos,
                     int preferred_start_lane) const;

 private:
  void finish();  // bounds; checks that a drivable lane exists

  std::vector<LaneInfo> lanes_;
  std::vector<EdgeInfo> edges_;
  std::unordered_map<std::string, int> edge_ids_;
  std::unordered_map<std::string, int> lane_ids_;
  Bounds bounds_;
};

/// Point at arc length `s` along a polyline (clamped to its ends).
Vec2 point_along(const Polyline& line, double s);
/// Length of a polyline.
double polyline_length(const Polyline& line);
/// The part of `line` between arc lengths s0 and s1 (clamped, s0 <= s1).
Polyline cut_polyline(const Polyline& line, double s0, double s1);

}  // namespace gin::envs
