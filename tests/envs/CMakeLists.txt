# test_envs: the SUMO environment, the path-tracking feature and the rule driver. Suites whose
# name contains "Sumo" start real SUMO simulations (label sumo); the others are unit tests.
file(GLOB TEST_ENVS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
gin_add_gtest(test_envs SOURCES ${TEST_ENVS_SOURCES} LIBS gin::envs gin::envs_sumo)
# remote_worker_test.cpp starts `gin-env-worker --listen` itself.
target_compile_definitions(test_envs PRIVATE GIN_TEST_ENV_WORKER="$<TARGET_FILE:gin_env_worker>")
