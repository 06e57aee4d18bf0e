#pragma once
/// Tree: an instantiated behavior tree that owns its nodes and blackboards.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "dmsnav/bt/blackboard.hpp"
#include "dmsnav/bt/clock.hpp"
#include "dmsnav/bt/tree_node.hpp"

namespace dmsnav::bt {

/// One instantiated subtree (the main tree is the first).
struct SubtreeInfo {
  std::string tree_id{};
  /// Path prefix of its nodes ("" for the main tree).
  std::string instance_name{};
  Blackboard* blackboard{nullptr};
};

class Tree {
 public:
  Tree();
  ~Tree();
  Tree(Tree&&) noexcept;
  Tree& operator=(Tree&&) noexcept;
  Tree(const Tree&) = delete;
  Tree& operator=(const Tree&) = delete;

  /// Ticks the root once; while it is RUNNING and a node called emitWakeUpSignal(), ticks it
  /// again (at most 1000 extra ticks, so an endless retry cannot hang the caller). A completed
  /// root is reset to IDLE afterwards (BT.CPP 4.x tickOnce).
  NodeStatus tickOnce();
  /// Ticks the root exactly once.
  NodeStatus tickExactlyOnce();
  /// Ticks until the root is no longer RUNNING, calling `sleep` between ticks. Without a
  /// `sleep`, a tree on its own manual clock advances it by 10 ms (BT.CPP's default
  /// sleep_time) and a tree on an external clock ticks again at once. No real time passes.
  NodeStatus tickWhileRunning(const std::function<void()>& sleep = {});
  /// Halts every RUNNING node from the root down and resets all.
  void haltTree();

  TreeNode* rootNode() const;
  Blackboard& rootBlackboard();
  const Blackboard& rootBlackboard() const;
  /// Calls `visitor` for every node, depth-first in creation order (= uid order).
  void applyVisitor(const std::function<void(const TreeNode&)>& visitor) const;
  void applyVisitor(const std::function<void(TreeNode&)>& visitor);
  const std::vector<SubtreeInfo>& subtrees() const { return subtrees_; }
  size_t nodeCount() const { return nodes_.size(); }
  /// The node with this uid, or null.
  TreeNode* nodeByUid(uint16_t uid) const;

  /// Current tick-clock time.
  Time now() const;
  /// The tree's own clock, or null when it reads an external clock (BtFactory::setClock).
  ManualClock* manualClock() { return manual_clock_.get(); }
  /// Subscribes to every status change of every node; returns an id for removeObserver.
  int addObserver(StatusObserver observer);
  void removeObserver(int id);
  /// The shared state nodes and loggers hold (loggers keep a weak_ptr).
  const std::shared_ptr<TreeContext>& context() const { return context_; }

 private:
  friend class TreeBuilder;

  std::unique_ptr<ManualClock> manual_clock_;
  std::shared_ptr<TreeContext> context_;
  std::vector<std::unique_ptr<Blackboard>> blackboards_;
  std::vector<std::unique_ptr<TreeNode>> nodes_;
  std::vector<SubtreeInfo> subtrees_;
};

}  // namespace dmsnav::bt
