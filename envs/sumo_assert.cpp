// SUMO's internal assertions as C++ exceptions instead of abort().
//
// Debian's SUMO 1.15 is built with assertions on, and one of them
// (MSVehicle::getBackPositionOnLane, reached from MSLaneChanger::getRealFollower while NPCs
// change lanes next to the ego placed by moveToXY) aborted CPU-preset GIN runs here three times,
// killing the whole training process. This definition of glibc's __assert_fail, linked into
// every program that uses the environment, interposes the one libsumocpp calls: an assertion
// in a SUMO source file (its path starts with "./src/") throws gin::SimulationError, which
// NavigationEnv::step reports as a "sim_error" truncation (the simulation is then restarted
// from scratch at the next reset). Any other failed assertion prints glibc's message and
// aborts as before. Unwinding through SUMO's frames works where their unwind tables allow it;
// where they do not, the process terminates as it would have anyway.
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
                               std::to_string(line) + ": " + (function ? function : "?") +
                               ": " + (assertion ? assertion : "?"));
  }
  std::fprintf(stderr, "%s:%u: %s: Assertion `%s' failed.\n", file ? file : "?", line,
               function ? function : "?", assertion ? assertion : "?");
  std::abort();
}
