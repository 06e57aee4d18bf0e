#pragma once
// AlwaysSuccess / AlwaysFailure (BT.CPP 4.x always_*_node.h).

#include "dmsnav/bt/action_node.hpp"

namespace dmsnav::bt {

class ConstantStatusNode : public SyncActionNode {
 public:
  ConstantStatusNode(const std::string& name, const NodeConfig& config, NodeStatus result)
      : SyncActionNode(name, config), result_(result) {}
  static PortsList providedPorts() { return {}; }

 protected:
  NodeStatus tick() override { return result_; }

 private:
  NodeStatus result_;
};

}  // namespace dmsnav::bt
