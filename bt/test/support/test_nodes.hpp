#pragma once
// Test doubles modelled on BT.CPP's tests (test_helper.hpp, action_test_node.h): nodes whose
// result the test sets, and that count ticks and halts.

#include <string>

#include "dmsnav/bt/factory.hpp"

namespace dmsnav::bt::testing {

/// A synchronous node returning `result`, counting ticks (BT.CPP's SyncActionTest).
class ScriptedAction : public SyncActionNode {
 public:
  ScriptedAction(const std::string& name, const NodeConfig& config)
      : SyncActionNode(name, config) {}
  static PortsList providedPorts() { return {}; }
  void setResult(NodeStatus status) { result_ = status; }
  int ticks() const { return ticks_; }

 protected:
  NodeStatus tick() override {
    ++ticks_;
    return result_;
  }

 private:
  NodeStatus result_{NodeStatus::SUCCESS};
  int ticks_{0};
};

/// A condition returning `result` (BT.CPP's ConditionTestNode).
class ScriptedCondition : public ConditionNode {
 public:
  ScriptedCondition(const std::string& name, const NodeConfig& config)
      : ConditionNode(name, config) {}
  static PortsList providedPorts() { return {}; }
  void setResult(NodeStatus status) { result_ = status; }
  int ticks() const { return ticks_; }

 protected:
  NodeStatus tick() override {
    ++ticks_;
    return result_;
  }

 private:
  NodeStatus result_{NodeStatus::SUCCESS};
  int ticks_{0};
};

/// An asynchronous action: RUNNING on its first `running_ticks` ticks, then `result`
/// (BT.CPP's AsyncActionTest with ticks instead of time).
class ScriptedAsyncAction : public StatefulActionNode {
 public:
  ScriptedAsyncAction(const std::string& name, const NodeConfig& config)
      : StatefulActionNode(name, config) {}
  static PortsList providedPorts() { return {}; }
  void setResult(NodeStatus status) { result_ = status; }
  void setRunningTicks(int n) { running_ticks_ = n; }
  int starts() const { return starts_; }
  int halts() const { return halts_; }
  int ticks() const { return ticks_; }

  NodeStatus onStart() override {
    ++starts_;
    ++ticks_;
    remaining_ = running_ticks_;
    return remaining_ > 0 ? NodeStatus::RUNNING : result_;
  }
  NodeStatus onRunning() override {
    ++ticks_;
    return --remaining_ > 0 ? NodeStatus::RUNNING : result_;
  }
  void onHalted() override { ++halts_; }

 private:
  NodeStatus result_{NodeStatus::SUCCESS};
  int running_ticks_{1};
  int remaining_{0};
  int starts_{0};
  int halts_{0};
  int ticks_{0};
};

/// Registers the doubles as TestAction, TestCondition and TestAsync.
inline void registerTestNodes(BtFactory& factory) {
  factory.registerNodeType<ScriptedAction>("TestAction");
  factory.registerNodeType<ScriptedCondition>("TestCondition");
  factory.registerNodeType<ScriptedAsyncAction>("TestAsync");
}

/// The node of type T with this instance name.
template <typename T>
T& findNode(Tree& tree, const std::string& name) {
  T* found = nullptr;
  tree.applyVisitor([&](TreeNode& node) {
    if (node.name() == name) found = dynamic_cast<T*>(&node);
  });
  if (found == nullptr) throw std::runtime_error("no node named " + name);
  return *found;
}

/// XML for one tree "Main" with the given body, BTCPP_format 4.
inline std::string mainTree(const std::string& body) {
  return "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\">" + body + "</BehaviorTree></root>";
}

}  // namespace dmsnav::bt::testing

namespace dmsnav::bt::testing {

/// A factory with the test doubles and a tree built from `body` (one tree "Main").
struct TreeFixture {
  BtFactory factory;
  Tree tree;

  explicit TreeFixture(const std::string& body, bool whole_xml = false) {
    registerTestNodes(factory);
    tree = factory.createTreeFromText(whole_xml ? body : mainTree(body));
  }
  ScriptedAction& action(const std::string& name) { return findNode<ScriptedAction>(tree, name); }
  ScriptedCondition& condition(const std::string& name) {
    return findNode<ScriptedCondition>(tree, name);
  }
  ScriptedAsyncAction& async(const std::string& name) {
    return findNode<ScriptedAsyncAction>(tree, name);
  }
  NodeStatus statusOf(const std::string& name) {
    NodeStatus s = NodeStatus::IDLE;
    bool found = false;
    tree.applyVisitor([&](const TreeNode& node) {
      if (node.name() == name) {
        s = node.status();
        found = true;
      }
    });
    if (!found) throw std::runtime_error("no node named " + name);
    return s;
  }
};

}  // namespace dmsnav::bt::testing
