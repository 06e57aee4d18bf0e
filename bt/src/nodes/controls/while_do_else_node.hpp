#pragma once
// WhileDoElse (BT.CPP 4.x while_do_else_node.cpp): like IfThenElse, but the condition is
// re-evaluated every tick and a change of branch halts the other one.

#include <stdexcept>

#include "dmsnav/bt/control_node.hpp"

namespace dmsnav::bt {

class WhileDoElseNode : public ControlNode {
 public:
  WhileDoElseNode(const std::string& name, const NodeConfig& config) : ControlNode(name, config) {}
  static PortsList providedPorts() { return {}; }

 protected:
  NodeStatus tick() override {
    const size_t count = childrenCount();
    if (count != 2 && count != 3) throw std::logic_error("WhileDoElse needs 2 or 3 children");
    setStatus(NodeStatus::RUNNING);
    const NodeStatus condition = child(0)->executeTick();
    if (condition == NodeStatus::RUNNING) return NodeStatus::RUNNING;
    NodeStatus result = NodeStatus::IDLE;
    if (condition == NodeStatus::SUCCESS) {
      if (count == 3) haltChild(2);
      result = child(1)->executeTick();
    } else if (condition == NodeStatus::FAILURE) {
      if (count == 3) {
        haltChild(1);
        result = child(2)->executeTick();
      } else {
        result = NodeStatus::FAILURE;
      }
    }
    if (result == NodeStatus::RUNNING) return NodeStatus::RUNNING;
    resetChildren();
    // A skipped condition leaves result IDLE; BT.CPP would then set IDLE and fail. Report
    // SKIPPED instead so the parent treats the node as not there.
    return result == NodeStatus::IDLE ? NodeStatus::SKIPPED : result;
  }
};

}  // namespace dmsnav::bt
