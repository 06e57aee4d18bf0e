#include "dmsnav/nav/critics/base_obstacle_critic.hpp"

namespace dmsnav::nav {

std::optional<double> BaseObstacleCritic::score(const Trajectory2D& trajectory) {
  double total = 0.0;
  const auto& data = costmap_->data();
  for (std::size_t i = 0; i < trajectory.poses.size(); ++i) {
    const long cell = trajectoryCell(trajectory, i, *costmap_);
    if (cell < 0) return std::nullopt;  // "Trajectory Goes Off Grid."
    const uint8_t cost = data[static_cast<std::size_t>(cell)];
    if (cost == msg::kLethalObstacle || cost == msg::kInscribedInflatedObstacle ||
        cost == msg::kNoInformation) {
      return std::nullopt;  // "Trajectory Hits Obstacle."
    }
    total = sum_scores_ ? total + cost : cost;
  }
  return total;
}

}  // namespace dmsnav::nav
