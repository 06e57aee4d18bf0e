#pragma once
// IfThenElse (BT.CPP 4.x if_then_else_node.cpp): 2 or 3 children; the condition (first child)
// is not re-evaluated while the branch is RUNNING. Without an else branch, a failed condition
// returns FAILURE.

#include <stdexcept>

#include "dmsnav/bt/control_node.hpp"

namespace dmsnav::bt {

class IfThenElseNode : public ControlNode {
 public:
  IfThenElseNode(const std::string& name, const NodeConfig& config) : ControlNode(name, config) {}
  static PortsList providedPorts() { return {}; }

  void halt() override {
    branch_ = 0;
    ControlNode::halt();
  }

 protected:
  NodeStatus tick() override {
    const size_t count = childrenCount();
    if (count != 2 && count != 3) throw std::logic_error("IfThenElse needs 2 or 3 children");
    setStatus(NodeStatus::RUNNING);
    if (branch_ == 0) {
      const NodeStatus condition = child(0)->executeTick();
      if (condition == NodeStatus::RUNNING) return NodeStatus::RUNNING;
      if (condition == NodeStatus::SUCCESS) {
        branch_ = 1;
      } else if (condition == NodeStatus::FAILURE) {
        if (count != 3) return NodeStatus::FAILURE;
        branch_ = 2;
      }
    }
    if (branch_ > 0) {
      const NodeStatus result = child(branch_)->executeTick();
      if (result == NodeStatus::RUNNING) return NodeStatus::RUNNING;
      resetChildren();
      branch_ = 0;
      return result;
    }
    // A skipped condition: BT.CPP 4.10 throws here too ("Something unexpected happened").
    throw std::logic_error("IfThenElse: the condition child returned SKIPPED");
  }

 private:
  size_t branch_{0};
};

}  // namespace dmsnav::bt
