#include <stdexcept>

#include "bt_nodes/nav_nodes_internal.hpp"

namespace dmsnav::nav {

namespace detail {

NavNodeContext& requireContext(NavNodeContext* context, const std::string& node) {
  if (context == nullptr) {
    throw std::logic_error("nav BT node '" + node +
                           "' needs a running stack (registerNavNodes was called without one)");
  }
  return *context;
}

}  // namespace detail

void registerNavNodes(bt::BtFactory& factory, NavNodeContext* context) {
  detail::registerControlNodes(factory);
  detail::registerDecoratorNodes(factory, context);
  detail::registerConditionNodes(factory, context);
  detail::registerActionNodes(factory, context);
}

}  // namespace dmsnav::nav

namespace dmsnav::bt {

template <>
msg::PoseStamped convertFromString<msg::PoseStamped>(std::string_view text) {
  const auto parts = splitString(text, ';');
  msg::PoseStamped out;
  out.header.frame_id = "map";
  if (parts.size() == 3) {
    out.pose =
        msg::toPose(Pose2D{convertFromString<double>(parts[0]), convertFromString<double>(parts[1]),
                           convertFromString<double>(parts[2])});
    return out;
  }
  if (parts.size() == 9) {
    out.header.stamp = Time{convertFromString<int64_t>(parts[0])};
    out.header.frame_id = std::string(trimBlanks(parts[1]));
    out.pose.position = {convertFromString<double>(parts[2]), convertFromString<double>(parts[3]),
                         convertFromString<double>(parts[4])};
    out.pose.orientation = {
        convertFromString<double>(parts[5]), convertFromString<double>(parts[6]),
        convertFromString<double>(parts[7]), convertFromString<double>(parts[8])};
    return out;
  }
  throw ConversionError("expected a pose 'x;y;theta' or 'stamp;frame;x;y;z;qx;qy;qz;qw', got '" +
                        std::string(text) + "'");
}

}  // namespace dmsnav::bt
