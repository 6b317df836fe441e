# gin::envs: the SUMO navigation environment. The only code that includes libsumo.
file(GLOB GIN_ENVS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gin_envs ${GIN_ENVS_SOURCES})
add_library(gin::envs ALIAS gin_envs)
target_include_directories(gin_envs PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gin_envs PUBLIC gin::core PRIVATE SUMO::libsumocpp)
target_compile_definitions(gin_envs PRIVATE
  GIN_DEFAULT_MAP="${PROJECT_SOURCE_DIR}/data/maps/default.net.xml")
gin_use_pch(gin_envs)
# sumo_assert.cpp defines glibc's __assert_fail (SUMO assertions become exceptions): it must
# not see <assert.h>, so it skips the precompiled header (which includes torch).
set_source_files_properties(sumo_assert.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
