# gin::algos: SAC, WCSAC, GIN (issue: algorithms). Placeholder until that issue lands.
add_library(gin_algos INTERFACE)
add_library(gin::algos ALIAS gin_algos)
target_link_libraries(gin_algos INTERFACE gin::core gin::modules)
