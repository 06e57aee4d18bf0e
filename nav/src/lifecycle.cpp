#include "dmsnav/nav/lifecycle.hpp"

namespace dmsnav::nav {

using msg::LifecycleState;
using msg::LifecycleTransition;

Lifecycle::Lifecycle(Bus& bus, const std::string& node_name) {
  bus.advertiseService<msg::ChangeStateRequest, msg::ChangeStateResponse>(
      "/" + node_name + "/change_state", [this](const msg::ChangeStateRequest& r) {
        return msg::ChangeStateResponse{apply(r.transition)};
      });
  bus.advertiseService<msg::GetStateRequest, msg::GetStateResponse>(
      "/" + node_name + "/get_state",
      [this](const msg::GetStateRequest&) { return msg::GetStateResponse{state_}; });
}

bool Lifecycle::apply(LifecycleTransition transition) {
  LifecycleState next = state_;
  switch (transition) {
    case LifecycleTransition::kConfigure:
      if (state_ == LifecycleState::kUnconfigured) next = LifecycleState::kInactive;
      break;
    case LifecycleTransition::kActivate:
      if (state_ == LifecycleState::kInactive) next = LifecycleState::kActive;
      break;
    case LifecycleTransition::kDeactivate:
      if (state_ == LifecycleState::kActive) next = LifecycleState::kInactive;
      break;
    case LifecycleTransition::kCleanup:
      if (state_ == LifecycleState::kInactive) next = LifecycleState::kUnconfigured;
      break;
    case LifecycleTransition::kShutdown:
      if (state_ != LifecycleState::kFinalized) next = LifecycleState::kFinalized;
      break;
  }
  if (next == state_) return false;
  state_ = next;
  ++transitions_;
  return true;
}

const char* toString(LifecycleState state) {
  switch (state) {
    case LifecycleState::kUnconfigured:
      return "unconfigured";
    case LifecycleState::kInactive:
      return "inactive";
    case LifecycleState::kActive:
      return "active";
    case LifecycleState::kFinalized:
      return "finalized";
  }
  return "?";
}

}  // namespace dmsnav::nav
