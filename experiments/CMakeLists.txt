file(GLOB GIN_EXPERIMENTS_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/drawing/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/analysis/*.cpp)
list(REMOVE_ITEM GIN_EXPERIMENTS_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(gin_experiments ${GIN_EXPERIMENTS_SOURCES})
add_library(gin::experiments ALIAS gin_experiments)
target_include_directories(gin_experiments PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gin_experiments
  PUBLIC gin::core gin::modules gin::envs gin::algos CLI11::CLI11 spdlog::spdlog yaml-cpp)
# Pictures (gin plot, render, tsne): cairo for PNG/SVG, giflib for the animated render.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(GIF REQUIRED)
target_link_libraries(gin_experiments PUBLIC PkgConfig::CAIRO PRIVATE GIF::GIF)
gin_use_pch(gin_experiments)

add_executable(gin main.cpp)
target_link_libraries(gin PRIVATE gin::experiments)

# gin-drive: the deployment runner. Links the environment and the features, not gin::algos.
add_executable(gin-drive drive/gin_drive.cpp)
target_link_libraries(gin-drive PRIVATE gin_project_options gin::envs gin::core torch CLI11::CLI11)
gin_use_pch(gin-drive)
