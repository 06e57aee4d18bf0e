#pragma once
// ParallelAll (BT.CPP 4.x parallel_all_node.cpp): runs every child to completion; FAILURE when
// at least max_failures failed (negative: counted from the end), else SUCCESS.

#include <algorithm>
#include <set>
#include <stdexcept>

#include "dmsnav/bt/control_node.hpp"

namespace dmsnav::bt {

class ParallelAllNode : public ControlNode {
 public:
  ParallelAllNode(const std::string& name, const NodeConfig& config) : ControlNode(name, config) {}
  static PortsList providedPorts() {
    return {InputPort<int>("max_failures", 1,
                           "FAILURE when this many children failed (negative: from the end)")};
  }

  void halt() override {
    completed_.clear();
    failures_ = 0;
    ControlNode::halt();
  }

 protected:
  NodeStatus tick() override {
    auto max_failures = getInput<int>("max_failures");
    if (!max_failures) throw std::runtime_error(max_failures.error());
    const size_t count = childrenCount();
    const size_t threshold =
        *max_failures >= 0
            ? static_cast<size_t>(*max_failures)
            : static_cast<size_t>(std::max(static_cast<int>(count) + *max_failures + 1, 0));
    if (count < threshold) throw std::logic_error("fewer children than max_failures");
    setStatus(NodeStatus::RUNNING);
    size_t skipped = 0;
    for (size_t i = 0; i < count; ++i) {
      if (completed_.count(i) != 0) continue;
      switch (child(i)->executeTick()) {
        case NodeStatus::SUCCESS:
          completed_.insert(i);
          break;
        case NodeStatus::FAILURE:
          completed_.insert(i);
          ++failures_;
          break;
        case NodeStatus::RUNNING:
          break;
        case NodeStatus::SKIPPED:
          ++skipped;
          break;
        case NodeStatus::IDLE:
          throw std::logic_error("a child returned IDLE");
      }
    }
    if (skipped == count) return NodeStatus::SKIPPED;
    if (skipped + completed_.size() >= count) {
      haltChildren();
      completed_.clear();
      const NodeStatus result = failures_ >= threshold ? NodeStatus::FAILURE : NodeStatus::SUCCESS;
      failures_ = 0;
      return result;
    }
    return NodeStatus::RUNNING;
  }

 private:
  std::set<size_t> completed_;
  size_t failures_{0};
};

}  // namespace dmsnav::bt
