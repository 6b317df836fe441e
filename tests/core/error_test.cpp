#include <gtest/gtest.h>

#include <string>

#include "gin/error.h"

TEST(Checks, ReportFileLineAndBothValues) {
  try {
    const int a = 3, b = 4;
    GIN_CHECK_EQ(a, b);
    FAIL() << "no throw";
  } catch (const gin::Error& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("tests/core/error_test.cpp:", 0), 0u) << msg;
    EXPECT_NE(msg.find("a == b (3 vs 4)"), std::string::npos) << msg;
  }
}

TEST(Checks, MessageIsStreamed) {
  try {
    GIN_CHECK(1 > 2, "x=" << 5);
    FAIL() << "no throw";
  } catch (const gin::Error& e) {
    EXPECT_NE(std::string(e.what()).find("check failed: 1 > 2 (x=5)"), std::string::npos);
  }
}

TEST(Checks, PassingChecksDoNotThrow) {
  EXPECT_NO_THROW(GIN_CHECK_LT(1, 2));
  EXPECT_NO_THROW(GIN_CHECK_GE(2.0, 2.0));
  EXPECT_NO_THROW(GIN_CHECK(true, ""));
}

TEST(Errors, FamilyDerivesFromError) {
  EXPECT_THROW(throw gin::ConfigError("x"), gin::Error);
  EXPECT_THROW(throw gin::SimulationError("x"), gin::Error);
  EXPECT_THROW(throw gin::CheckpointError("x"), gin::Error);
  EXPECT_THROW(throw gin::UsageError("x"), gin::Error);
}
