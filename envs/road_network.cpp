#include "envs/road_network.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "gin/error.h"

namespace gin::envs {
namespace {

constexpr double kBlendStart = 0.25;         // lane changes blend over this share of the edge ...
constexpr double kBlendEnd = 0.75;           // ... to this one
constexpr double kBlendSampleSpacing = 1.0;  // m between blended points
constexpr double kSamePoint = 1e-6;          // m

void append_points(Polyline& out, const Polyline& add) {
  for (const Vec2& p : add) {
    if (!out.empty() && std::hypot(p.x - out.back().x, p.y - out.back().y) < kSamePoint) continue;
    out.push_back(p);
  }
}

double smoothstep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

}  // namespace

double polyline_length(const Polyline& line) {
  double len = 0.0;
  for (std::size_t i = 1; i < line.size(); ++i)
    len += std::hypot(line[i].x - line[i - 1].x, line[i].y - line[i - 1].y);
  return len;
}

Vec2 point_along(const Polyline& line, double s) {
  GIN_CHECK(!line.empty(), "point_along on an empty polyline");
  if (s <= 0.0) return line.front();
  for (std::size_t i = 1; i < line.size(); ++i) {
    const double seg = std::hypot(line[i].x - line[i - 1].x, line[i].y - line[i - 1].y);
    if (s <= seg && seg > 0.0) {
      const double t = s / seg;
      return {line[i - 1].x + t * (line[i].x - line[i - 1].x),
              line[i - 1].y + t * (line[i].y - line[i - 1].y)};
    }
    s -= seg;
  }
  return line.back();
}

Polyline cut_polyline(const Polyline& line, double s0, double s1) {
  Polyline out;
  if (line.empty()) return out;
  s0 = std::max(0.0, s0);
  s1 = std::max(s0, s1);
  out.push_back(point_along(line, s0));
  double acc = 0.0;
  for (std::size_t i = 1; i < line.size(); ++i) {
    acc += std::hypot(line[i].x - line[i - 1].x, line[i].y - line[i - 1].y);
    if (acc > s0 && acc < s1) append_points(out, {line[i]});
    if (acc >= s1) break;
  }
  append_points(out, {point_along(line, s1)});
  return out;
}

RoadNetwork RoadNetwork::from_parts(std::vector<LaneInfo> lanes, std::vector<EdgeInfo> edges) {
  RoadNetwork net;
  net.lanes_ = std::move(lanes);
  net.edges_ = std::move(edges);
  for (std::size_t i = 0; i < net.edges_.size(); ++i)
    net.edge_ids_[net.edges_[i].id] = static_cast<int>(i);
  for (std::size_t i = 0; i < net.lanes_.size(); ++i)
    net.lane_ids_[net.lanes_[i].id] = static_cast<int>(i);
  net.finish();
  return net;
}

void RoadNetwork::finish() {
  RoadNetwork& net = *this;
  bool any = false;
  Bounds b{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
           -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const LaneInfo& l : net.lanes_) {
    any = any || (l.drivable && !l.internal);
    for (const Vec2& p : l.shape) {
      b.min_x = std::min(b.min_x, p.x);
      b.min_y = std::min(b.min_y, p.y);
      b.max_x = std::max(b.max_x, p.x);
      b.max_y = std::max(b.max_y, p.y);
    }
  }
  if (!any) throw DataError("the SUMO network has no lane that allows passenger cars");
  net.bounds_ = b;
}

int RoadNetwork::edge_index(const std::string& id) const {
  const auto it = edge_ids_.find(id);
  return it == edge_ids_.end() ? -1 : it->second;
}

int RoadNetwork::lane_index(const std::string& id) const {
  const auto it = lane_ids_.find(id);
  return it == lane_ids_.end() ? -1 : it->second;
}

std::vector<LaneShape> RoadNetwork::lane_shapes() const {
  std::vector<LaneShape> out;
  out.reserve(lanes_.size());
  for (const LaneInfo& l : lanes_) out.push_back({l.id, l.shape, l.width, l.internal});
  return out;
}

namespace {

constexpr int kUnreachable = std::numeric_limits<int>::max() / 4;

/// The route's edges as indices; throws gin::DataError for an unknown or undrivable edge.
std::vector<int> route_edge_indices(const RoadNetwork& net, const std::vector<std::string>& route) {
  std::vector<int> edge(route.size());
  for (std::size_t i = 0; i < route.size(); ++i) {
    edge[i] = net.edge_index(route[i]);
    if (edge[i] < 0 || !net.edges()[edge[i]].drivable)
      throw DataError("route edge '" + route[i] + "' is not a drivable edge of the network");
  }
  return edge;
}

/// The fewest lane changes along a route, by dynamic programming from its end.
struct LaneChangePlan {
  /// cost[i][k]: fewest lane changes from arriving on lane k of edge i to the route's end.
  std::vector<std::vector<int>> cost;
  /// choice[i][k]: (departing lane position on edge i, link index on that lane).
  std::vector<std::vector<std::pair<int, int>>> choice;
};

/// Fills plan row `i` from row i + 1: each arrival lane k of edge i departs from lane d (|k - d|
/// changes) over a link into a lane of edge i + 1.
void plan_edge(const RoadNetwork& net, const std::vector<int>& edge, std::size_t i,
               LaneChangePlan& plan) {
  const auto& lanes = net.lanes();
  const EdgeInfo& e = net.edges()[edge[i]];
  const EdgeInfo& next = net.edges()[edge[i + 1]];
  for (std::size_t k = 0; k < e.lanes.size(); ++k) {
    if (!lanes[e.lanes[k]].drivable) continue;
    for (std::size_t d = 0; d < e.lanes.size(); ++d) {
      const LaneInfo& depart = lanes[e.lanes[d]];
      if (!depart.drivable) continue;
      const int change = k == d ? 0 : std::abs(static_cast<int>(k) - static_cast<int>(d));
      for (std::size_t li = 0; li < depart.links.size(); ++li) {
        const int to = depart.links[li].to_lane;
        if (lanes[to].edge != edge[i + 1]) continue;
        const auto pos = std::find(next.lanes.begin(), next.lanes.end(), to) - next.lanes.begin();
        if (plan.cost[i + 1][pos] >= kUnreachable) continue;
        const int c = change + plan.cost[i + 1][pos];
        if (c < plan.cost[i][k]) {
          plan.cost[i][k] = c;
          plan.choice[i][k] = {static_cast<int>(d), static_cast<int>(li)};
        }
      }
    }
  }
}

LaneChangePlan plan_lane_changes(const RoadNetwork& net, const std::vector<int>& edge) {
  const std::size_t n = edge.size();
  LaneChangePlan plan;
  plan.cost.resize(n);
  plan.choice.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    plan.cost[i].assign(net.edges()[edge[i]].lanes.size(), kUnreachable);
    plan.choice[i].assign(net.edges()[edge[i]].lanes.size(), {-1, -1});
  }
  const EdgeInfo& last = net.edges()[edge[n - 1]];
  for (std::size_t k = 0; k < plan.cost[n - 1].size(); ++k)
    if (net.lanes()[last.lanes[k]].drivable) plan.cost[n - 1][k] = 0;
  for (std::size_t ii = n - 1; ii-- > 0;) plan_edge(net, edge, ii, plan);
  return plan;
}

/// The first edge's lane (position in its lane list) with the fewest changes, the one nearest
/// `preferred` (a SUMO lane index) among equals; -1 when none reaches the end.
int best_start_lane(const RoadNetwork& net, const EdgeInfo& first, const std::vector<int>& cost,
                    int preferred) {
  int best = -1;
  for (std::size_t k = 0; k < first.lanes.size(); ++k) {
    if (cost[k] >= kUnreachable) continue;
    const int dist = std::abs(net.lanes()[first.lanes[k]].index - preferred);
    if (best < 0 || cost[k] < cost[best] ||
        (cost[k] == cost[best] &&
         dist < std::abs(net.lanes()[first.lanes[best]].index - preferred)))
      best = static_cast<int>(k);
  }
  return best;
}

/// Appends lane `lane_a`'s shape `a` from s0 on, blending into lane `lane_b`'s shape `b` over the
/// middle half of what is left of the edge, sampling both at the same fraction of their lengths.
void append_lane_change(LanePath& path, const Polyline& a, const Polyline& b, double s0, int lane_a,
                        int lane_b) {
  const double edge_begin = polyline_length(path.points);
  const double la = polyline_length(a);
  const double lb = polyline_length(b);
  const double f0 = s0 / la;
  const double fb0 = f0 + kBlendStart * (1.0 - f0);
  const double fb1 = f0 + kBlendEnd * (1.0 - f0);
  const int samples =
      std::max(2, static_cast<int>(std::ceil(la * (1.0 - f0) / kBlendSampleSpacing)));
  Polyline blended;
  for (int k = 0; k <= samples; ++k) {
    const double f = f0 + (1.0 - f0) * k / samples;
    const double w = smoothstep((f - fb0) / (fb1 - fb0));
    const Vec2 pa = point_along(a, f * la);
    const Vec2 pb = point_along(b, f * lb);
    blended.push_back({(1.0 - w) * pa.x + w * pb.x, (1.0 - w) * pa.y + w * pb.y});
  }
  append_points(path.points, blended);
  const double edge_end = polyline_length(path.points);
  const double mid = edge_begin + 0.5 * (kBlendStart + kBlendEnd) * (edge_end - edge_begin);
  path.lane_spans.push_back({edge_begin, mid, lane_a});
  path.lane_spans.push_back({mid, edge_end, lane_b});
}

/// Appends the junction internal lanes `link` crosses.
void append_junction(LanePath& path, const RoadNetwork& net, const LaneLink& link) {
  for (int v : link.via) {
    const double begin = polyline_length(path.points);
    append_points(path.points, net.lanes()[v].shape);
    path.internal_spans.push_back({begin, polyline_length(path.points)});
    path.lane_spans.push_back({begin, polyline_length(path.points), v});
  }
}

}  // namespace

LanePath RoadNetwork::lane_path(const std::vector<std::string>& route, double start_pos,
                                int preferred_start_lane) const {
  GIN_CHECK(!route.empty(), "lane_path of an empty route");
  const std::size_t n = route.size();
  const std::vector<int> edge = route_edge_indices(*this, route);
  const LaneChangePlan plan = plan_lane_changes(*this, edge);
  const EdgeInfo& first = edges_[edge[0]];
  const int best = best_start_lane(*this, first, plan.cost[0], preferred_start_lane);
  if (best < 0)
    throw DataError("route " + route.front() + " -> " + route.back() +
                    ": consecutive edges are not connected for passenger cars");

  LanePath path;
  path.edges = route;
  path.start_lane = first.lanes[best];
  path.lane_changes = plan.cost[0][best];
  int arrive = best;
  for (std::size_t i = 0; i < n; ++i) {
    const EdgeInfo& e = edges_[edge[i]];
    const double s0 = i == 0 ? start_pos : 0.0;
    const bool last = i + 1 == n;
    const int depart = last ? arrive : plan.choice[i][arrive].first;
    const Polyline& a = lanes_[e.lanes[arrive]].shape;
    if (depart == arrive) {
      const double edge_begin = polyline_length(path.points);
      append_points(path.points, cut_polyline(a, s0, polyline_length(a)));
      path.lane_spans.push_back({edge_begin, polyline_length(path.points), e.lanes[arrive]});
    } else {
      append_lane_change(path, a, lanes_[e.lanes[depart]].shape, s0, e.lanes[arrive],
                         e.lanes[depart]);
    }
    if (last) break;
    const LaneLink& link = lanes_[e.lanes[depart]].links[plan.choice[i][arrive].second];
    append_junction(path, *this, link);
    const EdgeInfo& next = edges_[edge[i + 1]];
    arrive = static_cast<int>(std::find(next.lanes.begin(), next.lanes.end(), link.to_lane) -
                              next.lanes.begin());
  }
  path.length = polyline_length(path.points);
  return path;
}

int LanePath::lane_at(double s) const {
  if (lane_spans.empty()) return -1;
  for (const LaneSpan& span : lane_spans)
    if (s < span.end) return span.lane;
  return lane_spans.back().lane;
}

}  // namespace gin::envs
