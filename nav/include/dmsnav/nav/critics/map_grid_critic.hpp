#pragma once
/// dwb_critics::MapGridCritic and its four children. A grid over the local costmap holds, for
/// every cell, the distance in cells to the nearest target cell, spread by brushfire order
/// around obstacles (lethal, inscribed and unknown cells are obstacles; cells never reached are
/// unreachable). Scoring looks poses up in it; with stop_on_failure (DWB's default) any pose on
/// an obstacle or unreachable cell makes the trajectory illegal; aggregation "last" scores the
/// last pose.
///   PathDist:  targets are the plan's cells (plan interpolated to the costmap resolution).
///   GoalDist:  the target is the last plan pose inside the costmap (the local goal).
///   PathAlign: PathDist scored at a point forward_point_distance ahead of each pose; off
///              (scale 0) within forward_point_distance of the goal.
///   GoalAlign: GoalDist with every plan pose projected forward_point_distance along its yaw,
///              scored at the forward point; off near the goal like PathAlign.

#include <vector>

#include "dmsnav/nav/critics/trajectory_critic.hpp"

namespace dmsnav::nav {

class MapGridCritic : public TrajectoryCritic {
 public:
  enum class Kind { kPathDist, kGoalDist, kPathAlign, kGoalAlign };
  MapGridCritic(const CriticParams& params, Kind kind);
  /// dwb_critics::MapGridCritic::getScale: the configured scale times half the costmap
  /// resolution (grid values count cells), 0 while PathAlign / GoalAlign are switched off near
  /// the goal. With TurtleBot3's 0.05 m cells PathDist.scale 32 weighs 0.8 per cell.
  double scale() const override;
  bool prepare(const CriticData& data) override;
  std::optional<double> score(const Trajectory2D& trajectory) override;
  /// The grid value at a cell (tests).
  double valueAt(Cell cell) const;
  double obstacleScore() const { return obstacle_score_; }
  /// PathDist and PathAlign seed the same cells, so one may reuse the other's grid when that one
  /// was prepared in the same cycle (an optimisation; the grid is identical).
  void shareGridWith(const MapGridCritic* other) { share_from_ = other; }
  double unreachableScore() const { return unreachable_score_; }

 private:
  void resetGrid();
  void propagate(std::vector<Cell> seeds);
  std::optional<double> scorePose(const Pose2D& pose) const;
  enum class Aggregation { kLast, kSum, kProduct };
  Kind kind_;
  Aggregation aggregation_{Aggregation::kLast};
  double forward_point_distance_{0.325};
  bool zero_scale_{false};
  const Costmap2D* costmap_{nullptr};
  std::vector<double> values_;
  const std::vector<double>* grid_{&values_};  ///< values_ or the shared critic's
  const MapGridCritic* share_from_{nullptr};
  uint64_t prepared_cycle_{0};
  bool grid_ready_{false};
  struct QueuedCell {
    int x{0};
    int y{0};
    int sx{0};
    int sy{0};
  };
  std::vector<std::vector<QueuedCell>> bins_;  ///< reused bucket queue
  std::vector<uint8_t> seen_;
  double obstacle_score_{0.0};
  double unreachable_score_{0.0};
};

/// nav_2d_utils::adjustPlanResolution: inserts points so that no two are farther apart than
/// `resolution`.
std::vector<Pose2D> adjustPlanResolution(const std::vector<Pose2D>& plan, double resolution);

}  // namespace dmsnav::nav
