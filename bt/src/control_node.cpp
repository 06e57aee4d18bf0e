#include "dmsnav/bt/control_node.hpp"

#include <stdexcept>

namespace dmsnav::bt {

void ControlNode::addChild(TreeNode* child) {
  DMSNAV_ASSERT(child != nullptr);
  children_.push_back(child);
}

void ControlNode::halt() {
  resetChildren();
  resetStatus();
}

void ControlNode::haltChild(size_t index) {
  TreeNode* c = children_.at(index);
  if (c->status() == NodeStatus::RUNNING) c->haltNode();
  c->resetStatus();
}

void ControlNode::haltChildren(size_t first) {
  for (size_t i = first; i < children_.size(); ++i) haltChild(i);
}

void DecoratorNode::setChild(TreeNode* child) {
  DMSNAV_ASSERT(child != nullptr);
  if (child_ != nullptr) throw std::logic_error("a decorator has exactly one child");
  child_ = child;
}

NodeStatus DecoratorNode::executeTick() {
  const NodeStatus status = TreeNode::executeTick();
  if (child_ != nullptr && isStatusCompleted(child_->status())) child_->resetStatus();
  return status;
}

void DecoratorNode::halt() {
  resetChild();
  resetStatus();
}

void DecoratorNode::resetChild() {
  if (child_ == nullptr) return;
  if (child_->status() == NodeStatus::RUNNING) child_->haltNode();
  child_->resetStatus();
}

SimpleDecoratorNode::SimpleDecoratorNode(std::string name, DecoratorFunction function,
                                         NodeConfig config)
    : DecoratorNode(std::move(name), std::move(config)), function_(std::move(function)) {}

NodeStatus SimpleDecoratorNode::tick() { return function_(child()->executeTick(), *this); }

}  // namespace dmsnav::bt
