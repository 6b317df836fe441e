#include <gtest/gtest.h>

#include <set>

#include "gin/seed.h"

TEST(Seed, DerivationIsStableAndDistinct) {
  EXPECT_EQ(gin::derive_seed(1, "sumo"), gin::derive_seed(1, "sumo"));
  EXPECT_NE(gin::derive_seed(1, "sumo"), gin::derive_seed(1, "torch"));
  EXPECT_NE(gin::derive_seed(1, "sumo"), gin::derive_seed(2, "sumo"));
  std::set<std::uint64_t> episodes;
  for (std::uint64_t k = 0; k < 1000; ++k) episodes.insert(gin::derive_seed(42, k));
  EXPECT_EQ(episodes.size(), 1000u);
}

TEST(Seed, KnownValues) {
  // Published SplitMix64 output for state 0 (first value of the reference generator).
  EXPECT_EQ(gin::splitmix64(0), 0xE220A8397B1DCDAFULL);
  // FNV-1a 64 of the empty string is the offset basis; of "a" a published test vector.
  EXPECT_EQ(gin::fnv1a64(""), 0xCBF29CE484222325ULL);
  EXPECT_EQ(gin::fnv1a64("a"), 0xAF63DC4C8601EC8CULL);
}
