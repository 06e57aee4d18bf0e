#pragma once
// Delay (BT.CPP 4.x delay_node.cpp, port delay_msec): RUNNING until delay_msec have passed on
// the tick clock since the first tick, then ticks the child. The first tick never ticks the
// child (BT.CPP's timer fires after that tick at the earliest).

#include <stdexcept>

#include "dmsnav/bt/control_node.hpp"

namespace dmsnav::bt {

class DelayNode : public DecoratorNode {
 public:
  DelayNode(const std::string& name, const NodeConfig& config) : DecoratorNode(name, config) {}
  static PortsList providedPorts() {
    return {
        Required(InputPort<unsigned>("delay_msec", "tick the child after this many milliseconds"))};
  }

  void halt() override {
    started_ = false;
    DecoratorNode::halt();
  }

 protected:
  NodeStatus tick() override {
    auto msec = getInput<unsigned>("delay_msec");
    if (!msec) throw std::runtime_error(msec.error());
    if (!started_) {
      started_ = true;
      setStatus(NodeStatus::RUNNING);
      ready_at_ = now() + Duration::fromMilliseconds(static_cast<int64_t>(*msec));
      return NodeStatus::RUNNING;
    }
    if (now() < ready_at_) return NodeStatus::RUNNING;
    const NodeStatus result = child()->executeTick();
    if (isStatusCompleted(result)) {
      started_ = false;
      resetChild();
    }
    return result;
  }

 private:
  bool started_{false};
  Time ready_at_{};
};

}  // namespace dmsnav::bt
