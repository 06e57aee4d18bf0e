#include "replay_trees.hpp"

#include <utility>

#include "dmsnav/bt/control_node.hpp"

namespace dmsnav::eval {

BehaviorTreesOffer::BehaviorTreesOffer(Bus& bus, std::vector<NamedTree> trees) : bus_(bus) {
  bus_.advertiseService<BehaviorTreesRequest, BehaviorTreesResponse>(
      kBehaviorTreesService, [trees = std::move(trees)](const BehaviorTreesRequest&) {
        return BehaviorTreesResponse{trees};
      });
}

BehaviorTreesOffer::~BehaviorTreesOffer() { bus_.removeService(kBehaviorTreesService); }

std::vector<NamedTree> offeredTrees(Bus& bus) {
  const auto response =
      bus.call<BehaviorTreesRequest, BehaviorTreesResponse>(kBehaviorTreesService, {});
  return response ? response->trees : std::vector<NamedTree>{};
}

TreeTransitionRecorder::TreeTransitionRecorder(std::string name, bt::Tree& tree,
                                               std::size_t max_transitions)
    : bt::StatusChangeLogger(tree), max_transitions_(max_transitions) {
  catalogue_.name = std::move(name);
  nodes_.resize(tree.nodeCount());
  catalogue_.nodes.resize(tree.nodeCount());
  std::as_const(tree).applyVisitor([this](const bt::TreeNode& node) {
    const std::size_t index = node.uid() - 1U;
    nodes_.at(index).node = &node;
    nodes_[index].actual = nodes_[index].shown = node.status();
    ReplayTreeNode& entry = catalogue_.nodes.at(index);
    entry.uid = node.uid();
    entry.name = node.name();
    entry.id = node.registrationName();
    entry.path = node.fullPath();
    auto adopt = [&](const bt::TreeNode* child) {
      if (child != nullptr) catalogue_.nodes.at(child->uid() - 1U).parent = node.uid();
    };
    if (const auto* control = dynamic_cast<const bt::ControlNode*>(&node)) {
      for (const bt::TreeNode* child : control->children()) adopt(child);
    } else if (const auto* decorator = dynamic_cast<const bt::DecoratorNode*>(&node)) {
      adopt(decorator->child());
    }
  });
}

void TreeTransitionRecorder::callback(Time time, const bt::TreeNode& node,
                                      bt::NodeStatus /*previous*/, bt::NodeStatus status) {
  if (pending_ && time != *pending_) fold();
  pending_ = time;
  ++catalogue_.raw_transitions;
  NodeState& state = nodes_.at(node.uid() - 1U);
  state.actual = status;
  if (status != bt::NodeStatus::IDLE && status != bt::NodeStatus::RUNNING) state.completed = status;
}

void TreeTransitionRecorder::fold() {
  if (!pending_) return;
  for (NodeState& state : nodes_) {
    // RUNNING or a result the node still holds; else a result it reached and lost to a reset in
    // this same instant; else IDLE (halted, or not ticked).
    const bt::NodeStatus folded = state.actual != bt::NodeStatus::IDLE
                                      ? state.actual
                                      : state.completed.value_or(bt::NodeStatus::IDLE);
    state.completed.reset();
    if (folded == state.shown) continue;
    if (transitions_.size() >= max_transitions_) {
      ++catalogue_.dropped_transitions;
    } else {
      transitions_.push_back({pending_->seconds(), catalogue_.name, state.node->fullPath(),
                              std::string(toString(state.shown)), std::string(toString(folded)),
                              state.node->uid(), state.node->name()});
    }
    state.shown = folded;
  }
  pending_.reset();
}

void TreeTransitionRecorder::finish() { fold(); }

}  // namespace dmsnav::eval
