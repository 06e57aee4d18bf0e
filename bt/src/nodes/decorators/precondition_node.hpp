#pragma once
// Precondition (BT.CPP 4.x script_precondition.h): ticks the child when the script `if` is
// true, else returns `else`; once the child runs, the script is not re-evaluated until it
// completes.

#include <stdexcept>

#include "dmsnav/bt/control_node.hpp"
#include "nodes/script_cache.hpp"

namespace dmsnav::bt {

class PreconditionNode : public DecoratorNode {
 public:
  PreconditionNode(const std::string& name, const NodeConfig& config)
      : DecoratorNode(name, config), script_(*this, "if") {}
  static PortsList providedPorts() {
    return {Required(InputPort<std::string>("if", "script; the child is ticked while it is true")),
            InputPort<NodeStatus>("else", NodeStatus::FAILURE,
                                  "status returned when the condition is false")};
  }

  void halt() override {
    running_ = false;
    DecoratorNode::halt();
  }

 protected:
  NodeStatus tick() override {
    auto otherwise = getInput<NodeStatus>("else");
    if (!otherwise) throw std::runtime_error(otherwise.error());
    const ScriptProgram& program = script_.get(*this);
    ScriptEnv env = script_.env(*this);
    if (!running_) running_ = program.evaluateBool(env);
    if (!running_) return *otherwise;
    const NodeStatus result = child()->executeTick();
    if (isStatusCompleted(result)) {
      resetChild();
      running_ = false;
    }
    return result;
  }

 private:
  ScriptCache script_;
  bool running_{false};
};

}  // namespace dmsnav::bt
