#pragma once
/// Probe scenarios: small staged scenes that each isolate one skill, for fast answers about what
/// a learner can and cannot do (env.probe, experiments/configs/probes/). Each episode's scene is
/// drawn from the episode's random source, on the probe map (data/maps/probe.net.xml, made by
/// scripts/make_probe_map.sh): one-lane roads, the ego driving the middle row west to east
/// (edges A1B1, B1C1: about 290 m through the four-way junction B1), no random traffic.
///
///   standing     a vehicle stands in the ego's lane with a gap of 15-60 m to the ego's front,
///                the ego starts at 5-12 m/s, the vehicle drives off after 5-15 s
///   slow_leader  a leader 20-40 m ahead drives at 50-80 % of the limit (at most), the ego
///                starts at 5-12 m/s
///   crossing     3-5 vehicles cross the junction B1 along the middle column (either direction,
///                at 10 m/s, with the traffic of env.traffic), arriving at times drawn between the
///                ego's arrival at full throttle minus 1 s and at 10 m/s plus 1 s
/// Success in each: the goal without contact.
#include "envs/env_types.h"
#include "envs/road_network.h"
#include "gin/options/env.h"
#include <functional>
#include <string>

namespace gin::envs {

/// The staged scene of one probe episode. Throws gin::DataError when `network` is not the probe
/// map (names the edges it lacks). `draw` gives uniform numbers in [0, 1).
ScenarioSpec probe_scenario(ProbeKind kind, const RoadNetwork& network,
                            const std::function<double()>& draw, const EnvOptions& env);

/// The probe map of the source tree (data/maps/probe.net.xml).
std::string probe_net_file();

}  // namespace gin::envs
