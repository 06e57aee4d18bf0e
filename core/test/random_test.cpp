#include "dmsnav/core/random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <optional>

namespace dmsnav {
namespace {

TEST(Rng, SameSeedSameSequenceDifferentSeedDifferent) {
  Rng a(7), b(7), c(8);
  for (int i = 0; i < 100; ++i) {
    const double x = a.normal();
    EXPECT_EQ(x, b.normal());
    (void)c;
  }
  EXPECT_NE(Rng(7).uniform(), Rng(8).uniform());
}

TEST(Rng, NormalHasRequestedMoments) {
  Rng rng(1);
  double sum = 0, sum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal(1.0, 2.0);
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 1.0, 0.02);
  EXPECT_NEAR(std::sqrt(sum2 / n - mean * mean), 2.0, 0.02);
}

TEST(Rng, DeriveSeedSeparatesStreams) {
  EXPECT_NE(deriveSeed(1, 0, 0), deriveSeed(1, 1, 0));
  EXPECT_NE(deriveSeed(1, 0, 1), deriveSeed(1, 1, 0));
  EXPECT_EQ(deriveSeed(5, 2, 3), deriveSeed(5, 2, 3));
}

// Seeds go through JSON into JavaScript and jq 1.6 as doubles: every derived seed stays below
// 2^53, including those of bases and indices near the top of uint64.
TEST(Rng, DerivedSeedsAreBelowTwoToThe53) {
  uint64_t high_bits = 0;
  for (uint64_t base : {uint64_t{0}, uint64_t{1}, kMaxSeed, UINT64_MAX}) {
    for (uint64_t a = 0; a < 200; ++a) {
      const uint64_t seed = deriveSeed(base, a, a * 7, a * 13);
      EXPECT_LE(seed, kMaxSeed);
      EXPECT_EQ(static_cast<uint64_t>(static_cast<double>(seed)), seed);
      high_bits |= seed >> 40;
    }
  }
  // The mask keeps 53 bits, not fewer: the top ones are used.
  EXPECT_EQ(high_bits >> 12, 1u);
}

TEST(Rng, UserSeedsMustBeBelowTwoToThe53) {
  EXPECT_EQ(kMaxSeed, 9007199254740991u);
  EXPECT_TRUE(isValidSeed(9007199254740991u));
  EXPECT_FALSE(isValidSeed(9007199254740992u));
  EXPECT_EQ(parseSeed("9007199254740991"), std::optional<uint64_t>(9007199254740991u));
  EXPECT_EQ(parseSeed("0"), std::optional<uint64_t>(0));
  for (const char* bad : {"9007199254740992", "11118928094391531714", "99999999999999999999999",
                          "-1", "+1", "1.5", "", " 1", "1e3"}) {
    EXPECT_FALSE(parseSeed(bad).has_value()) << bad;
  }
}

}  // namespace
}  // namespace dmsnav
