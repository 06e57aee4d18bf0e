#include "dmsnav/nav/checkers.hpp"

#include <cmath>

namespace dmsnav::nav {

bool SimpleGoalChecker::isGoalReached(const Pose2D& query, const Pose2D& goal) {
  if (check_xy_) {
    const double dx = query.x - goal.x;
    const double dy = query.y - goal.y;
    if (dx * dx + dy * dy > params_.xy_goal_tolerance * params_.xy_goal_tolerance) return false;
    if (params_.stateful) check_xy_ = false;
  }
  return std::fabs(angleDiff(goal.theta, query.theta)) <= params_.yaw_goal_tolerance;
}

bool SimpleProgressChecker::check(const Pose2D& pose, Time now) {
  if (!baseline_set_ ||
      std::hypot(pose.x - baseline_.x, pose.y - baseline_.y) > params_.required_movement_radius) {
    baseline_ = pose;
    baseline_time_ = now;
    baseline_set_ = true;
    return true;
  }
  return (now - baseline_time_).seconds() <= params_.movement_time_allowance;
}

}  // namespace dmsnav::nav
