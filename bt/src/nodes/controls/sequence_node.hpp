#pragma once
// Sequence / AsyncSequence (BT.CPP 4.x sequence_node.cpp): ticks children in order, remembers
// the running child; a FAILURE resets all children and restarts from the first next time.

#include <stdexcept>

#include "dmsnav/bt/control_node.hpp"

namespace dmsnav::bt {

class SequenceNode : public ControlNode {
 public:
  SequenceNode(const std::string& name, const NodeConfig& config, bool make_async = false)
      : ControlNode(name, config), async_(make_async) {}
  static PortsList providedPorts() { return {}; }

  void halt() override {
    current_ = 0;
    skipped_ = 0;
    ControlNode::halt();
  }

 protected:
  NodeStatus tick() override {
    const size_t count = childrenCount();
    if (!isStatusActive(status())) skipped_ = 0;
    setStatus(NodeStatus::RUNNING);
    while (current_ < count) {
      TreeNode* child_node = child(current_);
      const NodeStatus previous = child_node->status();
      const NodeStatus result = child_node->executeTick();
      switch (result) {
        case NodeStatus::RUNNING:
          return NodeStatus::RUNNING;
        case NodeStatus::FAILURE:
          resetChildren();
          current_ = 0;
          return NodeStatus::FAILURE;
        case NodeStatus::SUCCESS:
          ++current_;
          // AsyncSequence yields after each child that completed at once.
          if (async_ && previous == NodeStatus::IDLE && current_ < count) {
            emitWakeUpSignal();
            return NodeStatus::RUNNING;
          }
          break;
        case NodeStatus::SKIPPED:
          ++current_;
          ++skipped_;
          break;
        case NodeStatus::IDLE:
          throw std::logic_error("a child returned IDLE");
      }
    }
    const bool all_skipped = skipped_ == count;
    resetChildren();
    current_ = 0;
    skipped_ = 0;
    return all_skipped ? NodeStatus::SKIPPED : NodeStatus::SUCCESS;
  }

 private:
  size_t current_{0};
  size_t skipped_{0};
  bool async_;
};

}  // namespace dmsnav::bt
