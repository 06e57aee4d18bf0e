#pragma once
// SetBlackboard, UnsetBlackboard and WasEntryUpdated (BT.CPP 4.x set_blackboard_node.h,
// unset_blackboard_node.h, updated_action.cpp).

#include <stdexcept>

#include "dmsnav/bt/action_node.hpp"

namespace dmsnav::bt {

std::string entryKeyOf(const TreeNode& node);

class SetBlackboardNode : public SyncActionNode {
 public:
  SetBlackboardNode(const std::string& name, const NodeConfig& config)
      : SyncActionNode(name, config) {}
  static PortsList providedPorts() {
    return {
        Required(InputPort("value", "value to write: a literal or {other_key} to copy an entry")),
        Required(BidirectionalPort("output_key", "the blackboard entry to write"))};
  }

 protected:
  NodeStatus tick() override {
    auto output_key = getInput<std::string>("output_key");
    if (!output_key) throw std::runtime_error("missing port [output_key]");
    auto it = config().input_ports.find("value");
    if (it == config().input_ports.end()) throw std::runtime_error("missing port [value]");
    Blackboard& bb = *config().blackboard;
    std::any value;
    if (auto source = remappedKey("value", it->second)) {
      const Blackboard::Entry* from = bb.getEntry(*source);
      if (from == nullptr) throw std::runtime_error("no blackboard entry [" + *source + "]");
      if (bb.getEntry(*output_key) == nullptr) {
        PortInfo typed;
        typed.type = from->type;
        typed.type_name = from->type_name;
        typed.converter = from->converter;
        bb.createEntry(*output_key, typed);
      }
      value = from->value;
    } else {
      value = std::any(it->second);
    }
    if (!value.has_value()) return NodeStatus::FAILURE;
    bb.setAny(*output_key, std::move(value));  // strings are converted to a typed entry
    return NodeStatus::SUCCESS;
  }
};

class UnsetBlackboardNode : public SyncActionNode {
 public:
  UnsetBlackboardNode(const std::string& name, const NodeConfig& config)
      : SyncActionNode(name, config) {}
  static PortsList providedPorts() {
    return {Required(InputPort<std::string>("key", "key of the entry to remove"))};
  }

 protected:
  NodeStatus tick() override {
    auto key = getInput<std::string>("key");
    if (!key) throw std::runtime_error("missing port [key]");
    config().blackboard->unset(*key);
    return NodeStatus::SUCCESS;
  }
};

/// SUCCESS when the entry was written since this node last looked at it.
class WasEntryUpdatedNode : public SyncActionNode {
 public:
  WasEntryUpdatedNode(const std::string& name, const NodeConfig& config)
      : SyncActionNode(name, config), key_(entryKeyOf(*this)) {}
  static PortsList providedPorts() {
    return {InputPort("entry", "the blackboard entry to watch, e.g. {goal}")};
  }

 protected:
  NodeStatus tick() override {
    const Blackboard::Entry* entry = config().blackboard->getEntry(key_);
    if (entry == nullptr) return NodeStatus::FAILURE;
    const uint64_t previous = sequence_id_;
    sequence_id_ = entry->sequence_id;
    return previous != sequence_id_ ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
  }

 private:
  std::string key_;
  uint64_t sequence_id_{0};
};

}  // namespace dmsnav::bt
