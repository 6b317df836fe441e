file(GLOB TEST_EXPERIMENTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
gin_add_gtest(test_experiments SOURCES ${TEST_EXPERIMENTS_SOURCES} LIBS gin::experiments gin_test_fixtures)
target_compile_definitions(test_experiments PRIVATE
  GIN_EXECUTABLE="$<TARGET_FILE:gin>" GIN_DRIVE_EXECUTABLE="$<TARGET_FILE:gin-drive>")
add_dependencies(test_experiments gin gin-drive)
