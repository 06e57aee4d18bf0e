#pragma once
/// XML export for Groot2: the TreeNodesModel of registered nodes, and an instantiated tree.

#include <string>

#include "dmsnav/bt/factory.hpp"
#include "dmsnav/bt/tree.hpp"

namespace dmsnav::bt {

/// `<root BTCPP_format="4"><TreeNodesModel>...` with one element per registered node (kind,
/// ID, ports with type, default and description), sorted by ID. Built-ins are left out unless
/// `include_builtin` (Groot2 knows them).
std::string writeTreeNodesModelXml(const BtFactory& factory, bool include_builtin = false);

/// The instantiated tree as XML, one <BehaviorTree> per subtree instance, with `_uid` and
/// `_fullpath` on every node when `add_metadata` (what FileLogger2 embeds), followed by the
/// TreeNodesModel of the node types it uses.
std::string writeTreeToXml(const Tree& tree, bool add_metadata = true);

}  // namespace dmsnav::bt
