gin_add_gtest(test_core
  SOURCES config_test.cpp seed_test.cpp error_test.cpp
  LIBS gin::core)
