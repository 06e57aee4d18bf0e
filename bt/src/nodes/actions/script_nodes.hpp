#pragma once
// Script (runs `code`, always SUCCESS) and ScriptCondition (SUCCESS when `code` is true),
// BT.CPP 4.x script_node.h / script_condition.h.

#include "dmsnav/bt/action_node.hpp"
#include "nodes/script_cache.hpp"

namespace dmsnav::bt {

class ScriptNode : public SyncActionNode {
 public:
  ScriptNode(const std::string& name, const NodeConfig& config)
      : SyncActionNode(name, config), script_(*this, "code") {}
  static PortsList providedPorts() {
    return {Required(InputPort<std::string>("code", "statements to run, e.g. counter += 1"))};
  }

 protected:
  NodeStatus tick() override {
    const ScriptProgram& program = script_.get(*this);
    ScriptEnv env = script_.env(*this);
    program.execute(env);
    return NodeStatus::SUCCESS;
  }

 private:
  ScriptCache script_;
};

class ScriptConditionNode : public ConditionNode {
 public:
  ScriptConditionNode(const std::string& name, const NodeConfig& config)
      : ConditionNode(name, config), script_(*this, "code") {}
  static PortsList providedPorts() {
    return {Required(InputPort<std::string>("code", "an expression that is true or false"))};
  }

 protected:
  NodeStatus tick() override {
    const ScriptProgram& program = script_.get(*this);
    ScriptEnv env = script_.env(*this);
    return program.evaluateBool(env) ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
  }

 private:
  ScriptCache script_;
};

}  // namespace dmsnav::bt
