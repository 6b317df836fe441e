gin_add_gtest(test_experiments
  SOURCES cli_test.cpp
  LIBS gin::experiments)
target_compile_definitions(test_experiments PRIVATE GIN_EXECUTABLE="$<TARGET_FILE:gin>")
add_dependencies(test_experiments gin)
