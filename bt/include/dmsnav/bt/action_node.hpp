#pragma once
/// Leaf nodes: synchronous actions, stateful (asynchronous) actions, conditions, and the
/// lambda-based simple nodes (BT.CPP 4.x action_node.h / condition_node.h).

#include <functional>

#include "dmsnav/bt/tree_node.hpp"

namespace dmsnav::bt {

/// Base of all actions.
class ActionNodeBase : public TreeNode {
 public:
  using TreeNode::TreeNode;
  NodeType type() const final { return NodeType::ACTION; }
};

/// An action that finishes within its tick: tick() must return SUCCESS or FAILURE (or
/// SKIPPED); RUNNING is a logic error.
class SyncActionNode : public ActionNodeBase {
 public:
  using ActionNodeBase::ActionNodeBase;
  NodeStatus executeTick() override;
  void halt() final { resetStatus(); }
};

/// An asynchronous action split into onStart (first tick), onRunning (later ticks while
/// RUNNING) and onHalted (when halted while RUNNING). None may return IDLE.
class StatefulActionNode : public ActionNodeBase {
 public:
  using ActionNodeBase::ActionNodeBase;
  virtual NodeStatus onStart() = 0;
  virtual NodeStatus onRunning() = 0;
  virtual void onHalted() = 0;
  void halt() final;
  /// True once halt() was called, until the next onStart.
  bool isHaltRequested() const { return halt_requested_; }

 protected:
  NodeStatus tick() final;

 private:
  bool halt_requested_{false};
};

/// A condition: a leaf that answers SUCCESS or FAILURE, never RUNNING.
class ConditionNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
  NodeType type() const final { return NodeType::CONDITION; }
  void halt() final { resetStatus(); }
};

/// Tick function of a simple node; it gets the node to read ports.
using SimpleTickFunction = std::function<NodeStatus(TreeNode&)>;

/// A SyncActionNode whose tick is a function (BT.CPP's SimpleActionNode).
class SimpleActionNode : public SyncActionNode {
 public:
  SimpleActionNode(std::string name, SimpleTickFunction tick_function, NodeConfig config);

 protected:
  NodeStatus tick() override;

 private:
  SimpleTickFunction tick_function_;
};

/// A ConditionNode whose tick is a function (BT.CPP's SimpleConditionNode).
class SimpleConditionNode : public ConditionNode {
 public:
  SimpleConditionNode(std::string name, SimpleTickFunction tick_function, NodeConfig config);

 protected:
  NodeStatus tick() override;

 private:
  SimpleTickFunction tick_function_;
};

}  // namespace dmsnav::bt
