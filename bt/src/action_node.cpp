#include "dmsnav/bt/action_node.hpp"

#include <stdexcept>

namespace dmsnav::bt {

NodeStatus SyncActionNode::executeTick() {
  const NodeStatus status = ActionNodeBase::executeTick();
  if (status == NodeStatus::RUNNING) {
    throw NodeExecutionError(fullPath(), "a SyncActionNode must never return RUNNING");
  }
  return status;
}

NodeStatus StatefulActionNode::tick() {
  // BT.CPP 4.x StatefulActionNode::tick.
  const NodeStatus previous = status();
  if (previous == NodeStatus::IDLE) {
    halt_requested_ = false;
    const NodeStatus next = onStart();
    if (next == NodeStatus::IDLE) throw std::logic_error("onStart() must not return IDLE");
    return next;
  }
  if (previous == NodeStatus::RUNNING) {
    const NodeStatus next = onRunning();
    if (next == NodeStatus::IDLE) throw std::logic_error("onRunning() must not return IDLE");
    return next;
  }
  return previous;
}

void StatefulActionNode::halt() {
  halt_requested_ = true;
  if (status() == NodeStatus::RUNNING) onHalted();
  resetStatus();
}

SimpleActionNode::SimpleActionNode(std::string name, SimpleTickFunction tick_function,
                                   NodeConfig config)
    : SyncActionNode(std::move(name), std::move(config)),
      tick_function_(std::move(tick_function)) {}

NodeStatus SimpleActionNode::tick() {
  const NodeStatus previous = status();
  if (previous == NodeStatus::IDLE) setStatus(NodeStatus::RUNNING);
  const NodeStatus next = tick_function_(*this);
  if (next == NodeStatus::IDLE) throw std::logic_error("a simple action must not return IDLE");
  // Report RUNNING -> result even though RUNNING was only internal (BT.CPP does the same).
  return next;
}

SimpleConditionNode::SimpleConditionNode(std::string name, SimpleTickFunction tick_function,
                                         NodeConfig config)
    : ConditionNode(std::move(name), std::move(config)), tick_function_(std::move(tick_function)) {}

NodeStatus SimpleConditionNode::tick() { return tick_function_(*this); }

}  // namespace dmsnav::bt
