// Pre- and post-conditions, modelled on BT.CPP's gtest_skipping.cpp, gtest_preconditions.cpp
// and gtest_postconditions.cpp.

#include <gtest/gtest.h>

#include "support/test_nodes.hpp"

namespace dmsnav::bt {
namespace {

using testing::TreeFixture;

TEST(Skipping, SkipIfReplacesTheTickAndTheSequenceGoesOn) {
  TreeFixture f(
      "<Sequence><Script code=\"A:=1\"/>"
      "<TestAction name=\"a\" _successIf=\"A==2\" _failureIf=\"A!=1\" _skipIf=\"A==1\"/>"
      "<TestAction name=\"b\"/></Sequence>");
  EXPECT_EQ(f.tree.tickWhileRunning(), NodeStatus::SUCCESS);
  EXPECT_EQ(f.action("a").ticks(), 0);
  EXPECT_EQ(f.action("b").ticks(), 1);
}

TEST(Skipping, ASequenceOfSkippedChildrenIsSkipped) {
  TreeFixture f(
      "<Sequence><TestAction name=\"a\" _skipIf=\"A==1\"/><TestAction name=\"b\" "
      "_skipIf=\"A&lt;2\"/><TestAction name=\"c\" _skipIf=\"A>0\"/></Sequence>");
  f.tree.rootBlackboard().set("A", 1);
  EXPECT_EQ(f.tree.tickWhileRunning(), NodeStatus::SKIPPED);
  EXPECT_EQ(f.action("a").ticks() + f.action("b").ticks() + f.action("c").ticks(), 0);
}

TEST(Skipping, ASkippedNodeStaysIdle) {
  TreeFixture f("<Sequence><TestAction name=\"a\" _skipIf=\"true\"/><TestAction/></Sequence>");
  f.tree.tickOnce();
  EXPECT_EQ(f.statusOf("a"), NodeStatus::IDLE);
}

TEST(Skipping, SkipASubtree) {
  TreeFixture f(R"(<root BTCPP_format="4" main_tree_to_execute="main">
      <BehaviorTree ID="main"><Sequence><TestAction name="a"/><Script code=" data:=true "/>
        <SubTree ID="sub" _skipIf="data"/></Sequence></BehaviorTree>
      <BehaviorTree ID="sub"><TestAction name="b"/></BehaviorTree></root>)",
                true);
  EXPECT_EQ(f.tree.tickWhileRunning(), NodeStatus::SUCCESS);
  EXPECT_EQ(f.action("a").ticks(), 1);
  EXPECT_EQ(f.action("b").ticks(), 0);
}

TEST(Skipping, ReactiveSequenceSkipsAGuardedChildEveryTick) {
  TreeFixture f(
      "<ReactiveSequence><Script code=\"value:=10\"/>"
      "<TestAction name=\"a\" _skipIf=\"value &lt; 25\"/><TestAsync name=\"run\"/>"
      "</ReactiveSequence>");
  f.async("run").setRunningTicks(2);
  EXPECT_EQ(f.tree.tickWhileRunning(), NodeStatus::SUCCESS);
  EXPECT_EQ(f.action("a").ticks(), 0);
}

TEST(While, AFalseWhileSkipsAndHaltsARunningNode) {
  TreeFixture f("<Sequence><TestAsync name=\"run\" _while=\"go\"/><TestAction/></Sequence>");
  f.async("run").setRunningTicks(5);
  f.tree.rootBlackboard().set("go", true);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::RUNNING);
  f.tree.rootBlackboard().set("go", false);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(f.async("run").halts(), 1);
}

TEST(Preconditions, FailureIfAndSuccessIfAreCheckedOnlyWhenIdle) {
  TreeFixture f("<TestAsync name=\"run\" _failureIf=\"stop\"/>");
  f.async("run").setRunningTicks(2);
  f.tree.rootBlackboard().set("stop", false);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::RUNNING);
  f.tree.rootBlackboard().set("stop", true);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::RUNNING);  // already running: not re-checked
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(f.tree.tickOnce(), NodeStatus::FAILURE);  // idle again: checked
}

TEST(Postconditions, RunOnSuccessFailureAlwaysAndHalt) {
  TreeFixture f(
      "<Sequence><TestAction name=\"a\" _onSuccess=\"ok:=1\" _onFailure=\"ok:=0\" "
      "_post=\"n:=n+1\"/><TestAsync name=\"run\" _onHalted=\"halted:=true\"/></Sequence>");
  f.async("run").setRunningTicks(5);
  f.tree.rootBlackboard().set("n", 0);
  f.tree.tickOnce();
  EXPECT_DOUBLE_EQ(f.tree.rootBlackboard().get<double>("ok").value(), 1);
  f.tree.haltTree();
  EXPECT_TRUE(f.tree.rootBlackboard().get<bool>("halted").value());
  f.action("a").setResult(NodeStatus::FAILURE);
  f.tree.tickOnce();
  EXPECT_DOUBLE_EQ(f.tree.rootBlackboard().get<double>("ok").value(), 0);
  EXPECT_EQ(f.tree.rootBlackboard().get<int>("n").value(), 2);
}

TEST(Conditions, AScriptErrorPointsAtTheAttribute) {
  BtFactory factory;
  try {
    factory.createTreeFromText(
        "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Main\">\n"
        "<AlwaysSuccess\n  _skipIf=\"a == = 1\"/>\n</BehaviorTree></root>");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "<AlwaysSuccess>._skipIf");
    EXPECT_EQ(e.line(), 4);
    EXPECT_NE(std::string(e.what()).find("column"), std::string::npos);
  }
}

TEST(Conditions, AnUnknownAttributeIsAnError) {
  BtFactory factory;
  EXPECT_THROW(factory.createTreeFromText(testing::mainTree("<AlwaysSuccess _skipif=\"1\"/>")),
               InputError);
  EXPECT_THROW(factory.createTreeFromText(testing::mainTree("<AlwaysSuccess colour=\"red\"/>")),
               InputError);
}

}  // namespace
}  // namespace dmsnav::bt
