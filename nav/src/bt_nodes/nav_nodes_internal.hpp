#pragma once
// Registration helpers shared by the nav BT node files.

#include "dmsnav/nav/nav_bt_nodes.hpp"

namespace dmsnav::nav::detail {

void registerControlNodes(bt::BtFactory& factory);
void registerDecoratorNodes(bt::BtFactory& factory, NavNodeContext* context);
void registerConditionNodes(bt::BtFactory& factory, NavNodeContext* context);
void registerActionNodes(bt::BtFactory& factory, NavNodeContext* context);

/// Throws when a node that needs the stack is built without one.
NavNodeContext& requireContext(NavNodeContext* context, const std::string& node);

}  // namespace dmsnav::nav::detail
