# gin::modules: torch::nn components (issue: neural modules). Placeholder until that issue lands.
add_library(gin_modules INTERFACE)
add_library(gin::modules ALIAS gin_modules)
target_link_libraries(gin_modules INTERFACE gin::core torch)
