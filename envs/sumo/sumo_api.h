#pragma once
/// The SUMO client API the simulation is compiled against: libsumo (SUMO inside this process,
/// gin-env-worker) or, with GIN_SUMO_OVER_TRACI, libtraci (the same functions, talking over a
/// socket to a sumo or sumo-gui process of their own: gin-env-worker-traci, which --gui uses,
/// because libsumo's built-in GUI cannot be reloaded and runs its own thread beside the
/// environment's steps). Code in envs/sumo/ calls `sumo::Vehicle::...`; the data types stay
/// `libsumo::TraCIPosition` etc. in both.
#ifdef GIN_SUMO_OVER_TRACI
#include <libsumo/libtraci.h>
#else
#include <libsumo/libsumo.h>
#endif

namespace gin::envs {
namespace sumo = LIBSUMO_NAMESPACE;
/// True in the libtraci build.
#ifdef GIN_SUMO_OVER_TRACI
inline constexpr bool kSumoOverTraci = true;
#else
inline constexpr bool kSumoOverTraci = false;
#endif
}  // namespace gin::envs
