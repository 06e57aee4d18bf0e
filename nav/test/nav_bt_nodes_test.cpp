#include "dmsnav/nav/nav_bt_nodes.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "dmsnav/nav/bt_navigator.hpp"

namespace dmsnav::nav {
namespace {

using bt::NodeStatus;

/// A scripted leaf: returns the statuses in `script`, then repeats the last.
struct Scripted {
  std::vector<NodeStatus> script;
  std::size_t next{0};
  int ticks{0};
  NodeStatus tick() {
    ++ticks;
    const NodeStatus s = script[std::min(next, script.size() - 1)];
    ++next;
    return s;
  }
};

/// A stateful leaf driven by a Scripted (it may answer RUNNING).
class ScriptedNode : public bt::StatefulActionNode {
 public:
  ScriptedNode(const std::string& name, const bt::NodeConfig& config, Scripted* script)
      : StatefulActionNode(name, config), script_(script) {}
  static bt::PortsList providedPorts() { return {}; }
  NodeStatus onStart() override { return script_->tick(); }
  NodeStatus onRunning() override { return script_->tick(); }
  void onHalted() override {}

 private:
  Scripted* script_;
};

struct Harness {
  bt::BtFactory factory;
  std::map<std::string, Scripted> leaves;
  Harness() {
    registerNavNodes(factory);
    for (const char* id : {"A", "B", "C", "D"}) {
      factory.registerNodeType<ScriptedNode>(id, &leaves[id]);
    }
    factory.registerSimpleAction("Sync", [this](bt::TreeNode&) { return leaves["Sync"].tick(); });
  }
  bt::Tree tree(const std::string& body) {
    return factory.createTreeFromText("<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\">" + body +
                                      "</BehaviorTree></root>");
  }
};

TEST(RecoveryNode, RetriesTheActionAfterEachRecovery) {
  Harness h;
  h.leaves["A"].script = {NodeStatus::FAILURE, NodeStatus::FAILURE, NodeStatus::SUCCESS};
  h.leaves["B"].script = {NodeStatus::SUCCESS};
  auto tree = h.tree("<RecoveryNode number_of_retries=\"2\"><A/><B/></RecoveryNode>");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(h.leaves["A"].ticks, 3);
  EXPECT_EQ(h.leaves["B"].ticks, 2);
}

TEST(RecoveryNode, FailsWhenRetriesRunOut) {
  Harness h;
  h.leaves["A"].script = {NodeStatus::FAILURE};
  h.leaves["B"].script = {NodeStatus::SUCCESS};
  auto tree = h.tree("<RecoveryNode number_of_retries=\"1\"><A/><B/></RecoveryNode>");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(h.leaves["A"].ticks, 2);
  EXPECT_EQ(h.leaves["B"].ticks, 1);
}

TEST(PipelineSequence, ReticksEarlierChildrenWhileALaterOneRuns) {
  Harness h;
  h.leaves["Sync"].script = {NodeStatus::SUCCESS};
  h.leaves["B"].script = {NodeStatus::RUNNING, NodeStatus::RUNNING, NodeStatus::SUCCESS};
  auto tree = h.tree("<PipelineSequence><Sync/><B/></PipelineSequence>");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(h.leaves["Sync"].ticks, 3);
  EXPECT_EQ(h.leaves["B"].ticks, 3);
}

TEST(RoundRobin, MovesToTheNextChildAfterEachActivation) {
  Harness h;
  h.leaves["A"].script = {NodeStatus::SUCCESS};
  h.leaves["B"].script = {NodeStatus::FAILURE, NodeStatus::SUCCESS};
  h.leaves["C"].script = {NodeStatus::SUCCESS};
  auto tree = h.tree("<RoundRobin><A/><B/><C/></RoundRobin>");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);  // A
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);  // B fails, C succeeds
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);  // A again
  EXPECT_EQ(h.leaves["A"].ticks, 2);
  EXPECT_EQ(h.leaves["B"].ticks, 1);
  EXPECT_EQ(h.leaves["C"].ticks, 1);
}

TEST(RateController, TicksItsChildAtTheRate) {
  Harness h;
  h.leaves["Sync"].script = {NodeStatus::SUCCESS};
  h.leaves["B"].script = {NodeStatus::RUNNING};
  auto tree = h.tree(
      "<PipelineSequence><RateController hz=\"1.0\"><Sync/></RateController><B/>"
      "</PipelineSequence>");
  ASSERT_NE(tree.manualClock(), nullptr);
  for (int i = 0; i < 250; ++i) {
    tree.tickOnce();
    tree.manualClock()->advance(Duration::fromMilliseconds(10));
  }
  EXPECT_EQ(h.leaves["Sync"].ticks, 3);  // t = 0, 1 and 2 s
  EXPECT_EQ(h.leaves["B"].ticks, 250);
}

TEST(NavBtNodes, Nav2HumbleTreesValidateAgainstTheRealPortLists) {
  const auto dir = std::filesystem::path(DMSNAV_SHARED_DIR) / "external/nav2/humble/behavior_trees";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "no " << dir;
  bt::BtFactory factory;
  registerNavNodes(factory);
  for (const char* file :
       {"navigate_to_pose_w_replanning_and_recovery.xml", "navigate_w_replanning_distance.xml",
        "navigate_w_replanning_speed.xml", "navigate_w_replanning_time.xml",
        "navigate_w_replanning_only_if_path_becomes_invalid.xml",
        "navigate_w_replanning_only_if_goal_is_updated.xml"}) {
    EXPECT_NO_THROW(factory.validateFile(dir / file)) << file;
  }
}

TEST(NavBtNodes, ProjectDefaultTreeFileEqualsEmbeddedText) {
  const auto file = std::filesystem::path(DMSNAV_SOURCE_DIR) / "trees/navigate_to_pose.xml";
  std::ifstream in(file);
  ASSERT_TRUE(in) << file;
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), std::string(kDefaultNavigateToPoseTree));
  bt::BtFactory factory;
  registerNavNodes(factory);
  EXPECT_NO_THROW(factory.validateText(kDefaultNavigateToPoseTree));
}

TEST(NavBtNodes, PoseStampedPortConversion) {
  const auto p = bt::convertFromString<msg::PoseStamped>("1.5;2;0.5");
  EXPECT_DOUBLE_EQ(p.pose.position.x, 1.5);
  EXPECT_NEAR(yawFromQuaternion(p.pose.orientation), 0.5, 1e-12);
  EXPECT_THROW(bt::convertFromString<msg::PoseStamped>("1;2"), bt::ConversionError);
}

TEST(NavBtNodes, BuildingAStackNodeWithoutAStackFails) {
  bt::BtFactory factory;
  registerNavNodes(factory);
  EXPECT_ANY_THROW(factory.createTreeFromText(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\"><Spin spin_dist=\"1.0\"/></BehaviorTree>"
      "</root>"));
}

}  // namespace
}  // namespace dmsnav::nav
