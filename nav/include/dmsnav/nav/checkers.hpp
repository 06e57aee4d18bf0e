#pragma once
/// nav2_controller's SimpleGoalChecker and SimpleProgressChecker.

#include "dmsnav/core/geometry.hpp"
#include "dmsnav/core/time.hpp"
#include "dmsnav/nav/nav_params.hpp"

namespace dmsnav::nav {

/// Goal reached when within xy_goal_tolerance and, then, within yaw_goal_tolerance. Stateful:
/// once the position was inside, only the yaw is checked until reset().
class SimpleGoalChecker {
 public:
  explicit SimpleGoalChecker(const GoalCheckerParams& params) : params_(params) {}
  bool isGoalReached(const Pose2D& query, const Pose2D& goal);
  void reset() { check_xy_ = true; }
  const GoalCheckerParams& params() const { return params_; }

 private:
  GoalCheckerParams params_;
  bool check_xy_{true};
};

/// Fails when the robot has not moved required_movement_radius from the baseline pose within
/// movement_time_allowance; moving that far resets the baseline.
class SimpleProgressChecker {
 public:
  explicit SimpleProgressChecker(const ProgressCheckerParams& params) : params_(params) {}
  bool check(const Pose2D& pose, Time now);
  void reset() { baseline_set_ = false; }

 private:
  ProgressCheckerParams params_;
  bool baseline_set_{false};
  Pose2D baseline_{};
  Time baseline_time_{};
};

}  // namespace dmsnav::nav
