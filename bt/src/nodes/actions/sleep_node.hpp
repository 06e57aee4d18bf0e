#pragma once
// Sleep (BT.CPP 4.x sleep_node.cpp, port msec): RUNNING until msec have passed on the tick
// clock, then SUCCESS; msec <= 0 succeeds at once. No timer thread: the time is checked when
// ticked.

#include <stdexcept>

#include "dmsnav/bt/action_node.hpp"

namespace dmsnav::bt {

class SleepNode : public StatefulActionNode {
 public:
  SleepNode(const std::string& name, const NodeConfig& config) : StatefulActionNode(name, config) {}
  static PortsList providedPorts() {
    return {Required(InputPort<unsigned>("msec", "time to sleep"))};
  }

  NodeStatus onStart() override {
    auto msec = getInput<unsigned>("msec");
    if (!msec) throw std::runtime_error(msec.error());
    if (*msec == 0) return NodeStatus::SUCCESS;
    wake_at_ = now() + Duration::fromMilliseconds(static_cast<int64_t>(*msec));
    return NodeStatus::RUNNING;
  }
  NodeStatus onRunning() override {
    return now() >= wake_at_ ? NodeStatus::SUCCESS : NodeStatus::RUNNING;
  }
  void onHalted() override {}

 private:
  Time wake_at_{};
};

}  // namespace dmsnav::bt
