#include "dmsnav/nav/critics/base_obstacle_critic.hpp"

namespace dmsnav::nav {

std::optional<double> BaseObstacleCritic::score(const Trajectory2D& trajectory) {
  double total = 0.0;
  for (const auto& pose : trajectory.poses) {
    const auto cell = costmap_->worldToMap(pose.position());
    if (!cell) return std::nullopt;  // "Trajectory Goes Off Grid."
    const uint8_t cost = costmap_->cost(cell->x, cell->y);
    if (cost == msg::kLethalObstacle || cost == msg::kInscribedInflatedObstacle ||
        cost == msg::kNoInformation) {
      return std::nullopt;  // "Trajectory Hits Obstacle."
    }
    total = sum_scores_ ? total + cost : cost;
  }
  return total;
}

}  // namespace dmsnav::nav
