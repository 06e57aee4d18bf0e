// Cases modelled on BT.CPP's gtest_decorator.cpp and Nav2's decorator tests.

#include <gtest/gtest.h>

#include <deque>
#include <memory>

#include "support/test_nodes.hpp"

namespace dmsnav::bt {
namespace {

using testing::TreeFixture;

TEST(Inverter, SwapsSuccessAndFailure) {
  TreeFixture f("<Inverter><TestAction name=\"a\"/></Inverter>");
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::FAILURE);
  f.action("a").setResult(NodeStatus::FAILURE);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::SUCCESS);
}

TEST(ForceSuccessAndFailure, OverrideACompletedChild) {
  TreeFixture f(
      "<Sequence><ForceSuccess><AlwaysFailure/></ForceSuccess>"
      "<ForceFailure><AlwaysSuccess/></ForceFailure></Sequence>");
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::FAILURE);
}

TEST(RetryUntilSuccessful, RetriesAFailingChildUpToTheLimit) {
  TreeFixture f(
      "<RetryUntilSuccessful num_attempts=\"3\"><TestAction name=\"a\"/></RetryUntilSuccessful>");
  f.action("a").setResult(NodeStatus::FAILURE);
  EXPECT_EQ(f.tree.tickWhileRunning(), NodeStatus::FAILURE);
  EXPECT_EQ(f.action("a").ticks(), 3);
}

TEST(RetryUntilSuccessful, StopsAtTheFirstSuccess) {
  TreeFixture f(
      "<RetryUntilSuccessful num_attempts=\"5\"><TestAction name=\"a\"/></RetryUntilSuccessful>");
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(f.action("a").ticks(), 1);
}

TEST(RetryUntilSuccessful, V3MisspellingIsAccepted) {
  BtFactory factory;
  Tree tree = factory.createTreeFromText(
      "<root><BehaviorTree ID=\"Main\"><RetryUntilSuccesful num_attempts=\"2\">"
      "<AlwaysSuccess/></RetryUntilSuccesful></BehaviorTree></root>");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
}

TEST(Repeat, RepeatsASucceedingChildAndStopsOnFailure) {
  TreeFixture f("<Repeat num_cycles=\"3\"><TestAction name=\"a\"/></Repeat>");
  EXPECT_EQ(f.tree.tickWhileRunning(), NodeStatus::SUCCESS);
  EXPECT_EQ(f.action("a").ticks(), 3);
  f.action("a").setResult(NodeStatus::FAILURE);
  EXPECT_EQ(f.tree.tickWhileRunning(), NodeStatus::FAILURE);
  EXPECT_EQ(f.action("a").ticks(), 4);
}

TEST(KeepRunningUntilFailure, RunsUntilTheChildFails) {
  TreeFixture f("<KeepRunningUntilFailure><TestAction name=\"a\"/></KeepRunningUntilFailure>");
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::RUNNING);
  f.action("a").setResult(NodeStatus::FAILURE);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::FAILURE);
}

TEST(RunOnce, SkipsAfterTheFirstCompletion) {
  TreeFixture f(
      "<Sequence><RunOnce><TestAction name=\"a\"/></RunOnce><TestAction name=\"b\"/></Sequence>");
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(f.action("a").ticks(), 1);
  EXPECT_EQ(f.action("b").ticks(), 2);
}

TEST(RunOnce, RepeatsTheResultWhenNotSkipping) {
  TreeFixture f("<RunOnce then_skip=\"false\"><TestAction name=\"a\"/></RunOnce>");
  f.action("a").setResult(NodeStatus::FAILURE);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::FAILURE);
  f.action("a").setResult(NodeStatus::SUCCESS);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(f.action("a").ticks(), 1);
}

TEST(Precondition, TicksTheChildOnlyWhenTrue) {
  TreeFixture f(
      "<Precondition if=\"battery > 0.2\" else=\"SKIPPED\"><TestAction "
      "name=\"a\"/></Precondition>");
  f.tree.rootBlackboard().set("battery", 0.1);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::SKIPPED);
  f.tree.rootBlackboard().set("battery", 0.9);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(f.action("a").ticks(), 1);
}

TEST(Precondition, ASyntaxErrorIsReportedAtLoad) {
  BtFactory factory;
  try {
    factory.createTreeFromText(
        testing::mainTree("<Precondition if=\"battery >\"><AlwaysSuccess/></Precondition>"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "<Precondition>.if");
  }
}

TEST(LoopInt, PopsEveryValueIntoTheOutput) {
  BtFactory factory;
  std::vector<int> seen;
  factory.registerSimpleAction("Record",
                               [&seen](TreeNode& node) {
                                 seen.push_back(node.getInput<int>("v").value());
                                 return NodeStatus::SUCCESS;
                               },
                               {InputPort<int>("v")});
  Tree tree = factory.createTreeFromText(
      testing::mainTree("<LoopInt queue=\"3;1;4\" value=\"{x}\"><Record v=\"{x}\"/></LoopInt>"));
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
  EXPECT_EQ(seen, (std::vector<int>{3, 1, 4}));
  // A literal queue starts over when the node runs again.
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
  EXPECT_EQ(seen.size(), 6U);
}

TEST(LoopDouble, ReadsASharedQueueFromTheBlackboardAndEmptiesIt) {
  BtFactory factory;
  Tree tree = factory.createTreeFromText(
      testing::mainTree("<LoopDouble queue=\"{q}\" value=\"{v}\" "
                        "if_empty=\"FAILURE\"><AlwaysSuccess/></LoopDouble>"));
  auto queue = std::make_shared<std::deque<double>>(std::deque<double>{0.5, 1.5});
  tree.rootBlackboard().set("q", queue);
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::FAILURE);  // the queue ends empty
  EXPECT_TRUE(queue->empty());
  EXPECT_DOUBLE_EQ(tree.rootBlackboard().get<double>("v").value(), 1.5);
}

TEST(EntryUpdated, TicksTheChildOnlyAfterAWrite) {
  TreeFixture f(
      "<Sequence><SkipUnlessUpdated entry=\"{goal}\"><TestAction name=\"a\"/></SkipUnlessUpdated>"
      "<AlwaysSuccess/></Sequence>");
  f.tree.rootBlackboard().set("goal", 1);
  f.tree.tickOnce();
  f.tree.tickOnce();
  EXPECT_EQ(f.action("a").ticks(), 1);
  f.tree.rootBlackboard().set("goal", 2);
  f.tree.tickOnce();
  EXPECT_EQ(f.action("a").ticks(), 2);
}

TEST(WasEntryUpdated, SucceedsOncePerWrite) {
  TreeFixture f("<WasEntryUpdated entry=\"goal\"/>");
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::FAILURE);  // no entry yet
  f.tree.rootBlackboard().set("goal", 1);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::FAILURE);
}

}  // namespace
}  // namespace dmsnav::bt
