#pragma once
/// Options of the `features` section: social graph (phi_d), path tracking (phi_k), hazard.
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "gin/config_rules.h"

namespace gin {

/// features.normalization: how the hop matrices are normalised.
enum class NormalizationKind { column, symmetric };

namespace config {
template <>
struct Names<NormalizationKind> {
  static constexpr std::array<std::pair<NormalizationKind, const char*>, 2> entries{
      {{NormalizationKind::column, "column"}, {NormalizationKind::symmetric, "symmetric"}}};
};
}  // namespace config

struct FeatureOptions {
  int nodes = 10;                        ///< N: ego in slot 0 plus N-1 nearest vehicles
  int history = 12;                      ///< H frames of input (the paper: 24)
  int horizon = 12;                      ///< T_f predicted frames (the paper: 24)
  double d_close = 15.0;                 ///< m: edge when distance <= d_close
  int hops = 2;                          ///< L: adjacency has L+1 matrices
  bool wedge = true;                     ///< edge weights exp(-d / tau)
  double edge_tau = 5.0;                 ///< m
  NormalizationKind normalization = NormalizationKind::column;  ///< A D^-1, or D^-1/2 A D^-1/2
  double eps_length = 0.8;               ///< hazard box margin along the heading, m at full scale
  double eps_width = 0.2;                ///< hazard box margin across, m at full scale
  double margin_speed = 5.0;             ///< m/s at which the margins reach full scale
  /// The state's path features: F_k, then the leader block (gap, closing speed, 1/TTC, present,
  /// distance to the next junction; gin/features/path_tracking.h); false: the paper's F_k only.
  bool leader = true;
  /// Node motion channels as other minus ego (the paper's); false: each vehicle's own velocity,
  /// acceleration and yaw rate, rotated into the ego frame.
  bool relative_motion = true;

  template <class V>
  void visit(V& v) {
    v("nodes", nodes, "N: graph nodes, the ego in slot 0", config::closed(2, 64));
    v("history", history, "H: input frames", config::closed(1, 200));
    v("horizon", horizon, "T_f: predicted frames", config::closed(1, 200));
    v("d_close", d_close, "m: vehicles this close share an edge", config::positive());
    v("hops", hops, "L: hop matrices 0..L", config::closed(0, 8));
    v("wedge", wedge, "weight edges by exp(-d / edge_tau)");
    v("edge_tau", edge_tau, "m", config::positive());
    v("normalization", normalization,
      "adjacency normalisation: column (A D^-1) or symmetric (D^-1/2 A D^-1/2)");
    v("eps_length", eps_length, "m: hazard box margin along the heading", config::non_negative());
    v("eps_width", eps_width, "m: hazard box margin across", config::non_negative());
    v("margin_speed", margin_speed, "m/s at which the margins reach full scale",
      config::positive());
    v("leader", leader,
      "add the leader block to F_k in the state: gap to the vehicle ahead on the route, closing "
      "speed, 1/TTC, present flag, distance to the next junction; false = the paper's F_k");
    v("relative_motion", relative_motion,
      "node velocity, acceleration and yaw rate relative to the ego (other minus ego, the "
      "paper's); false = each vehicle's own, rotated into the ego frame");
  }
  std::vector<config::Problem> cross_check() const { return {}; }
};

}  // namespace gin
