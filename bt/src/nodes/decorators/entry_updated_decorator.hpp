#pragma once
// SkipUnlessUpdated / WaitValueUpdate (BT.CPP 4.x updated_decorator.cpp): ticks the child only
// when the blackboard entry was written since the last check, else returns SKIPPED or RUNNING.

#include <stdexcept>

#include "dmsnav/bt/control_node.hpp"

namespace dmsnav::bt {

/// The key named by an `entry` port: "{key}" or a bare key.
std::string entryKeyOf(const TreeNode& node);

class EntryUpdatedDecorator : public DecoratorNode {
 public:
  EntryUpdatedDecorator(const std::string& name, const NodeConfig& config,
                        NodeStatus if_not_updated)
      : DecoratorNode(name, config), key_(entryKeyOf(*this)), if_not_updated_(if_not_updated) {}
  static PortsList providedPorts() {
    return {InputPort("entry", "the blackboard entry to watch, e.g. {goal}")};
  }

  void halt() override {
    executing_ = false;
    DecoratorNode::halt();
  }

 protected:
  NodeStatus tick() override {
    if (!executing_) {
      const Blackboard::Entry* entry = config().blackboard->getEntry(key_);
      if (entry == nullptr) return if_not_updated_;
      const uint64_t previous = sequence_id_;
      sequence_id_ = entry->sequence_id;
      if (previous == sequence_id_) return if_not_updated_;
    }
    const NodeStatus result = child()->executeTick();
    executing_ = result == NodeStatus::RUNNING;
    return result;
  }

 private:
  std::string key_;
  NodeStatus if_not_updated_;
  uint64_t sequence_id_{0};
  bool executing_{false};
};

}  // namespace dmsnav::bt
