// Behavior-tree engine costs: one tick of a 100-node tree, and loading Nav2's default tree.
//   build/<dir>/bench/bt_bench

#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "dmsnav/bt/factory.hpp"

namespace {

using dmsnav::bt::BtFactory;
using dmsnav::bt::NodeStatus;
using dmsnav::bt::TreeNode;

/// ReactiveSequence over 9 Sequences of 10 leaves: 1 + 9 + 90 = 100 nodes. Every leaf is a
/// condition that reads a double from the blackboard, as Nav2's conditions do.
std::string hundredNodeTree() {
  std::string xml = "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\"><ReactiveSequence>";
  for (int s = 0; s < 9; ++s) {
    xml += "<Sequence>";
    for (int leaf = 0; leaf < 10; ++leaf) xml += "<Above value=\"{battery}\" threshold=\"0.2\"/>";
    xml += "</Sequence>";
  }
  return xml + "</ReactiveSequence></BehaviorTree></root>";
}

void registerAbove(BtFactory& factory) {
  factory.registerSimpleCondition(
      "Above",
      [](TreeNode& node) {
        const double v = node.getInput<double>("value").value();
        const double t = node.getInput<double>("threshold").value();
        return v > t ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
      },
      {dmsnav::bt::InputPort<double>("value"), dmsnav::bt::InputPort<double>("threshold")});
}

void BM_TickHundredNodeTree(benchmark::State& state) {
  BtFactory factory;
  registerAbove(factory);
  dmsnav::bt::Tree tree = factory.createTreeFromText(hundredNodeTree());
  tree.rootBlackboard().set("battery", 0.9);
  if (tree.nodeCount() != 100) state.SkipWithError("the tree does not have 100 nodes");
  for (auto _ : state) benchmark::DoNotOptimize(tree.tickOnce());
  state.counters["nodes"] = static_cast<double>(tree.nodeCount());
}
BENCHMARK(BM_TickHundredNodeTree);

std::filesystem::path nav2DefaultTree() {
  return std::filesystem::path(DMSNAV_SOURCE_DIR) /
         "../shared/external/nav2/jazzy/behavior_trees/"
         "navigate_to_pose_w_replanning_and_recovery.xml";
}

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Stand-ins for Nav2's controls and decorators (tick children in order / pass through).
class StandInControl : public dmsnav::bt::ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  NodeStatus tick() override {
    for (TreeNode* child : children()) {
      const NodeStatus s = child->executeTick();
      if (s != NodeStatus::SUCCESS) return s;
    }
    return NodeStatus::SUCCESS;
  }
};

class StandInDecorator : public dmsnav::bt::DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  NodeStatus tick() override { return child()->executeTick(); }
};

/// Every Nav2 node of the catalogue with its ports and a trivial implementation, so the tree
/// instantiates fully.
void registerNav2StandIns(BtFactory& factory) {
  BtFactory catalogue;
  dmsnav::bt::registerNav2NodeModels(catalogue);
  for (const auto& [id, manifest] : catalogue.manifests()) {
    if (catalogue.isBuiltin(id)) continue;
    using dmsnav::bt::NodeConfig;
    using dmsnav::bt::NodeType;
    if (manifest.type == NodeType::CONTROL) {
      factory.registerBuilder(manifest, [](const std::string& name, const NodeConfig& config) {
        return std::make_unique<StandInControl>(name, config);
      });
    } else if (manifest.type == NodeType::DECORATOR) {
      factory.registerBuilder(manifest, [](const std::string& name, const NodeConfig& config) {
        return std::make_unique<StandInDecorator>(name, config);
      });
    } else {
      factory.registerSimpleAction(
          id, [](TreeNode&) { return NodeStatus::SUCCESS; }, manifest.ports);
    }
  }
}

void BM_ValidateNav2DefaultTree(benchmark::State& state) {
  const auto path = nav2DefaultTree();
  if (!std::filesystem::exists(path)) {
    state.SkipWithError("../shared/external is absent");
    return;
  }
  BtFactory factory;
  dmsnav::bt::registerNav2NodeModels(factory);
  for (auto _ : state) factory.validateFile(path);
}
BENCHMARK(BM_ValidateNav2DefaultTree)->Unit(benchmark::kMicrosecond);

void BM_CreateNav2DefaultTree(benchmark::State& state) {
  const auto path = nav2DefaultTree();
  if (!std::filesystem::exists(path)) {
    state.SkipWithError("../shared/external is absent");
    return;
  }
  const std::string xml = readFile(path);
  BtFactory factory;
  registerNav2StandIns(factory);
  for (auto _ : state) {
    dmsnav::bt::Tree tree = factory.createTreeFromText(xml);  // parse, check, instantiate
    benchmark::DoNotOptimize(tree.rootNode());
  }
}
BENCHMARK(BM_CreateNav2DefaultTree)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
