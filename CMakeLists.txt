cmake_minimum_required(VERSION 3.22)
project(gin-cpp VERSION 0.1.0 DESCRIPTION "GIN: graph-based interaction-aware constrained policy optimisation" LANGUAGES CXX)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GinTargets)

option(GIN_BUILD_TESTS "Build the GoogleTest suites" ON)
option(GIN_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

find_package(Torch REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(SUMO REQUIRED PATHS /usr/share/sumo/cmake)

# The one precompiled header every torch-using target reuses (LibTorch headers dominate build time).
add_library(gin_pch OBJECT cmake/pch.cpp)
target_link_libraries(gin_pch PUBLIC gin_project_options torch)
target_precompile_headers(gin_pch PUBLIC <torch/torch.h>)

add_subdirectory(gin)
add_subdirectory(modules)
add_subdirectory(envs)
add_subdirectory(algos)
add_subdirectory(experiments)

if(GIN_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
