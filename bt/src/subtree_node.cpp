#include "dmsnav/bt/subtree_node.hpp"

namespace dmsnav::bt {

SubTreeNode::SubTreeNode(const std::string& name, const NodeConfig& config, std::string subtree_id)
    : DecoratorNode(name, config), subtree_id_(std::move(subtree_id)) {}

NodeStatus SubTreeNode::tick() {
  if (status() == NodeStatus::IDLE) setStatus(NodeStatus::RUNNING);
  const NodeStatus child_status = child()->executeTick();
  if (isStatusCompleted(child_status)) resetChild();
  return child_status;
}

}  // namespace dmsnav::bt
