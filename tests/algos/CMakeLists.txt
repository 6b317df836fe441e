file(GLOB TEST_ALGOS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
gin_add_gtest(test_algos SOURCES ${TEST_ALGOS_SOURCES} LIBS gin::algos gin_test_fixtures)
# Prints the exact numbers a fixed seed gives for every composition (compare two builds).
add_executable(agent_digest agent_digest.cpp)
target_link_libraries(agent_digest PRIVATE gin_project_options gin::algos gin_test_fixtures)
gin_use_pch(agent_digest)
# Prints how a WCSAC multiplier setting behaves on the speed-limit toy (docs/notes/wcsac-constraint.md).
add_executable(constraint_sweep constraint_sweep.cpp)
target_link_libraries(constraint_sweep PRIVATE gin_project_options gin::algos gin_test_fixtures)
gin_use_pch(constraint_sweep)
