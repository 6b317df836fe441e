# Google Benchmark programs: they print figures and assert nothing (label: bench, never run by
# ctest). Each tests/bench/<name>_bench.cpp becomes the executable bench_<name>. Run by hand:
#   ./build/release/tests/bench/bench_blas
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(source ${BENCH_SOURCES})
  get_filename_component(stem ${source} NAME_WE)
  string(REGEX REPLACE "_bench$" "" name ${stem})
  add_executable(bench_${name} ${source})
  target_link_libraries(bench_${name} PRIVATE gin_project_options gin::experiments gin_test_fixtures benchmark::benchmark)
  gin_use_pch(bench_${name})
endforeach()
# bench_env also measures the in-process simulation (the worker's side) against NavigationEnv.
target_link_libraries(bench_env PRIVATE gin::envs_sumo)
