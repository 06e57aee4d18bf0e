// Cases modelled on BT.CPP's gtest_reactive.cpp and Nav2's control-node tests.

#include <gtest/gtest.h>

#include "support/test_nodes.hpp"

namespace dmsnav::bt {
namespace {

using testing::TreeFixture;

TEST(ReactiveSequence, RechecksConditionsEveryTick) {
  TreeFixture f(
      "<ReactiveSequence><TestCondition name=\"c\"/><TestAsync name=\"run\"/>"
      "</ReactiveSequence>");
  f.async("run").setRunningTicks(2);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(f.condition("c").ticks(), 3);
  EXPECT_EQ(f.async("run").starts(), 1);
}

TEST(ReactiveSequence, AFailingConditionHaltsTheRunningAction) {
  TreeFixture f(
      "<ReactiveSequence><TestCondition name=\"c\"/><TestAsync name=\"run\"/>"
      "</ReactiveSequence>");
  f.async("run").setRunningTicks(5);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::RUNNING);
  f.condition("c").setResult(NodeStatus::FAILURE);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(f.async("run").halts(), 1);
  EXPECT_EQ(f.statusOf("run"), NodeStatus::IDLE);
}

TEST(ReactiveSequence, ARunningChildHaltsTheOtherRunningOne) {
  // The documented trap (docs/bt.md): the first async child that succeeded is restarted when
  // the second one runs, because every tick starts over.
  TreeFixture f(
      "<ReactiveSequence><TestAsync name=\"first\"/><TestAsync name=\"second\"/>"
      "</ReactiveSequence>");
  f.async("first").setRunningTicks(1);
  f.async("second").setRunningTicks(3);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::RUNNING);  // first RUNNING
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::RUNNING);  // first SUCCESS, second starts
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::RUNNING);  // first restarted: halts second
  EXPECT_EQ(f.async("first").starts(), 2);
  EXPECT_EQ(f.async("second").halts(), 1);
}

TEST(ReactiveFallback, AConditionThatSucceedsHaltsTheRecovery) {
  // Nav2's pattern ReactiveFallback(GoalUpdated, RoundRobin(recoveries)).
  TreeFixture f(
      "<ReactiveFallback><TestCondition name=\"goal_updated\"/><TestAsync name=\"recovery\"/>"
      "</ReactiveFallback>");
  f.condition("goal_updated").setResult(NodeStatus::FAILURE);
  f.async("recovery").setRunningTicks(5);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::RUNNING);
  f.condition("goal_updated").setResult(NodeStatus::SUCCESS);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(f.async("recovery").halts(), 1);
}

TEST(ReactiveFallback, FailsWhenAllChildrenFail) {
  TreeFixture f(
      "<ReactiveFallback><TestCondition name=\"a\"/><TestCondition name=\"b\"/>"
      "</ReactiveFallback>");
  f.condition("a").setResult(NodeStatus::FAILURE);
  f.condition("b").setResult(NodeStatus::FAILURE);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(f.condition("a").ticks(), 2);
}

TEST(IfThenElse, TakesTheBranchOfTheCondition) {
  TreeFixture f(
      "<IfThenElse><TestCondition name=\"c\"/><TestAction name=\"then\"/>"
      "<TestAction name=\"else\"/></IfThenElse>");
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::SUCCESS);
  f.condition("c").setResult(NodeStatus::FAILURE);
  f.action("else").setResult(NodeStatus::FAILURE);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(f.action("then").ticks(), 1);
  EXPECT_EQ(f.action("else").ticks(), 1);
}

TEST(IfThenElse, DoesNotRecheckTheConditionWhileTheBranchRuns) {
  TreeFixture f("<IfThenElse><TestCondition name=\"c\"/><TestAsync name=\"then\"/></IfThenElse>");
  f.async("then").setRunningTicks(2);
  f.tree.tickOnce();
  f.tree.tickOnce();
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(f.condition("c").ticks(), 1);
}

TEST(IfThenElse, WithoutElseAFalseConditionFails) {
  TreeFixture f("<IfThenElse><TestCondition name=\"c\"/><TestAction name=\"then\"/></IfThenElse>");
  f.condition("c").setResult(NodeStatus::FAILURE);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::FAILURE);
}

TEST(WhileDoElse, SwitchingBranchHaltsTheOtherOne) {
  TreeFixture f(
      "<WhileDoElse><TestCondition name=\"c\"/><TestAsync name=\"do\"/>"
      "<TestAsync name=\"else\"/></WhileDoElse>");
  f.async("do").setRunningTicks(5);
  f.async("else").setRunningTicks(5);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::RUNNING);
  f.condition("c").setResult(NodeStatus::FAILURE);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(f.async("do").halts(), 1);
  EXPECT_EQ(f.async("else").starts(), 1);
  EXPECT_EQ(f.condition("c").ticks(), 2);
}

TEST(Switch, TicksTheMatchingCaseOrTheDefault) {
  TreeFixture f(
      "<Switch3 variable=\"{mode}\" case_1=\"dock\" case_2=\"2\" case_3=\"patrol\">"
      "<TestAction name=\"dock\"/><TestAction name=\"two\"/><TestAction name=\"patrol\"/>"
      "<TestAction name=\"default\"/></Switch3>");
  f.tree.rootBlackboard().set<std::string>("mode", "patrol");
  f.tree.tickOnce();
  f.tree.rootBlackboard().set<std::string>("mode", "2.0");  // equal as numbers
  f.tree.tickOnce();
  f.tree.rootBlackboard().set<std::string>("mode", "other");
  f.tree.tickOnce();
  EXPECT_EQ(f.action("patrol").ticks(), 1);
  EXPECT_EQ(f.action("two").ticks(), 1);
  EXPECT_EQ(f.action("default").ticks(), 1);
  EXPECT_EQ(f.action("dock").ticks(), 0);
}

TEST(Switch, AChangeOfCaseHaltsTheRunningChild) {
  TreeFixture f(
      "<Switch2 variable=\"{mode}\" case_1=\"a\" case_2=\"b\">"
      "<TestAsync name=\"a\"/><TestAsync name=\"b\"/><TestAction name=\"default\"/></Switch2>");
  f.async("a").setRunningTicks(5);
  f.async("b").setRunningTicks(5);
  f.tree.rootBlackboard().set<std::string>("mode", "a");
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::RUNNING);
  f.tree.rootBlackboard().set<std::string>("mode", "b");
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(f.async("a").halts(), 1);
}

TEST(TryCatch, RunsTheCatchChildAfterAFailureAndFails) {
  TreeFixture f(
      "<TryCatch><TestAction name=\"try1\"/><TestAction name=\"try2\"/>"
      "<TestAction name=\"catch\"/></TryCatch>");
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(f.action("catch").ticks(), 0);
  f.action("try2").setResult(NodeStatus::FAILURE);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(f.action("catch").ticks(), 1);
}

TEST(TryCatch, CatchOnHaltRunsTheCatchChild) {
  TreeFixture f(
      "<TryCatch catch_on_halt=\"true\"><TestAsync name=\"try\"/>"
      "<TestAction name=\"catch\"/></TryCatch>");
  f.async("try").setRunningTicks(5);
  f.tree.tickOnce();
  f.tree.haltTree();
  EXPECT_EQ(f.async("try").halts(), 1);
  EXPECT_EQ(f.action("catch").ticks(), 1);
}

}  // namespace
}  // namespace dmsnav::bt
