file(GLOB TEST_MODULES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
gin_add_gtest(test_modules SOURCES ${TEST_MODULES_SOURCES} LIBS gin::modules)
# The same suite once more on torch's own operators, as on a processor without AVX-512: every
# fallback of modules/detail (the AVX-512 kernel paths skip themselves) stays tested.
add_test(NAME ModulesWithoutAvx512.AllModuleTests COMMAND test_modules)
set_tests_properties(ModulesWithoutAvx512.AllModuleTests PROPERTIES
  ENVIRONMENT "GIN_DISABLE_AVX512=1" LABELS unit TIMEOUT 300)
