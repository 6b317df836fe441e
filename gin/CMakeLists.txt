add_library(gin_core
  error.cpp
  seed.cpp
  config.cpp
)
add_library(gin::core ALIAS gin_core)
target_include_directories(gin_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gin_core
  PUBLIC gin_project_options torch Eigen3::Eigen
  PRIVATE yaml-cpp spdlog::spdlog)
gin_use_pch(gin_core)
