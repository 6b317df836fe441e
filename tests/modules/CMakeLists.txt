file(GLOB TEST_MODULES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
gin_add_gtest(test_modules SOURCES ${TEST_MODULES_SOURCES} LIBS gin::modules)
# The same suite once more on torch's own operators, as on a processor without AVX2: every
# fallback of modules/detail (the kernel paths skip themselves) stays tested.
add_test(NAME ModulesOnTorchOperators.AllModuleTests COMMAND test_modules)
set_tests_properties(ModulesOnTorchOperators.AllModuleTests PROPERTIES
  ENVIRONMENT "GIN_KERNELS=off" LABELS unit TIMEOUT 300)
# And on the AVX2 form of the product kernel (on an AVX-512 processor the default run takes the
# AVX-512 form; elsewhere this repeats it).
add_test(NAME ModulesOnAvx2Kernels.AllModuleTests COMMAND test_modules)
set_tests_properties(ModulesOnAvx2Kernels.AllModuleTests PROPERTIES
  ENVIRONMENT "GIN_KERNELS=avx2" LABELS unit TIMEOUT 300)
# A GIN_KERNELS value that names no form stops with a line naming it and what is allowed.
add_test(NAME ModulesKernelChoice.UnknownValueIsNamed
  COMMAND test_modules --gtest_filter=Sgemm.EqualsTorchProductOverShapesAndOptions)
set_tests_properties(ModulesKernelChoice.UnknownValueIsNamed PROPERTIES
  ENVIRONMENT "GIN_KERNELS=sse9" LABELS unit TIMEOUT 120
  PASS_REGULAR_EXPRESSION "GIN_KERNELS=sse9: allowed are auto, avx512, avx2 and off")
