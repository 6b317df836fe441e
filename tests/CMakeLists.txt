# One gtest binary per folder; each folder globs its *_test.cpp files. fixtures/ holds what
# several of them share.
add_subdirectory(fixtures)
add_subdirectory(core)
add_subdirectory(modules)
add_subdirectory(envs)
add_subdirectory(algos)
add_subdirectory(experiments)
if(GIN_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
