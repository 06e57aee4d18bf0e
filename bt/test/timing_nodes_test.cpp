// Timeout, Delay and Sleep read the tree's tick clock (simulated), never a timer thread.

#include <gtest/gtest.h>

#include "support/test_nodes.hpp"

namespace dmsnav::bt {
namespace {

using testing::TreeFixture;

TEST(Timeout, HaltsTheChildWhenTheTickClockPassesTheDeadline) {
  TreeFixture f("<Timeout msec=\"100\"><TestAsync name=\"run\"/></Timeout>");
  f.async("run").setRunningTicks(100);
  ManualClock& clock = *f.tree.manualClock();
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::RUNNING);
  clock.advance(Duration::fromMilliseconds(99));
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::RUNNING);
  clock.advance(Duration::fromMilliseconds(1));
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(f.async("run").halts(), 1);
  EXPECT_EQ(f.async("run").ticks(), 2);
}

TEST(Timeout, AChildThatFinishesInTimePassesThrough) {
  TreeFixture f("<Timeout msec=\"100\"><TestAsync name=\"run\"/></Timeout>");
  f.async("run").setRunningTicks(1);
  f.tree.tickOnce();
  f.tree.manualClock()->advance(Duration::fromMilliseconds(50));
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::SUCCESS);
}

TEST(Delay, TicksTheChildOnlyAfterTheDelay) {
  TreeFixture f("<Delay delay_msec=\"200\"><TestAction name=\"a\"/></Delay>");
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::RUNNING);
  f.tree.manualClock()->advance(Duration::fromMilliseconds(150));
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(f.action("a").ticks(), 0);
  f.tree.manualClock()->advance(Duration::fromMilliseconds(50));
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(f.action("a").ticks(), 1);
}

TEST(Sleep, SucceedsAfterMsecOfSimulatedTime) {
  TreeFixture f("<Sleep msec=\"300\"/>");
  EXPECT_EQ(f.tree.tickWhileRunning(), NodeStatus::SUCCESS);
  // tickWhileRunning advances the tree's manual clock by 10 ms between ticks.
  EXPECT_EQ(f.tree.now().ns, Duration::fromMilliseconds(300).ns);
}

TEST(Sleep, ReadsAnExternalClockWhenTheFactoryHasOne) {
  BtFactory factory;
  Time now{};
  factory.setClock([&now] { return now; });
  Tree tree = factory.createTreeFromText(testing::mainTree("<Sleep msec=\"20\"/>"));
  EXPECT_EQ(tree.manualClock(), nullptr);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  now = now + Duration::fromMilliseconds(20);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
}

}  // namespace
}  // namespace dmsnav::bt
