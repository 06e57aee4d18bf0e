#pragma once
// RetryUntilSuccessful (BT.CPP 4.x retry_node.cpp; v3 spelling RetryUntilSuccesful):
// re-ticks a failing child up to num_attempts times (-1: forever) within the same tick.

#include <stdexcept>

#include "dmsnav/bt/control_node.hpp"

namespace dmsnav::bt {

class RetryNode : public DecoratorNode {
 public:
  RetryNode(const std::string& name, const NodeConfig& config) : DecoratorNode(name, config) {}
  static PortsList providedPorts() {
    return {Required(InputPort<int>("num_attempts",
                                    "execute again a failing child up to N times (-1: infinite)"))};
  }

  void halt() override {
    tries_ = 0;
    DecoratorNode::halt();
  }

 protected:
  NodeStatus tick() override {
    auto attempts = getInput<int>("num_attempts");
    if (!attempts) throw std::runtime_error(attempts.error());
    const int max_attempts = *attempts;
    bool again = tries_ < max_attempts || max_attempts == -1;
    setStatus(NodeStatus::RUNNING);
    while (again) {
      const NodeStatus previous = child()->status();
      switch (child()->executeTick()) {
        case NodeStatus::SUCCESS:
          tries_ = 0;
          resetChild();
          return NodeStatus::SUCCESS;
        case NodeStatus::FAILURE:
          ++tries_;
          again = tries_ < max_attempts || max_attempts == -1;
          resetChild();
          // Yield after an instant failure so a retry loop cannot starve the tree (BT.CPP).
          if (previous == NodeStatus::IDLE && again) {
            emitWakeUpSignal();
            return NodeStatus::RUNNING;
          }
          break;
        case NodeStatus::RUNNING:
          return NodeStatus::RUNNING;
        case NodeStatus::SKIPPED:
          resetChild();
          return NodeStatus::SKIPPED;
        case NodeStatus::IDLE:
          throw std::logic_error("a child returned IDLE");
      }
    }
    tries_ = 0;
    return NodeStatus::FAILURE;
  }

 private:
  int tries_{0};
};

}  // namespace dmsnav::bt
