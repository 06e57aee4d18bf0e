#pragma once
// Timeout (BT.CPP 4.x timeout_node.cpp, port msec): halts a child still RUNNING msec after
// the first tick and returns FAILURE. BT.CPP uses a timer thread; here the deadline is checked
// on the tick clock at the start of each tick, so the result is deterministic. msec <= 0
// never times out (BT.CPP starts no timer then).

#include <stdexcept>

#include "dmsnav/bt/control_node.hpp"

namespace dmsnav::bt {

class TimeoutNode : public DecoratorNode {
 public:
  TimeoutNode(const std::string& name, const NodeConfig& config) : DecoratorNode(name, config) {}
  static PortsList providedPorts() {
    return {Required(
        InputPort<unsigned>("msec", "after this many milliseconds, halt the child and fail"))};
  }

  void halt() override {
    started_ = false;
    DecoratorNode::halt();
  }

 protected:
  NodeStatus tick() override {
    auto msec = getInput<unsigned>("msec");
    if (!msec) throw std::runtime_error(msec.error());
    if (!started_) {
      started_ = true;
      setStatus(NodeStatus::RUNNING);
      deadline_ = now() + Duration::fromMilliseconds(static_cast<int64_t>(*msec));
      enabled_ = *msec > 0;
    } else if (enabled_ && now() >= deadline_ && child()->status() == NodeStatus::RUNNING) {
      haltChild();
      started_ = false;
      return NodeStatus::FAILURE;
    }
    const NodeStatus result = child()->executeTick();
    if (isStatusCompleted(result)) {
      started_ = false;
      resetChild();
    }
    return result;
  }

 private:
  bool started_{false};
  bool enabled_{false};
  Time deadline_{};
};

}  // namespace dmsnav::bt
