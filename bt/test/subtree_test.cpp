// SubTree blackboards and remapping, modelled on BT.CPP's gtest_subtree.cpp.

#include <gtest/gtest.h>

#include "support/test_nodes.hpp"

namespace dmsnav::bt {
namespace {

Tree load(BtFactory& factory, const std::string& xml) {
  factory.registerBehaviorTreeFromText(xml);
  return factory.createTree("Main");
}

TEST(SubTree, RemapsPortsToTheParentAndKeepsOtherKeysPrivate) {
  BtFactory factory;
  Tree tree = load(factory, R"(<root BTCPP_format="4">
    <BehaviorTree ID="Main"><SubTree ID="Inner" target="{goal}" speed="0.5"/></BehaviorTree>
    <BehaviorTree ID="Inner"><Script code="target := target * 2; scratch := speed"/></BehaviorTree>
  </root>)");
  tree.rootBlackboard().set("goal", 21.0);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_DOUBLE_EQ(tree.rootBlackboard().get<double>("goal").value(), 42.0);
  EXPECT_FALSE(tree.rootBlackboard().get<double>("scratch"));
  Blackboard* inner = tree.subtrees().at(1).blackboard;
  EXPECT_DOUBLE_EQ(inner->get<double>("scratch").value(), 0.5);
}

TEST(SubTree, EqualsSignRemapsToTheSameName) {
  BtFactory factory;
  Tree tree = load(factory, R"(<root BTCPP_format="4">
    <BehaviorTree ID="Main"><SubTree ID="Inner" goal="{=}"/></BehaviorTree>
    <BehaviorTree ID="Inner"><Script code="goal := 'set'"/></BehaviorTree></root>)");
  tree.tickOnce();
  EXPECT_EQ(tree.rootBlackboard().get<std::string>("goal").value(), "set");
}

TEST(SubTree, AutoremapSharesAllButUnderscoreKeys) {
  BtFactory factory;
  Tree tree = load(factory, R"(<root BTCPP_format="4">
    <BehaviorTree ID="Main"><SubTree ID="Inner" _autoremap="true"/></BehaviorTree>
    <BehaviorTree ID="Inner"><Script code="shared := 1; _mine := 2"/></BehaviorTree></root>)");
  tree.tickOnce();
  EXPECT_EQ(tree.rootBlackboard().get<int>("shared").value(), 1);
  EXPECT_FALSE(tree.rootBlackboard().get<int>("_mine"));
}

TEST(SubTree, V3SharedBlackboardBecomesAutoremapWithAWarning) {
  BtFactory factory;
  Tree tree = load(factory, R"(<root>
    <BehaviorTree ID="Main"><SubTreePlus ID="Inner" __shared_blackboard="true"/></BehaviorTree>
    <BehaviorTree ID="Inner"><SetBlackboard output_key="result" value="done"/></BehaviorTree>
  </root>)");
  tree.tickOnce();
  EXPECT_EQ(tree.rootBlackboard().get<std::string>("result").value(), "done");
  bool warned = false;
  for (const auto& w : factory.warnings())
    warned |= w.find("__shared_blackboard") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(SubTree, PathsNameTheSubtreeInstance) {
  BtFactory factory;
  Tree tree = load(factory, R"(<root BTCPP_format="4">
    <BehaviorTree ID="Main"><Sequence><SubTree ID="Inner" name="first"/><SubTree ID="Inner"/></Sequence></BehaviorTree>
    <BehaviorTree ID="Inner"><AlwaysSuccess name="leaf"/></BehaviorTree></root>)");
  std::vector<std::string> paths;
  tree.applyVisitor([&](const TreeNode& n) { paths.push_back(n.fullPath()); });
  EXPECT_EQ(paths, (std::vector<std::string>{"Sequence::1", "first", "first/leaf", "Inner::4",
                                             "Inner::4/leaf"}));
}

TEST(SubTree, ModelDefaultsFillPortsAndMandatoryPortsAreChecked) {
  const std::string trees = R"(
    <BehaviorTree ID="Main"><SubTree ID="Inner" %s/></BehaviorTree>
    <BehaviorTree ID="Inner"><Script code="out := speed"/></BehaviorTree>
    <TreeNodesModel><SubTree ID="Inner">
      <input_port name="speed" default="0.3"/><output_port name="out"/>
    </SubTree></TreeNodesModel>)";
  auto xml = [&](const std::string& attrs) {
    std::string body = trees;
    body.replace(body.find("%s"), 2, attrs);
    return "<root BTCPP_format=\"4\">" + body + "</root>";
  };
  {
    BtFactory factory;
    Tree tree = load(factory, xml("out=\"{result}\""));
    tree.tickOnce();
    EXPECT_DOUBLE_EQ(tree.rootBlackboard().get<double>("result").value(), 0.3);
  }
  BtFactory factory;
  EXPECT_THROW(load(factory, xml("")), InputError);  // `out` has no default
}

TEST(SubTree, RegisteredTreesCanBeReplaced) {
  BtFactory factory;
  factory.registerBehaviorTreeFromText(testing::mainTree("<AlwaysSuccess/>"));
  EXPECT_EQ(factory.createTree("Main").tickOnce(), NodeStatus::SUCCESS);
  factory.registerBehaviorTreeFromText(testing::mainTree("<AlwaysFailure/>"));
  EXPECT_EQ(factory.createTree("Main").tickOnce(), NodeStatus::FAILURE);
}

TEST(Include, ACycleIsAnErrorNamingTheChain) {
  BtFactory factory;
  try {
    factory.registerBehaviorTreeFromFile(std::string(DMSNAV_TEST_DATA_DIR) +
                                         "/include_cycle/a.xml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.expected(), "no include cycle");
    EXPECT_NE(e.found().find("a.xml -> b.xml -> a.xml"), std::string::npos) << e.found();
    EXPECT_EQ(e.line(), 2);
  }
}

TEST(Include, ADiamondIsLoadedOnce) {
  BtFactory factory;
  factory.registerBehaviorTreeFromFile(std::string(DMSNAV_TEST_DATA_DIR) + "/diamond/top.xml");
  EXPECT_EQ(factory.createTree("Top").tickOnce(), NodeStatus::SUCCESS);
}

TEST(Include, AMissingFileNamesTheIncludingLine) {
  BtFactory factory;
  try {
    factory.registerBehaviorTreeFromText(
        "<root BTCPP_format=\"4\">\n<include path=\"/nonexistent/x.xml\"/></root>");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.field(), "include.path");
  }
}

}  // namespace
}  // namespace dmsnav::bt
