#pragma once
// ReactiveSequence (BT.CPP 4.x reactive_sequence.cpp): every tick starts again at the first
// child, so conditions before a running action are re-checked; a child that returns RUNNING
// halts all others. See docs/bt.md for the trap with several asynchronous children.

#include <stdexcept>

#include "dmsnav/bt/control_node.hpp"

namespace dmsnav::bt {

class ReactiveSequenceNode : public ControlNode {
 public:
  ReactiveSequenceNode(const std::string& name, const NodeConfig& config)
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
          resetChildren();
          return NodeStatus::FAILURE;
        case NodeStatus::SUCCESS:
          break;
        case NodeStatus::SKIPPED:
          haltChild(index);
          break;
        case NodeStatus::IDLE:
          throw std::logic_error("a child returned IDLE");
      }
    }
    resetChildren();
    return all_skipped ? NodeStatus::SKIPPED : NodeStatus::SUCCESS;
  }
};

}  // namespace dmsnav::bt
