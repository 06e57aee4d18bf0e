// Cases modelled on BT.CPP's gtest_parallel.cpp.

#include <gtest/gtest.h>

#include "support/test_nodes.hpp"

namespace dmsnav::bt {
namespace {

using testing::TreeFixture;

const char* kThree =
    "<TestAsync name=\"a\"/><TestAsync name=\"b\"/><TestAsync name=\"c\"/></Parallel>";

TEST(Parallel, DefaultNeedsAllToSucceedAndOneToFail) {
  TreeFixture f(std::string("<Parallel>") + kThree);
  f.async("a").setRunningTicks(1);
  f.async("b").setRunningTicks(2);
  f.async("c").setRunningTicks(3);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::SUCCESS);
  // A completed child is not ticked again.
  EXPECT_EQ(f.async("a").ticks(), 2);
  EXPECT_EQ(f.async("c").ticks(), 4);
}

TEST(Parallel, SuccessCountStopsEarlyAndHaltsTheRest) {
  TreeFixture f(std::string("<Parallel success_count=\"2\">") + kThree);
  f.async("a").setRunningTicks(1);
  f.async("b").setRunningTicks(1);
  f.async("c").setRunningTicks(9);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(f.async("c").halts(), 1);
}

TEST(Parallel, FailureCountAndImpossibleSuccess) {
  TreeFixture f(std::string("<Parallel success_count=\"3\" failure_count=\"2\">") + kThree);
  f.async("a").setRunningTicks(0);
  f.async("a").setResult(NodeStatus::FAILURE);
  f.async("b").setRunningTicks(5);
  f.async("c").setRunningTicks(5);
  // One failure makes 3 successes impossible, before failure_count is reached.
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::FAILURE);
}

TEST(Parallel, NegativeCountsCountFromTheEnd) {
  TreeFixture f(std::string("<Parallel success_count=\"-2\" failure_count=\"-1\">") + kThree);
  f.async("a").setRunningTicks(0);
  f.async("b").setRunningTicks(0);
  f.async("c").setRunningTicks(9);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::SUCCESS);  // -2 of 3 children = 2
}

TEST(Parallel, V3ThresholdNamesAreTranslated) {
  BtFactory factory;
  testing::registerTestNodes(factory);
  Tree tree = factory.createTreeFromText(
      "<root><BehaviorTree ID=\"Main\"><Parallel success_threshold=\"1\" "
      "failure_threshold=\"1\"><TestAction/><TestAsync/></Parallel></BehaviorTree></root>");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
}

TEST(Parallel, MoreRequiredSuccessesThanChildrenIsAnError) {
  TreeFixture f("<Parallel success_count=\"3\"><TestAction/><TestAction/></Parallel>");
  EXPECT_THROW(f.tree.tickOnce(), NodeExecutionError);
}

TEST(ParallelAll, RunsEveryChildToTheEndThenCountsFailures) {
  TreeFixture f(
      "<ParallelAll max_failures=\"2\"><TestAsync name=\"a\"/><TestAsync name=\"b\"/>"
      "<TestAsync name=\"c\"/></ParallelAll>");
  f.async("a").setRunningTicks(0);
  f.async("a").setResult(NodeStatus::FAILURE);
  f.async("b").setRunningTicks(2);
  f.async("c").setRunningTicks(1);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::SUCCESS);  // 1 failure < 2
  f.async("b").setResult(NodeStatus::FAILURE);
  f.async("b").setRunningTicks(0);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::FAILURE);  // 2 failures
}

}  // namespace
}  // namespace dmsnav::bt
