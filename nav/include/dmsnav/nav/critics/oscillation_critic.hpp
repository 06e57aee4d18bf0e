#pragma once
/// dwb_critics::OscillationCritic: after the sign of the commanded x (or, when nearly still in x,
/// theta) velocity flipped, commands with the original sign are illegal until the robot has
/// moved oscillation_reset_dist, turned oscillation_reset_angle or waited oscillation_reset_time
/// (if >= 0) since the flip. Scores 0 otherwise.

#include "dmsnav/nav/critics/trajectory_critic.hpp"

namespace dmsnav::nav {

class OscillationCritic : public TrajectoryCritic {
 public:
  explicit OscillationCritic(const CriticParams& params);
  bool prepare(const CriticData& data) override {
    pose_ = data.pose;
    return true;
  }
  std::optional<double> score(const Trajectory2D& trajectory) override;
  void debrief(const Pose2D& cmd_vel, Time now) override;
  void reset() override;

 private:
  /// DWB's CommandTrend: the sign history of one velocity component.
  struct Trend {
    int sign{0};
    bool positive_only{false};
    bool negative_only{false};
    bool update(double velocity);
    bool isOscillating(double velocity) const {
      return (positive_only && velocity < 0.0) || (negative_only && velocity > 0.0);
    }
    bool hasSignFlipped() const { return positive_only || negative_only; }
  };
  bool resetAvailable(Time now) const;
  double reset_dist_{0.05};
  double reset_angle_{0.2};
  double reset_time_{-1.0};
  double x_only_threshold_{0.05};
  Trend x_{}, y_{}, theta_{};
  Pose2D pose_{};
  Pose2D prev_stationary_{};
  Time prev_reset_time_{};
};

}  // namespace dmsnav::nav
