#include "dmsnav/core/random.hpp"

#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace dmsnav
