#pragma once
/// dwb_critics::RotateToGoalCritic. Once the robot has come within xy_goal_tolerance of the goal
/// (latched until reset), it must slow down: a trajectory not slower than the current speed is
/// illegal, others score speed^2 * slowing_factor + the yaw error at the trajectory's end. When it
/// has also slowed below trans_stopped_velocity (latched), only pure rotations are legal, scored
/// by the final yaw error. Far from the goal it scores 0.

#include "dmsnav/nav/critics/trajectory_critic.hpp"

namespace dmsnav::nav {

class RotateToGoalCritic : public TrajectoryCritic {
 public:
  RotateToGoalCritic(const CriticParams& params, double xy_goal_tolerance,
                     double trans_stopped_velocity);
  bool prepare(const CriticData& data) override;
  std::optional<double> score(const Trajectory2D& trajectory) override;
  void reset() override {
    in_window_ = false;
    rotating_ = false;
  }
  bool inWindow() const { return in_window_; }
  bool rotating() const { return rotating_; }

 private:
  double scoreRotation(const Trajectory2D& trajectory) const;
  double xy_goal_tolerance_sq_;
  double stopped_sq_;
  double slowing_factor_{5.0};
  double lookahead_time_{-1.0};
  bool in_window_{false};
  bool rotating_{false};
  double goal_yaw_{0.0};
  double current_xy_speed_sq_{0.0};
};

}  // namespace dmsnav::nav
