#pragma once
/// The node an XML <SubTree> becomes: it ticks the subtree's root, which runs on its own
/// blackboard (BT.CPP 4.x SubTreeNode).

#include <string>

#include "dmsnav/bt/control_node.hpp"

namespace dmsnav::bt {

class SubTreeNode : public DecoratorNode {
 public:
  SubTreeNode(const std::string& name, const NodeConfig& config, std::string subtree_id);
  NodeType type() const final { return NodeType::SUBTREE; }
  /// The ID of the BehaviorTree this node instantiates.
  const std::string& subtreeId() const { return subtree_id_; }

 protected:
  NodeStatus tick() override;

 private:
  std::string subtree_id_;
};

}  // namespace dmsnav::bt
