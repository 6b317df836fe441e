# gin::algos: the agent (SAC, WCSAC and GIN compositions), its components and numeric helpers,
# offline predictor training and the Gaussian HMM. Sources are globbed.
file(GLOB GIN_ALGOS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gin_algos ${GIN_ALGOS_SOURCES})
add_library(gin::algos ALIAS gin_algos)
target_include_directories(gin_algos PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gin_algos PUBLIC gin::core gin::modules torch)
gin_use_pch(gin_algos)
