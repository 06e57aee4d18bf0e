#pragma once
// RunOnce (BT.CPP 4.x run_once_node.h): ticks the child until it completes once; afterwards
// returns SKIPPED (then_skip=true) or the remembered result.

#include "dmsnav/bt/control_node.hpp"

namespace dmsnav::bt {

class RunOnceNode : public DecoratorNode {
 public:
  RunOnceNode(const std::string& name, const NodeConfig& config) : DecoratorNode(name, config) {}
  static PortsList providedPorts() {
    return {InputPort<bool>("then_skip", true,
                            "if true, skip after the first execution, else repeat its result")};
  }

 protected:
  NodeStatus tick() override {
    const bool skip = getInput<bool>("then_skip").value_or(true);
    if (done_) return skip ? NodeStatus::SKIPPED : result_;
    setStatus(NodeStatus::RUNNING);
    const NodeStatus result = child()->executeTick();
    if (isStatusCompleted(result)) {
      done_ = true;
      result_ = result;
      resetChild();
    }
    return result;
  }

 private:
  bool done_{false};
  NodeStatus result_{NodeStatus::IDLE};
};

}  // namespace dmsnav::bt
