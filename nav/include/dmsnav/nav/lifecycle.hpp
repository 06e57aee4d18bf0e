#pragma once
/// A managed node's lifecycle (rclcpp_lifecycle's primary states and transitions) with the
/// /<node>/change_state and /<node>/get_state services of SPEC 6. A server that is not active
/// refuses its actions, as a deactivated Nav2 server's action server does.

#include <string>

#include "dmsnav/core/bus.hpp"
#include "dmsnav/core/messages.hpp"

namespace dmsnav::nav {

class Lifecycle {
 public:
  /// Starts active (the lifecycle manager brought the stack up) and advertises the services.
  Lifecycle(Bus& bus, const std::string& node_name);
  msg::LifecycleState state() const { return state_; }
  bool isActive() const { return state_ == msg::LifecycleState::kActive; }
  /// Applies a transition; false (state unchanged) when it is not valid from the current state.
  bool apply(msg::LifecycleTransition transition);
  /// How many transitions were applied (for tests and events).
  int transitions() const { return transitions_; }

 private:
  msg::LifecycleState state_{msg::LifecycleState::kActive};
  int transitions_{0};
};

const char* toString(msg::LifecycleState state);

}  // namespace dmsnav::nav
