#pragma once
// Parallel (BT.CPP 4.x parallel_node.cpp): ticks every child that has not completed;
// SUCCESS once success_count children succeeded, FAILURE once failure_count failed or success
// became impossible. Negative counts count from the end: -1 means "all children".

#include <algorithm>
#include <set>
#include <stdexcept>

#include "dmsnav/bt/control_node.hpp"

namespace dmsnav::bt {

class ParallelNode : public ControlNode {
 public:
  ParallelNode(const std::string& name, const NodeConfig& config) : ControlNode(name, config) {}
  static PortsList providedPorts() {
    return {InputPort<int>("success_count", -1, "number of children that must succeed (-1: all)"),
            InputPort<int>("failure_count", 1, "number of children that must fail (-1: all)")};
  }

  void halt() override {
    clear();
    ControlNode::halt();
  }

 protected:
  NodeStatus tick() override {
    success_threshold_ = required("success_count");
    failure_threshold_ = required("failure_count");
    const size_t count = childrenCount();
    const size_t need_success = threshold(success_threshold_);
    const size_t need_failure = threshold(failure_threshold_);
    if (count < need_success) throw std::logic_error("fewer children than success_count");
    if (count < need_failure) throw std::logic_error("fewer children than failure_count");
    setStatus(NodeStatus::RUNNING);
    size_t skipped = 0;
    for (size_t i = 0; i < count; ++i) {
      if (completed_.count(i) == 0) {
        const NodeStatus result = child(i)->executeTick();
        switch (result) {
          case NodeStatus::SKIPPED:
            ++skipped;
            break;
          case NodeStatus::SUCCESS:
            completed_.insert(i);
            ++successes_;
            break;
          case NodeStatus::FAILURE:
            completed_.insert(i);
            ++failures_;
            break;
          case NodeStatus::RUNNING:
            break;
          case NodeStatus::IDLE:
            throw std::logic_error("a child returned IDLE");
        }
      }
      // Checked after every child, as BT.CPP does, so later children may not be ticked.
      if (successes_ >= need_success ||
          (success_threshold_ < 0 && successes_ + skipped >= need_success)) {
        clear();
        resetChildren();
        return NodeStatus::SUCCESS;
      }
      if (count - failures_ < need_success || failures_ == need_failure) {
        clear();
        resetChildren();
        return NodeStatus::FAILURE;
      }
    }
    return skipped == count ? NodeStatus::SKIPPED : NodeStatus::RUNNING;
  }

 private:
  int required(const char* port) const {
    auto value = getInput<int>(port);
    if (!value) throw std::runtime_error(value.error());
    return *value;
  }
  size_t threshold(int value) const {
    if (value >= 0) return static_cast<size_t>(value);
    return static_cast<size_t>(std::max(static_cast<int>(childrenCount()) + value + 1, 0));
  }
  void clear() {
    completed_.clear();
    successes_ = 0;
    failures_ = 0;
  }

  std::set<size_t> completed_;
  size_t successes_{0};
  size_t failures_{0};
  int success_threshold_{-1};
  int failure_threshold_{1};
};

}  // namespace dmsnav::bt
