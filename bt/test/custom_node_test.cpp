#include <gtest/gtest.h>

#include "dmsnav/bt/factory.hpp"
#include "support/test_nodes.hpp"

namespace dmsnav::bt {
namespace {

using testing::mainTree;

/// A node with typed ports, as another layer would write it.
class MoveBy : public SyncActionNode {
 public:
  MoveBy(const std::string& name, const NodeConfig& config) : SyncActionNode(name, config) {}
  static PortsList providedPorts() {
    return {InputPort<double>("distance", 0.25, "metres"), InputPort<Pose2D>("start"),
            OutputPort<Pose2D>("end")};
  }

 protected:
  NodeStatus tick() override {
    auto distance = getInput<double>("distance");
    auto start = getInput<Pose2D>("start");
    if (!distance || !start) return NodeStatus::FAILURE;
    Pose2D end = *start;
    end.x += *distance;
    return setOutput("end", end) ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
  }
};

TEST(CustomNode, ReadsLiteralsBlackboardAndDefaults) {
  BtFactory factory;
  factory.registerNodeType<MoveBy>("MoveBy");
  Tree tree = factory.createTreeFromText(mainTree(R"(
    <Sequence>
      <MoveBy start="1;2;0" end="{a}"/>
      <MoveBy start="{a}" distance="1.5" end="{b}"/>
    </Sequence>)"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard().get<Pose2D>("a").value(), (Pose2D{1.25, 2, 0}));
  EXPECT_EQ(tree.rootBlackboard().get<Pose2D>("b").value(), (Pose2D{2.75, 2, 0}));
}

TEST(CustomNode, SimpleActionLambdaSeesItsPorts) {
  BtFactory factory;
  int seen = 0;
  factory.registerSimpleAction("Count",
                               [&seen](TreeNode& node) {
                                 seen += node.getInput<int>("by").value();
                                 return NodeStatus::SUCCESS;
                               },
                               {InputPort<int>("by")});
  Tree tree = factory.createTreeFromText(mainTree(R"(<Count by="3"/>)"));
  tree.tickOnce();
  tree.tickOnce();
  EXPECT_EQ(seen, 6);
}

class Thrower : public SyncActionNode {
 public:
  Thrower(const std::string& name, const NodeConfig& config) : SyncActionNode(name, config) {}
  static PortsList providedPorts() { return {}; }

 protected:
  NodeStatus tick() override { throw std::runtime_error("sensor offline"); }
};

TEST(CustomNode, AnExceptionIsReportedWithTheFullPath) {
  BtFactory factory;
  factory.registerNodeType<Thrower>("Thrower");
  factory.registerBehaviorTreeFromText(R"(
    <root BTCPP_format="4">
      <BehaviorTree ID="Main"><Sequence name="top"><SubTree ID="Inner" name="inner"/></Sequence></BehaviorTree>
      <BehaviorTree ID="Inner"><Sequence name="seq"><Thrower name="boom"/></Sequence></BehaviorTree>
    </root>)");
  Tree tree = factory.createTree("Main");
  try {
    tree.tickOnce();
    FAIL() << "expected NodeExecutionError";
  } catch (const NodeExecutionError& e) {
    // BT.CPP 4.x paths name the subtree instances, then the node.
    EXPECT_EQ(e.nodePath(), "inner/boom");
    EXPECT_NE(std::string(e.what()).find("sensor offline"), std::string::npos);
  }
}

TEST(CustomNode, ModelWithoutImplementationValidatesButDoesNotInstantiate) {
  BtFactory factory;
  factory.registerNodeModel({NodeType::ACTION, "Spin", {InputPort<double>("spin_dist")}, {}});
  const std::string xml = mainTree(R"(<Spin spin_dist="1.57"/>)");
  EXPECT_NO_THROW(factory.validateText(xml));
  EXPECT_THROW(factory.createTreeFromText(xml), InputError);
  EXPECT_THROW(factory.validateText(mainTree(R"(<Spin spin_dist="fast"/>)")), InputError);
}

TEST(CustomNode, ImplementationReplacesAModelButNotAnotherImplementation) {
  BtFactory factory;
  factory.registerNodeModel({NodeType::ACTION, "Thrower", {}, {}});
  EXPECT_NO_THROW(factory.registerNodeType<Thrower>("Thrower"));
  EXPECT_TRUE(factory.hasImplementation("Thrower"));
  EXPECT_THROW(factory.registerNodeType<Thrower>("Thrower"), std::logic_error);
}

enum class DockState { UNDOCKED = 0, DOCKED = 1 };

TEST(CustomNode, EnumPortsAcceptScriptingEnumNames) {
  BtFactory factory;
  factory.registerScriptingEnum("DOCKED", 1);
  DockState seen = DockState::UNDOCKED;
  factory.registerSimpleAction("Dock",
                               [&seen](TreeNode& node) {
                                 seen = node.getInput<DockState>("state").value();
                                 return NodeStatus::SUCCESS;
                               },
                               {InputPort<DockState>("state")});
  factory.createTreeFromText(mainTree(R"(<Dock state="DOCKED"/>)")).tickOnce();
  EXPECT_EQ(seen, DockState::DOCKED);
  EXPECT_THROW(factory.createTreeFromText(mainTree(R"(<Dock state="FLOATING"/>)")), InputError);
}

TEST(CustomNode, AtKeyInABraceReferenceMeansTheRootBlackboard) {
  BtFactory factory;
  factory.registerSimpleAction("Publish",
                               [](TreeNode& node) {
                                 return node.setOutput("out", node.getInput<int>("in").value() + 1)
                                            ? NodeStatus::SUCCESS
                                            : NodeStatus::FAILURE;
                               },
                               {InputPort<int>("in"), OutputPort<int>("out")});
  factory.registerBehaviorTreeFromText(R"(<root BTCPP_format="4">
    <BehaviorTree ID="Main"><SubTree ID="Inner"/></BehaviorTree>
    <BehaviorTree ID="Inner"><Publish in="{@counter}" out="{@counter}"/></BehaviorTree></root>)");
  Tree tree = factory.createTree("Main");
  tree.rootBlackboard().set("counter", 41);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard().get<int>("counter").value(), 42);
}

class NeedsPort : public SyncActionNode {
 public:
  NeedsPort(const std::string& name, const NodeConfig& config) : SyncActionNode(name, config) {}
  static PortsList providedPorts() { return {InputPort<double>("speed")}; }

 protected:
  NodeStatus tick() override {
    return getInput<double>("speed") ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
  }
};

TEST(CustomNode, AMissingInputIsAnErrorTextNotAnException) {
  BtFactory factory;
  factory.registerNodeType<NeedsPort>("NeedsPort");
  Tree tree = factory.createTreeFromText(mainTree(R"(<NeedsPort speed="{unset}"/>)"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  tree.rootBlackboard().set("unset", 0.3);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
}

}  // namespace
}  // namespace dmsnav::bt
