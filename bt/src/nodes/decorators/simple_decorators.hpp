#pragma once
// Inverter, ForceSuccess, ForceFailure and KeepRunningUntilFailure (BT.CPP 4.x): stateless
// decorators that map the child's status.

#include <stdexcept>

#include "dmsnav/bt/control_node.hpp"

namespace dmsnav::bt {

class InverterNode : public DecoratorNode {
 public:
  InverterNode(const std::string& name, const NodeConfig& config) : DecoratorNode(name, config) {}
  static PortsList providedPorts() { return {}; }

 protected:
  NodeStatus tick() override {
    setStatus(NodeStatus::RUNNING);
    const NodeStatus result = child()->executeTick();
    switch (result) {
      case NodeStatus::SUCCESS:
        resetChild();
        return NodeStatus::FAILURE;
      case NodeStatus::FAILURE:
        resetChild();
        return NodeStatus::SUCCESS;
      case NodeStatus::RUNNING:
      case NodeStatus::SKIPPED:
        return result;
      case NodeStatus::IDLE:
        break;
    }
    throw std::logic_error("a child returned IDLE");
  }
};

/// ForceSuccess (forced = SUCCESS) and ForceFailure (forced = FAILURE): a completed child
/// becomes `forced`; RUNNING and SKIPPED pass through.
class ForceStatusNode : public DecoratorNode {
 public:
  ForceStatusNode(const std::string& name, const NodeConfig& config, NodeStatus forced)
      : DecoratorNode(name, config), forced_(forced) {}
  static PortsList providedPorts() { return {}; }

 protected:
  NodeStatus tick() override {
    setStatus(NodeStatus::RUNNING);
    const NodeStatus result = child()->executeTick();
    if (isStatusCompleted(result)) {
      resetChild();
      return forced_;
    }
    return result;
  }

 private:
  NodeStatus forced_;
};

class KeepRunningUntilFailureNode : public DecoratorNode {
 public:
  KeepRunningUntilFailureNode(const std::string& name, const NodeConfig& config)
      : DecoratorNode(name, config) {}
  static PortsList providedPorts() { return {}; }

 protected:
  NodeStatus tick() override {
    setStatus(NodeStatus::RUNNING);
    switch (child()->executeTick()) {
      case NodeStatus::FAILURE:
        resetChild();
        return NodeStatus::FAILURE;
      case NodeStatus::SUCCESS:
        resetChild();
        return NodeStatus::RUNNING;
      case NodeStatus::RUNNING:
        return NodeStatus::RUNNING;
      default:
        break;
    }
    return status();
  }
};

}  // namespace dmsnav::bt
