# Shared target helpers: warnings and language level live in an interface target, never in
# global flags.
add_library(gin_project_options INTERFACE)
target_compile_features(gin_project_options INTERFACE cxx_std_17)
target_compile_options(gin_project_options INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wno-unused-parameter -Wno-sign-compare>)
# ATen's at::parallel_for is a header template: without -fopenmp (_OPENMP) it compiles to a
# serial loop in our own code, whatever torch::set_num_threads says. Debian's libtorch runs its
# operators on libgomp, so the project does too.
find_package(OpenMP REQUIRED COMPONENTS CXX)
target_link_libraries(gin_project_options INTERFACE OpenMP::OpenMP_CXX)

# gin_use_pch(<target>): reuse the shared <torch/torch.h> precompiled header.
function(gin_use_pch target)
  target_precompile_headers(${target} REUSE_FROM gin_pch)
endfunction()

# gin_add_gtest(<name> SOURCES ... LIBS ...): one gtest binary; every test is its own ctest
# entry and process (which also isolates libsumo). Labels come from the suite name:
#   *Sumo*  -> sumo      (needs SUMO)
#   *Learning* -> learning (trains a small agent, < 3 min each)
#   *Slow*  -> slow      (excluded from the default test preset)
#   others  -> unit
function(gin_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE gin_project_options ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  gin_use_pch(${name})
  target_compile_definitions(${name} PRIVATE
    GIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GIN_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  foreach(label sumo learning slow)
    string(SUBSTRING ${label} 0 1 first)
    string(TOUPPER ${first} first)
    string(SUBSTRING ${label} 1 -1 rest)
    set(pattern "*${first}${rest}*")
    gtest_discover_tests(${name} TEST_FILTER "${pattern}.*"
      DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 120 PROPERTIES LABELS ${label} TIMEOUT 900)
    list(APPEND excluded "${pattern}.*")
  endforeach()
  list(JOIN excluded ":" excluded_filter)
  gtest_discover_tests(${name} TEST_FILTER "-${excluded_filter}"
    DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 120 PROPERTIES LABELS unit TIMEOUT 300)
endfunction()
