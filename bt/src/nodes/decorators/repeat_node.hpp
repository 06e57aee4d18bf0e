#pragma once
// Repeat (BT.CPP 4.x repeat_node.cpp): ticks a succeeding child num_cycles times (-1: forever);
// a FAILURE ends it at once.

#include <stdexcept>

#include "dmsnav/bt/control_node.hpp"

namespace dmsnav::bt {

class RepeatNode : public DecoratorNode {
 public:
  RepeatNode(const std::string& name, const NodeConfig& config) : DecoratorNode(name, config) {}
  static PortsList providedPorts() {
    return {Required(
        InputPort<int>("num_cycles", "repeat a successful child up to N times (-1: infinite)"))};
  }

  void halt() override {
    count_ = 0;
    DecoratorNode::halt();
  }

 protected:
  NodeStatus tick() override {
    auto cycles = getInput<int>("num_cycles");
    if (!cycles) throw std::runtime_error(cycles.error());
    bool again = count_ < *cycles || *cycles == -1;
    setStatus(NodeStatus::RUNNING);
    while (again) {
      const NodeStatus previous = child()->status();
      switch (child()->executeTick()) {
        case NodeStatus::SUCCESS:
          ++count_;
          again = count_ < *cycles || *cycles == -1;
          resetChild();
          if (previous == NodeStatus::IDLE && again) {
            emitWakeUpSignal();
            return NodeStatus::RUNNING;
          }
          break;
        case NodeStatus::FAILURE:
          count_ = 0;
          resetChild();
          return NodeStatus::FAILURE;
        case NodeStatus::RUNNING:
          return NodeStatus::RUNNING;
        case NodeStatus::SKIPPED:
          resetChild();
          return NodeStatus::SKIPPED;
        case NodeStatus::IDLE:
          throw std::logic_error("a child returned IDLE");
      }
    }
    count_ = 0;
    return NodeStatus::SUCCESS;
  }

 private:
  int count_{0};
};

}  // namespace dmsnav::bt
