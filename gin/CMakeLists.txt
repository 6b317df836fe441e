# Two libraries. Sources are globbed per sub-folder so that components can be added without
# editing this file:
#   gin::base  config and options, seeds, errors, geometry, path features, metrics, files and
#              processes. No torch: the simulator worker links only this, so it starts without
#              loading libtorch (docs/RESULTS.md, "The worker's start-up without libtorch").
#   gin::core  gin::base + what is made of tensors (the replay buffer's batches in gin/replay/,
#              the social graph in gin/features/social_graph.cpp) + torch.
file(GLOB_RECURSE GIN_BASE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB_RECURSE GIN_TENSOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/replay/*.cpp)
list(APPEND GIN_TENSOR_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/features/social_graph.cpp)
list(REMOVE_ITEM GIN_BASE_SOURCES ${GIN_TENSOR_SOURCES})

add_library(gin_base ${GIN_BASE_SOURCES})
add_library(gin::base ALIAS gin_base)
target_include_directories(gin_base PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gin_base
  PUBLIC gin_project_options Eigen3::Eigen
  PRIVATE yaml-cpp spdlog::spdlog)

add_library(gin_core ${GIN_TENSOR_SOURCES})
add_library(gin::core ALIAS gin_core)
target_link_libraries(gin_core PUBLIC gin_base torch PRIVATE spdlog::spdlog)
gin_use_pch(gin_core)
