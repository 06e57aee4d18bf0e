#include "dmsnav/nav/critics/oscillation_critic.hpp"

#include <cmath>

namespace dmsnav::nav {

OscillationCritic::OscillationCritic(const CriticParams& params) : TrajectoryCritic(params) {
  auto read = [&](const char* key, double& out) {
    if (auto it = params.values.find(key); it != params.values.end()) out = it->second;
  };
  read("oscillation_reset_dist", reset_dist_);
  read("oscillation_reset_angle", reset_angle_);
  read("oscillation_reset_time", reset_time_);
  read("x_only_threshold", x_only_threshold_);
}

bool OscillationCritic::Trend::update(double velocity) {
  bool flag_set = false;
  if (velocity < 0.0) {
    if (sign == 1) {
      negative_only = true;
      flag_set = true;
    }
    sign = -1;
  } else if (velocity > 0.0) {
    if (sign == -1) {
      positive_only = true;
      flag_set = true;
    }
    sign = 1;
  }
  return flag_set;
}

std::optional<double> OscillationCritic::score(const Trajectory2D& trajectory) {
  if (x_.isOscillating(trajectory.velocity.x) || y_.isOscillating(trajectory.velocity.y) ||
      theta_.isOscillating(trajectory.velocity.theta)) {
    return std::nullopt;  // "Trajectory is oscillating."
  }
  return 0.0;
}

bool OscillationCritic::resetAvailable(Time now) const {
  if (reset_dist_ >= 0.0) {
    const double dx = pose_.x - prev_stationary_.x;
    const double dy = pose_.y - prev_stationary_.y;
    if (dx * dx + dy * dy > reset_dist_ * reset_dist_) return true;
  }
  if (reset_angle_ >= 0.0 && std::fabs(pose_.theta - prev_stationary_.theta) > reset_angle_) {
    return true;
  }
  return reset_time_ >= 0.0 && (now - prev_reset_time_).seconds() > reset_time_;
}

void OscillationCritic::debrief(const Pose2D& cmd_vel, Time now) {
  bool flag_set = x_.update(cmd_vel.x);
  if (x_only_threshold_ < 0.0 || std::fabs(cmd_vel.x) <= x_only_threshold_) {
    flag_set = y_.update(cmd_vel.y) || flag_set;
    flag_set = theta_.update(cmd_vel.theta) || flag_set;
  }
  if (flag_set) {
    prev_stationary_ = pose_;
    prev_reset_time_ = now;
  }
  if ((x_.hasSignFlipped() || y_.hasSignFlipped() || theta_.hasSignFlipped()) &&
      resetAvailable(now)) {
    reset();
  }
}

void OscillationCritic::reset() {
  x_ = {};
  y_ = {};
  theta_ = {};
}

}  // namespace dmsnav::nav
