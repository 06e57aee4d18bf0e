#include "dmsnav/nav/checkers.hpp"

#include <gtest/gtest.h>

namespace dmsnav::nav {
namespace {

TEST(SimpleGoalChecker, NeedsPositionThenYaw) {
  SimpleGoalChecker g(GoalCheckerParams{});
  EXPECT_FALSE(g.isGoalReached({0.3, 0, 0}, {0, 0, 0}));
  EXPECT_FALSE(g.isGoalReached({0.2, 0, 1.0}, {0, 0, 0}));
  EXPECT_TRUE(g.isGoalReached({0.2, 0, 0.2}, {0, 0, 0}));
}

TEST(SimpleGoalChecker, StatefulKeepsThePositionOnceReached) {
  SimpleGoalChecker g(GoalCheckerParams{});
  EXPECT_FALSE(g.isGoalReached({0.2, 0, 1.0}, {0, 0, 0}));
  EXPECT_TRUE(g.isGoalReached({0.3, 0, 0.0}, {0, 0, 0}));  // drifted out, yaw only now
  g.reset();
  EXPECT_FALSE(g.isGoalReached({0.3, 0, 0.0}, {0, 0, 0}));
}

TEST(SimpleProgressChecker, FailsWithoutMovementForTheAllowance) {
  SimpleProgressChecker p(ProgressCheckerParams{0.5, 10.0});
  EXPECT_TRUE(p.check({0, 0, 0}, Time::fromSeconds(0)));
  EXPECT_TRUE(p.check({0.4, 0, 0}, Time::fromSeconds(9.9)));
  EXPECT_FALSE(p.check({0.4, 0, 0}, Time::fromSeconds(10.1)));
  EXPECT_TRUE(p.check({0.6, 0, 0}, Time::fromSeconds(10.2)));  // moved: new baseline
  EXPECT_TRUE(p.check({0.6, 0, 0}, Time::fromSeconds(20.1)));
}

}  // namespace
}  // namespace dmsnav::nav
