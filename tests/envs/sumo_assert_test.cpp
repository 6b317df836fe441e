#include <dlfcn.h>
#include <gtest/gtest.h>

#include <string>

#include "envs/sumo/in_process_env.h"
#include "gin/error.h"

namespace {
using AssertFail = void (*)(const char*, const char*, unsigned int, const char*);

/// The __assert_fail that libsumocpp binds to: the first in the global lookup order.
AssertFail global_assert_fail() {
  return reinterpret_cast<AssertFail>(dlsym(RTLD_DEFAULT, "__assert_fail"));
}
}  // namespace

// A failed assertion inside SUMO's sources becomes a SimulationError naming it (instead of
// abort(), which killed whole training runs); the definition is the one SUMO's library sees.
TEST(SumoAssertions, AssertionInSumoSourceThrowsSimulationError) {
  gin::envs::InProcessEnv env(gin::EnvOptions{}, 1);  // links envs/sumo/sumo_assert.cpp
  const AssertFail f = global_assert_fail();
  ASSERT_NE(f, nullptr);
  try {
    f("false", "./src/microsim/MSVehicle.cpp", 4713,
      "double MSVehicle::getBackPositionOnLane(const MSLane*, bool) const");
    FAIL() << "returned";
  } catch (const gin::SimulationError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("SUMO internal assertion failed: ./src/microsim/MSVehicle.cpp:4713"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("getBackPositionOnLane"), std::string::npos) << what;
  }
}

// Other assertions still abort, with glibc's message.
TEST(SumoAssertions, OtherAssertionsStillAbort) {
  gin::envs::InProcessEnv env(gin::EnvOptions{}, 1);
  const AssertFail f = global_assert_fail();
  ASSERT_NE(f, nullptr);
  EXPECT_DEATH(f("x > 0", "gin/foo.cpp", 3, "void foo()"),
               "gin/foo.cpp:3: void foo\\(\\): Assertion `x > 0' failed");
}
