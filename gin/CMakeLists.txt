# gin::core. Sources are globbed per sub-folder so that components can be added without
# editing this file: gin/*.cpp, gin/features/*.cpp, gin/geometry/*.cpp, gin/replay/*.cpp, ...
file(GLOB_RECURSE GIN_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gin_core ${GIN_CORE_SOURCES})
add_library(gin::core ALIAS gin_core)
target_include_directories(gin_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gin_core
  PUBLIC gin_project_options torch Eigen3::Eigen
  PRIVATE yaml-cpp spdlog::spdlog)
gin_use_pch(gin_core)
