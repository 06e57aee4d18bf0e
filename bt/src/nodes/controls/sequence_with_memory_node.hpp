#pragma once
// SequenceWithMemory (v3: SequenceStar; BT.CPP 4.x sequence_with_memory_node.cpp): like
// Sequence, but after a FAILURE the failed child and those after it are halted and the next
// tick resumes at the failed child, not at the first one.

#include <stdexcept>

#include "dmsnav/bt/control_node.hpp"

namespace dmsnav::bt {

class SequenceWithMemoryNode : public ControlNode {
 public:
  SequenceWithMemoryNode(const std::string& name, const NodeConfig& config)
      : ControlNode(name, config) {}
  static PortsList providedPorts() { return {}; }

  // BT.CPP 4.x keeps current_ across halt(): a halted SequenceWithMemory resumes where it was.
  void halt() override { ControlNode::halt(); }

 protected:
  NodeStatus tick() override {
    const size_t count = childrenCount();
    if (!isStatusActive(status())) skipped_ = 0;
    setStatus(NodeStatus::RUNNING);
    while (current_ < count) {
      const NodeStatus result = child(current_)->executeTick();
      switch (result) {
        case NodeStatus::RUNNING:
          return NodeStatus::RUNNING;
        case NodeStatus::FAILURE:
          haltChildren(current_);
          return NodeStatus::FAILURE;
        case NodeStatus::SUCCESS:
          ++current_;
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
};

}  // namespace dmsnav::bt
