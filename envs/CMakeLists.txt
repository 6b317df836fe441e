# The SUMO navigation environment, in three parts:
#   gin_envs_common  the data types, the road network, the worker protocol and process, the
#                    rule driver (no libsumo). Neither it nor the worker links torch (gin::base
#                    only, no precompiled torch header): a worker starts without loading libtorch
#   gin_envs_sumo    the simulation on libsumo (envs/sumo/): only the worker links it
#   gin-env-worker   the simulator process (envs/worker/), one per NavigationEnv
#   gin-env-worker-traci  the same sources on libtraci (envs/sumo/sumo_api.h): SUMO in a sumo or
#                    sumo-gui process of its own; what --gui runs
#   gin_envs         (gin::envs) NavigationEnv, the facade the rest of the project uses, and
#                    EnvPool (several at once); it
#                    starts gin-env-worker, so building it builds the worker too
file(GLOB GIN_ENVS_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM GIN_ENVS_COMMON_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/navigation_env.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/env_pool.cpp)
add_library(gin_envs_common ${GIN_ENVS_COMMON_SOURCES})
target_include_directories(gin_envs_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gin_envs_common PUBLIC gin::base)
target_compile_definitions(gin_envs_common PRIVATE
  GIN_DEFAULT_MAP="${PROJECT_SOURCE_DIR}/data/maps/default.net.xml"
  GIN_PROBE_MAP="${PROJECT_SOURCE_DIR}/data/maps/probe.net.xml")

file(GLOB GIN_ENVS_SUMO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sumo/*.cpp)
add_library(gin_envs_sumo ${GIN_ENVS_SUMO_SOURCES})
add_library(gin::envs_sumo ALIAS gin_envs_sumo)
target_link_libraries(gin_envs_sumo PUBLIC gin_envs_common PRIVATE SUMO::libsumocpp)

# Beside gin and gin-drive, where NavigationEnv looks first.
add_executable(gin_env_worker worker/gin_env_worker.cpp)
set_target_properties(gin_env_worker PROPERTIES OUTPUT_NAME gin-env-worker
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/experiments)
target_link_libraries(gin_env_worker PRIVATE gin_project_options gin_envs_sumo)

# The same simulation and worker on libtraci, for --gui: sumo-gui is a process of its own that
# the worker steps over TraCI (libsumo's built-in GUI can be started once and not reloaded).
add_library(gin_envs_sumo_traci ${GIN_ENVS_SUMO_SOURCES})
target_compile_definitions(gin_envs_sumo_traci PUBLIC GIN_SUMO_OVER_TRACI)
target_link_libraries(gin_envs_sumo_traci PUBLIC gin_envs_common PRIVATE SUMO::libtracicpp)
add_executable(gin_env_worker_traci worker/gin_env_worker.cpp)
set_target_properties(gin_env_worker_traci PROPERTIES OUTPUT_NAME gin-env-worker-traci
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/experiments)
target_link_libraries(gin_env_worker_traci PRIVATE gin_project_options gin_envs_sumo_traci)

add_library(gin_envs navigation_env.cpp env_pool.cpp)
add_library(gin::envs ALIAS gin_envs)
target_link_libraries(gin_envs PUBLIC gin_envs_common gin::core)
target_compile_definitions(gin_envs PRIVATE GIN_ENV_WORKER_PATH="$<TARGET_FILE:gin_env_worker>"
  GIN_ENV_WORKER_TRACI_PATH="$<TARGET_FILE:gin_env_worker_traci>")
add_dependencies(gin_envs gin_env_worker gin_env_worker_traci)
gin_use_pch(gin_envs)
