#pragma once
// TryCatch (BT.CPP 4.10 try_catch_node.cpp): the first N-1 children run as a sequence; if one
// fails, the last child (catch) runs and TryCatch returns FAILURE when it completes. With
// catch_on_halt, halting during the try block ticks the catch child once.

#include <stdexcept>

#include "dmsnav/bt/control_node.hpp"

namespace dmsnav::bt {

class TryCatchNode : public ControlNode {
 public:
  TryCatchNode(const std::string& name, const NodeConfig& config) : ControlNode(name, config) {}
  static PortsList providedPorts() {
    return {InputPort<bool>("catch_on_halt", false,
                            "if true, run the catch child when halted during the try block")};
  }

  void halt() override {
    const bool catch_on_halt = getInput<bool>("catch_on_halt").value_or(false);
    if (catch_on_halt && !in_catch_ && isStatusActive(status()) && childrenCount() >= 2) {
      for (size_t i = 0; i + 1 < childrenCount(); ++i) haltChild(i);
      if (child(childrenCount() - 1)->executeTick() == NodeStatus::RUNNING) {
        haltChild(childrenCount() - 1);
      }
    }
    current_ = 0;
    skipped_ = 0;
    in_catch_ = false;
    ControlNode::halt();
  }

 protected:
  NodeStatus tick() override {
    const size_t count = childrenCount();
    if (count < 2) throw std::logic_error("TryCatch needs at least 2 children");
    if (!isStatusActive(status())) {
      skipped_ = 0;
      in_catch_ = false;
    }
    setStatus(NodeStatus::RUNNING);
    const size_t tries = count - 1;
    while (!in_catch_ && current_ < tries) {
      const NodeStatus result = child(current_)->executeTick();
      switch (result) {
        case NodeStatus::RUNNING:
          return NodeStatus::RUNNING;
        case NodeStatus::FAILURE:
          resetChildren();
          current_ = 0;
          in_catch_ = true;
          break;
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
    if (in_catch_) {
      if (child(count - 1)->executeTick() == NodeStatus::RUNNING) return NodeStatus::RUNNING;
      resetChildren();
      current_ = 0;
      in_catch_ = false;
      return NodeStatus::FAILURE;
    }
    const bool all_skipped = skipped_ == tries;
    resetChildren();
    current_ = 0;
    skipped_ = 0;
    return all_skipped ? NodeStatus::SKIPPED : NodeStatus::SUCCESS;
  }

 private:
  size_t current_{0};
  size_t skipped_{0};
  bool in_catch_{false};
};

}  // namespace dmsnav::bt
