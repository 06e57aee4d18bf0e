#include "dmsnav/bt/node_status.hpp"

namespace dmsnav::bt {

std::string_view toString(NodeStatus status) {
  switch (status) {
    case NodeStatus::IDLE:
      return "IDLE";
    case NodeStatus::RUNNING:
      return "RUNNING";
    case NodeStatus::SUCCESS:
      return "SUCCESS";
    case NodeStatus::FAILURE:
      return "FAILURE";
    case NodeStatus::SKIPPED:
      return "SKIPPED";
  }
  return "UNKNOWN";
}

std::string_view toString(NodeType type) {
  switch (type) {
    case NodeType::ACTION:
      return "Action";
    case NodeType::CONDITION:
      return "Condition";
    case NodeType::CONTROL:
      return "Control";
    case NodeType::DECORATOR:
      return "Decorator";
    case NodeType::SUBTREE:
      return "SubTree";
    case NodeType::UNDEFINED:
      break;
  }
  return "Undefined";
}

template <>
NodeStatus convertFromString<NodeStatus>(std::string_view text) {
  static constexpr NodeStatus kAll[] = {NodeStatus::IDLE, NodeStatus::RUNNING, NodeStatus::SUCCESS,
                                        NodeStatus::FAILURE, NodeStatus::SKIPPED};
  for (NodeStatus s : kAll) {
    if (text == toString(s)) return s;
  }
  const int number = convertFromString<int>(text);
  if (number < 0 || number > 4) detail::throwConversion(text, "a NodeStatus");
  return static_cast<NodeStatus>(number);
}

std::ostream& operator<<(std::ostream& os, NodeStatus status) { return os << toString(status); }

}  // namespace dmsnav::bt
