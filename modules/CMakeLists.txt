# gin::modules: torch::nn components (graph conv, encoders, decoder, heads, actor, critics) and
# the TorchScript export. Sources are globbed so that components can be added without edits.
file(GLOB_RECURSE GIN_MODULES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gin_modules ${GIN_MODULES_SOURCES})
add_library(gin::modules ALIAS gin_modules)
target_include_directories(gin_modules PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gin_modules PUBLIC gin::core torch)
gin_use_pch(gin_modules)
# The GRU gate loop is vectorised by the compiler: it needs -O3 and -fno-trapping-math (to
# if-convert the clamps), and it includes no torch header, so it skips the precompiled header.
set_source_files_properties(detail/gru_gates.cpp PROPERTIES COMPILE_OPTIONS "-O3;-fno-trapping-math"
                                                             SKIP_PRECOMPILE_HEADERS ON)
# The product kernel (AVX-512 and AVX2 forms): -O3 for its unrolled register tiles, no torch header.
set_source_files_properties(detail/sgemm.cpp PROPERTIES COMPILE_OPTIONS "-O3;-Wno-maybe-uninitialized"
                                                         SKIP_PRECOMPILE_HEADERS ON)
# The dropout-mask hash loop: -O3 to vectorise it (no torch header).
set_source_files_properties(detail/mask_kernel.cpp PROPERTIES COMPILE_OPTIONS "-O3"
                                                              SKIP_PRECOMPILE_HEADERS ON)
# The GRU rollout (decoder and training encoder GRU) and the graph block's per-sample loops (the elementwise work around the
# products): -O3, no torch header.
set_source_files_properties(detail/gru_rollout_kernel.cpp detail/graph_block_kernel.cpp PROPERTIES COMPILE_OPTIONS "-O3;-fno-trapping-math"
                                                                SKIP_PRECOMPILE_HEADERS ON)
