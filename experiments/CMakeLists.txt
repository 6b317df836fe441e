add_library(gin_experiments
  cli.cpp
)
add_library(gin::experiments ALIAS gin_experiments)
target_include_directories(gin_experiments PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gin_experiments
  PUBLIC gin::core gin::modules gin::envs gin::algos CLI11::CLI11 spdlog::spdlog)
gin_use_pch(gin_experiments)

add_executable(gin main.cpp)
target_link_libraries(gin PRIVATE gin::experiments)
