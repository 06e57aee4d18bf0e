#pragma once
/// The BT navigator (nav2_bt_navigator's NavigateToPose): a goal goes on the blackboard under
/// goal_blackboard_id and the tree is ticked every bt_loop_duration of simulated time until it
/// succeeds (goal reached) or fails (aborted). A new goal while running preempts (the blackboard
/// goal is replaced and the tree keeps running, as Nav2's onPreempt); cancel halts the tree.
/// Results go out as events of type "goal_result" on /dmsnav/events.

#include <filesystem>
#include <memory>
#include <string>

#include "dmsnav/bt/factory.hpp"
#include "dmsnav/core/executor.hpp"
#include "dmsnav/nav/nav_bt_nodes.hpp"
#include "dmsnav/nav/nav_params.hpp"
#include "dmsnav/nav/nav_stack.hpp"

namespace dmsnav::nav {

/// The text of trees/navigate_to_pose.xml (Nav2 Humble's default navigate-to-pose tree).
extern const char* const kDefaultNavigateToPoseTree;

class BtNavigator : public Component {
 public:
  /// `tree_file` empty = the default tree. Throws InputError for a bad tree file.
  BtNavigator(const NavigatorParams& params, const std::filesystem::path& tree_file, Bus& bus,
              const NavNodeContext& context);
  std::string_view name() const override { return "bt_navigator"; }
  Duration period() const override { return period_; }
  void tick(Time now) override;

  void navigateToPose(const Pose2D& goal);
  void cancel();
  NavStatus status() const { return status_; }
  const std::string& abortReason() const { return abort_reason_; }
  /// Feedback: time since the goal was accepted.
  Duration navigationTime() const;
  bt::Tree& tree() { return tree_; }

 private:
  void finish(NavStatus status, const std::string& reason);
  std::string failureReason() const;
  NavigatorParams params_;
  Bus& bus_;
  NavNodeContext context_;
  Duration period_;
  bt::BtFactory factory_;
  bt::Tree tree_;
  NavStatus status_{NavStatus::kIdle};
  std::string abort_reason_;
  Time start_time_{};
};

}  // namespace dmsnav::nav
