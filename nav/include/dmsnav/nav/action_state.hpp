#pragma once
/// The state of one in-process action (a Nav2 action server's goal handle).

namespace dmsnav::nav {

enum class ActionState { kIdle, kRunning, kSucceeded, kAborted, kCanceled };

inline bool isDone(ActionState s) {
  return s == ActionState::kSucceeded || s == ActionState::kAborted || s == ActionState::kCanceled;
}

}  // namespace dmsnav::nav
