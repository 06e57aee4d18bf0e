#include "dmsnav/eval/wilson.hpp"

#include <gtest/gtest.h>

namespace dmsnav::eval {
namespace {

TEST(Wilson, MatchesKnownValues) {
  // 16/25 = 64%: the thesis' Table 9 std success at 0.75 m/s.
  const auto a = wilsonInterval(16, 25);
  ASSERT_TRUE(a);
  EXPECT_NEAR(a->low, 0.4452, 5e-4);
  EXPECT_NEAR(a->high, 0.7975, 5e-4);
  // 97/100 (SPEC 11.1's example): [0.915, 0.990].
  const auto b = wilsonInterval(97, 100);
  EXPECT_NEAR(b->low, 0.9155, 5e-4);
  EXPECT_NEAR(b->high, 0.9897, 5e-4);
  // 2/100: [0.0055, 0.0700].
  const auto c = wilsonInterval(2, 100);
  EXPECT_NEAR(c->low, 0.0055, 5e-4);
  EXPECT_NEAR(c->high, 0.0700, 5e-4);
}

TEST(Wilson, StaysInsideTheUnitIntervalAtTheEdges) {
  const auto none = wilsonInterval(0, 10);
  EXPECT_EQ(none->low, 0.0);
  EXPECT_NEAR(none->high, 0.2775, 5e-4);
  const auto all = wilsonInterval(10, 10);
  EXPECT_NEAR(all->low, 0.7225, 5e-4);
  EXPECT_EQ(all->high, 1.0);
}

TEST(Wilson, IsSymmetricUnderSwappingSuccessAndFailure) {
  for (long k = 0; k <= 25; ++k) {
    const auto p = wilsonInterval(k, 25);
    const auto q = wilsonInterval(25 - k, 25);
    EXPECT_NEAR(p->low, 1.0 - q->high, 1e-12);
    EXPECT_NEAR(p->high, 1.0 - q->low, 1e-12);
    EXPECT_LE(p->low, static_cast<double>(k) / 25);
    EXPECT_GE(p->high, static_cast<double>(k) / 25);
  }
}

TEST(Wilson, NarrowsWithMoreTrials) {
  const auto small = wilsonInterval(16, 25);
  const auto large = wilsonInterval(640, 1000);
  EXPECT_LT(large->high - large->low, small->high - small->low);
}

TEST(Wilson, NoTrialsHaveNoInterval) { EXPECT_FALSE(wilsonInterval(0, 0)); }

}  // namespace
}  // namespace dmsnav::eval
