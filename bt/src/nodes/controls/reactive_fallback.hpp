#pragma once
// ReactiveFallback (BT.CPP 4.x reactive_fallback.cpp): every tick starts again at the first
// child; a child that returns RUNNING halts all others (Nav2's recovery pattern
// `ReactiveFallback(GoalUpdated, RoundRobin(...))` relies on this).

#include <stdexcept>

#include "dmsnav/bt/control_node.hpp"

namespace dmsnav::bt {

class ReactiveFallbackNode : public ControlNode {
 public:
  ReactiveFallbackNode(const std::string& name, const NodeConfig& config)
      : ControlNode(name, config) {}
  static PortsList providedPorts() { return {}; }

 protected:
  NodeStatus tick() override {
    bool all_skipped = true;
    setStatus(NodeStatus::RUNNING);
    for (size_t index = 0; index < childrenCount(); ++index) {
      const NodeStatus result = child(index)->executeTick();
      all_skipped = all_skipped && result == NodeStatus::SKIPPED;
      switch (result) {
        case NodeStatus::RUNNING:
          for (size_t i = 0; i < childrenCount(); ++i) {
            if (i != index) haltChild(i);
          }
          return NodeStatus::RUNNING;
        case NodeStatus::FAILURE:
          break;
        case NodeStatus::SUCCESS:
          resetChildren();
          return NodeStatus::SUCCESS;
        case NodeStatus::SKIPPED:
          haltChild(index);
          break;
        case NodeStatus::IDLE:
          throw std::logic_error("a child returned IDLE");
      }
    }
    resetChildren();
    return all_skipped ? NodeStatus::SKIPPED : NodeStatus::FAILURE;
  }
};

}  // namespace dmsnav::bt
