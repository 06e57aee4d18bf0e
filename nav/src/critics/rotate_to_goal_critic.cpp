#include "dmsnav/nav/critics/rotate_to_goal_critic.hpp"

#include <cmath>

namespace dmsnav::nav {

RotateToGoalCritic::RotateToGoalCritic(const CriticParams& params, double xy_goal_tolerance,
                                       double trans_stopped_velocity)
    : TrajectoryCritic(params),
      xy_goal_tolerance_sq_(xy_goal_tolerance * xy_goal_tolerance),
      stopped_sq_(trans_stopped_velocity * trans_stopped_velocity) {
  if (auto it = params.values.find("slowing_factor"); it != params.values.end()) {
    slowing_factor_ = it->second;
  }
  if (auto it = params.values.find("lookahead_time"); it != params.values.end()) {
    lookahead_time_ = it->second;
  }
}

bool RotateToGoalCritic::prepare(const CriticData& data) {
  const double dx = data.pose.x - data.goal.x;
  const double dy = data.pose.y - data.goal.y;
  in_window_ = in_window_ || dx * dx + dy * dy <= xy_goal_tolerance_sq_;
  current_xy_speed_sq_ = data.velocity.x * data.velocity.x + data.velocity.y * data.velocity.y;
  rotating_ = rotating_ || (in_window_ && current_xy_speed_sq_ <= stopped_sq_);
  goal_yaw_ = data.goal.theta;
  return true;
}

double RotateToGoalCritic::scoreRotation(const Trajectory2D& trajectory) const {
  double end_yaw = trajectory.poses.back().theta;
  if (lookahead_time_ >= 0.0) {
    // Project the last pose on at the commanded velocity (DWB's projectPose).
    end_yaw = trajectory.poses.back().theta + trajectory.velocity.theta * lookahead_time_;
  }
  return std::fabs(angleDiff(goal_yaw_, end_yaw));
}

std::optional<double> RotateToGoalCritic::score(const Trajectory2D& trajectory) {
  if (!in_window_) return 0.0;
  if (trajectory.poses.empty()) return std::nullopt;
  if (!rotating_) {
    const double speed_sq = trajectory.velocity.x * trajectory.velocity.x +
                            trajectory.velocity.y * trajectory.velocity.y;
    if (speed_sq >= current_xy_speed_sq_) return std::nullopt;  // "Not slowing down near goal."
    return speed_sq * slowing_factor_ + scoreRotation(trajectory);
  }
  if (std::fabs(trajectory.velocity.x) > 0 || std::fabs(trajectory.velocity.y) > 0) {
    return std::nullopt;  // "Nonrotation command near goal."
  }
  return scoreRotation(trajectory);
}

}  // namespace dmsnav::nav
