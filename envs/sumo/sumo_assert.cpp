// SUMO's internal assertions as C++ exceptions instead of a bare abort(), where possible.
//
// Debian's SUMO 1.15 is built with assertions on, and one of them
// (MSVehicle::getBackPositionOnLane, reached from MSLaneChanger::getRealFollower while NPCs
// change lanes next to the ego placed by moveToXY) killed CPU-preset GIN runs here five times
// in about 10 000 steps. This definition of glibc's __assert_fail, linked into every program
// that uses the environment, interposes the one libsumocpp calls: an assertion in a SUMO source
// file (its path starts with "./src/") throws gin::SimulationError, which NavigationEnv::step
// reports as a "sim_error" truncation (the simulation is restarted at the next reset).
// Limits, measured: glibc declares __assert_fail noexcept, so a SUMO function that has cleanups
// carries no unwind entry for the call, and the exception ends in std::terminate; that is the
// case for the assertion above ("terminate called after throwing an instance of
// 'gin::SimulationError' ... SUMO internal assertion failed: ./src/microsim/MSVehicle.cpp:4713"),
// so the process still dies there, with the assertion named. `gin train --restarts N` is what
// keeps a run going (experiments/commands/train.cpp). Any other failed assertion prints glibc's
// message and aborts as before.
//
// This file must not include <cassert>/<assert.h>: glibc declares __assert_fail noexcept.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "gin/error.h"

namespace gin::envs {
void link_sumo_assertions() {}
}  // namespace gin::envs

extern "C" [[noreturn]] void __assert_fail(const char* assertion, const char* file,
                                           unsigned int line, const char* function) {
  if (file != nullptr && std::strncmp(file, "./src/", 6) == 0) {
    throw gin::SimulationError(std::string("SUMO internal assertion failed: ") + file + ":" +
                               std::to_string(line) + ": " + (function ? function : "?") + ": " +
                               (assertion ? assertion : "?"));
  }
  std::fprintf(stderr, "%s:%u: %s: Assertion `%s' failed.\n", file ? file : "?", line,
               function ? function : "?", assertion ? assertion : "?");
  std::abort();
}
