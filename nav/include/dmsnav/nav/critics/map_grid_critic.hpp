#pragma once
/// dwb_critics::MapGridCritic and its four children (Humble). A grid over the local costmap
/// holds, for every cell, the Manhattan distance in cells to the target cell it was reached from.
/// The spread is costmap_queue::CostmapQueue with manhattan = true, and Humble's
/// MapGridQueue::validCellToQueue accepts every cell, so it runs straight through obstacles: the
/// grid is the Manhattan distance to the nearest target (computed as an L1 distance transform,
/// see propagate()) and obstacles are BaseObstacle's business. A cell is unreachable only when the
/// critic had no target. PathDist and GoalDist have stop_on_failure: every pose is looked up, one
/// off the grid or on an unreachable cell makes the trajectory illegal. PathAlign and GoalAlign do
/// not: with aggregation "last" only the last pose is looked up.
///   PathDist:  targets are the plan's cells (nav_2d_utils::adjustPlanResolution) from the first
///              one on the costmap and not unknown to the first one that is not.
///   GoalDist:  the target is the last of those cells (the local goal).
///   PathAlign: PathDist scored at a point forward_point_distance ahead of the pose; off
///              (scale 0) within forward_point_distance of the goal.
///   GoalAlign: GoalDist with the plan's last pose moved forward_point_distance along the
///              direction from the robot to the goal, scored at the forward point.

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
  /// PathDist and PathAlign seed the same cells, so one may reuse the other's grid when that one
  /// was prepared in the same cycle (an optimisation; the grid is identical).
  void shareGridWith(const MapGridCritic* other) { share_from_ = other; }
  double unreachableScore() const { return unreachable_score_; }

 private:
  void resetGrid();
  void propagate();
  std::optional<double> scorePose(const Pose2D& pose) const;
  enum class Aggregation { kLast, kSum, kProduct };
  Kind kind_;
  Aggregation aggregation_{Aggregation::kLast};
  double forward_point_distance_{0.325};
  bool zero_scale_{false};
  bool stop_on_failure_{true};
  const Costmap2D* costmap_{nullptr};
  std::vector<double> values_;
  const std::vector<double>* grid_{&values_};  ///< values_ or the shared critic's
  const MapGridCritic* share_from_{nullptr};
  uint64_t prepared_cycle_{0};
  bool grid_ready_{false};
  double unreachable_score_{0.0};
};

/// nav_2d_utils::adjustPlanResolution (Humble), quirks included: gaps up to two cells are kept;
/// a longer gap of length d gets int((d - 2 resolution) / resolution) - 2 evenly spaced points.
std::vector<Pose2D> adjustPlanResolution(const std::vector<Pose2D>& plan, double resolution);

}  // namespace dmsnav::nav
