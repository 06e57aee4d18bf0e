#pragma once
/// Node status and node kinds, with BehaviorTree.CPP 4.x's names and meanings.

#include <ostream>
#include <string_view>

#include "dmsnav/bt/convert.hpp"

namespace dmsnav::bt {

/// What a node reports after a tick. SKIPPED (BT.CPP 4.x) means a precondition (`_skipIf`) or
/// the node itself decided not to run; parents treat it as "not there".
enum class NodeStatus { IDLE = 0, RUNNING = 1, SUCCESS = 2, FAILURE = 3, SKIPPED = 4 };

/// The kind of a node, as used in `<TreeNodesModel>` (Action, Condition, Control, ...).
enum class NodeType { UNDEFINED = 0, ACTION, CONDITION, CONTROL, DECORATOR, SUBTREE };

/// "IDLE", "RUNNING", "SUCCESS", "FAILURE", "SKIPPED".
std::string_view toString(NodeStatus status);
/// "Action", "Condition", "Control", "Decorator", "SubTree", "Undefined".
std::string_view toString(NodeType type);

/// SUCCESS or FAILURE.
constexpr bool isStatusCompleted(NodeStatus s) {
  return s == NodeStatus::SUCCESS || s == NodeStatus::FAILURE;
}
/// Neither IDLE nor SKIPPED (BT.CPP's isStatusActive).
constexpr bool isStatusActive(NodeStatus s) {
  return s != NodeStatus::IDLE && s != NodeStatus::SKIPPED;
}

std::ostream& operator<<(std::ostream& os, NodeStatus status);

/// Reads "IDLE", "RUNNING", "SUCCESS", "FAILURE", "SKIPPED" (or their numbers 0-4).
template <>
NodeStatus convertFromString<NodeStatus>(std::string_view text);

}  // namespace dmsnav::bt
