// Cases modelled on BT.CPP's gtest_sequence.cpp and gtest_fallback.cpp.

#include <gtest/gtest.h>

#include "support/test_nodes.hpp"

namespace dmsnav::bt {
namespace {

using testing::TreeFixture;

TEST(Sequence, SucceedsWhenAllChildrenSucceed) {
  TreeFixture f("<Sequence><TestAction name=\"a\"/><TestAction name=\"b\"/></Sequence>");
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(f.action("a").ticks(), 1);
  EXPECT_EQ(f.action("b").ticks(), 1);
}

TEST(Sequence, StopsAtTheFirstFailure) {
  TreeFixture f("<Sequence><TestAction name=\"a\"/><TestAction name=\"b\"/></Sequence>");
  f.action("a").setResult(NodeStatus::FAILURE);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(f.action("b").ticks(), 0);
}

TEST(Sequence, ResumesAtTheRunningChildWithoutRetickingEarlierOnes) {
  TreeFixture f("<Sequence><TestCondition name=\"c\"/><TestAsync name=\"run\"/></Sequence>");
  f.async("run").setRunningTicks(2);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(f.condition("c").ticks(), 1);
  EXPECT_EQ(f.async("run").starts(), 1);
}

TEST(Sequence, FailureAfterRunningRestartsFromTheFirstChild) {
  TreeFixture f("<Sequence><TestAction name=\"a\"/><TestAsync name=\"run\"/></Sequence>");
  f.async("run").setRunningTicks(1);
  f.async("run").setResult(NodeStatus::FAILURE);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(f.action("a").ticks(), 1);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(f.action("a").ticks(), 2);
}

TEST(Sequence, HaltingTheTreeHaltsOnlyTheRunningChild) {
  TreeFixture f("<Sequence><TestAction name=\"a\"/><TestAsync name=\"run\"/></Sequence>");
  f.async("run").setRunningTicks(5);
  f.tree.tickOnce();
  f.tree.haltTree();
  EXPECT_EQ(f.async("run").halts(), 1);
  EXPECT_EQ(f.statusOf("a"), NodeStatus::IDLE);
  EXPECT_EQ(f.statusOf("run"), NodeStatus::IDLE);
}

TEST(SequenceWithMemory, ResumesAtTheFailedChild) {
  TreeFixture f(
      "<SequenceWithMemory><TestAction name=\"a\"/><TestAction name=\"b\"/>"
      "</SequenceWithMemory>");
  f.action("b").setResult(NodeStatus::FAILURE);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::FAILURE);
  f.action("b").setResult(NodeStatus::SUCCESS);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(f.action("a").ticks(), 1);
  EXPECT_EQ(f.action("b").ticks(), 2);
}

TEST(SequenceWithMemory, V3SequenceStarIsTheSameNode) {
  BtFactory factory;
  testing::registerTestNodes(factory);
  Tree tree = factory.createTreeFromText(
      "<root><BehaviorTree ID=\"Main\"><SequenceStar><TestAction name=\"a\"/>"
      "<TestAction name=\"b\"/></SequenceStar></BehaviorTree></root>");
  auto& b = testing::findNode<testing::ScriptedAction>(tree, "b");
  b.setResult(NodeStatus::FAILURE);
  tree.tickOnce();
  b.setResult(NodeStatus::SUCCESS);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(testing::findNode<testing::ScriptedAction>(tree, "a").ticks(), 1);
}

TEST(Fallback, StopsAtTheFirstSuccess) {
  TreeFixture f("<Fallback><TestAction name=\"a\"/><TestAction name=\"b\"/></Fallback>");
  f.action("a").setResult(NodeStatus::FAILURE);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(f.action("b").ticks(), 1);
  f.action("a").setResult(NodeStatus::SUCCESS);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(f.action("b").ticks(), 1);
}

TEST(Fallback, FailsWhenAllChildrenFail) {
  TreeFixture f("<Fallback><TestAction name=\"a\"/><TestAction name=\"b\"/></Fallback>");
  f.action("a").setResult(NodeStatus::FAILURE);
  f.action("b").setResult(NodeStatus::FAILURE);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::FAILURE);
}

TEST(Fallback, ResumesAtTheRunningChild) {
  TreeFixture f("<Fallback><TestCondition name=\"c\"/><TestAsync name=\"run\"/></Fallback>");
  f.condition("c").setResult(NodeStatus::FAILURE);
  f.async("run").setRunningTicks(1);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(f.condition("c").ticks(), 1);
}

TEST(AsyncSequence, YieldsAfterEachChildThatCompletedAtOnce) {
  TreeFixture f("<AsyncSequence><TestAction name=\"a\"/><TestAction name=\"b\"/></AsyncSequence>");
  EXPECT_EQ(f.tree.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(f.action("b").ticks(), 0);
  EXPECT_EQ(f.tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  // tickOnce follows the wake-up signal and finishes within one call.
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::SUCCESS);
}

}  // namespace
}  // namespace dmsnav::bt
