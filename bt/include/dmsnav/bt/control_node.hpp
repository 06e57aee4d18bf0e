#pragma once
/// ControlNode and DecoratorNode: nodes with children. Halting follows BT.CPP 4.x: only
/// RUNNING children are halted, and every child is reset to IDLE.

#include <cstddef>
#include <vector>

#include "dmsnav/bt/tree_node.hpp"

namespace dmsnav::bt {

class ControlNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
  NodeType type() const final { return NodeType::CONTROL; }

  /// Children are owned by the Tree; a node only lends them.
  void addChild(TreeNode* child);
  size_t childrenCount() const { return children_.size(); }
  const std::vector<TreeNode*>& children() const { return children_; }
  TreeNode* child(size_t index) const { return children_.at(index); }

  /// Halts RUNNING children, resets all, then resets itself.
  void halt() override;
  /// Halts child i if RUNNING, then resets it.
  void haltChild(size_t index);
  /// haltChild for every child from `first` on.
  void haltChildren(size_t first = 0);
  /// haltChild for every child.
  void resetChildren() { haltChildren(0); }

 private:
  std::vector<TreeNode*> children_;
};

class DecoratorNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
  NodeType type() const override { return NodeType::DECORATOR; }

  void setChild(TreeNode* child);
  TreeNode* child() const { return child_; }

  /// Like TreeNode::executeTick, then resets a child that completed (BT.CPP 4.x).
  NodeStatus executeTick() override;
  /// Halts the child if RUNNING, resets it, then resets itself.
  void halt() override;
  /// Halts the child if RUNNING and resets it.
  void haltChild() { resetChild(); }
  void resetChild();

 private:
  TreeNode* child_{nullptr};
};

/// A DecoratorNode whose tick is a function of the child's status (BT.CPP's
/// SimpleDecoratorNode): the child is ticked first.
class SimpleDecoratorNode : public DecoratorNode {
 public:
  using DecoratorFunction = std::function<NodeStatus(NodeStatus, TreeNode&)>;
  SimpleDecoratorNode(std::string name, DecoratorFunction function, NodeConfig config);

 protected:
  NodeStatus tick() override;

 private:
  DecoratorFunction function_;
};

}  // namespace dmsnav::bt
