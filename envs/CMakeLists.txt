# gin::envs: the SUMO navigation environment (issue: SUMO environment). Placeholder until it lands.
add_library(gin_envs INTERFACE)
add_library(gin::envs ALIAS gin_envs)
target_link_libraries(gin_envs INTERFACE gin::core SUMO::libsumocpp)
