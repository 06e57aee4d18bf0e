#pragma once
/// DWB's critic interface (dwb_core::TrajectoryCritic) with the MPPI-style data struct handed in
/// (STYLE 6). score() returns nothing for an illegal trajectory (where DWB throws
/// IllegalTrajectoryException): a miss, not an error.

#include <optional>
#include <string>
#include <vector>

#include "dmsnav/core/geometry.hpp"
#include "dmsnav/core/time.hpp"
#include "dmsnav/nav/costmap_2d.hpp"
#include "dmsnav/nav/nav_params.hpp"

namespace dmsnav::nav {

/// One simulated trajectory: the commanded velocity (x, y, theta in the base frame) and the
/// poses in the local costmap frame, the first being the robot's pose.
struct Trajectory2D {
  Pose2D velocity{};
  std::vector<Pose2D> poses{};
  /// Costmap index of each pose (-1 off the grid), filled once by the controller so critics
  /// looking up the same poses do not repeat the conversion; empty = critics convert themselves.
  std::vector<long> cells{};
  /// With `cells` filled: whether every one of them is on the grid.
  bool all_on_grid{false};
  /// With `cells` filled: cos and sin of the last pose's heading, as the generator carried them
  /// (the align critics' forward point).
  double end_cos{1.0};
  double end_sin{0.0};
};

/// The costmap index of pose `i` of `t` (-1 off the grid), from the cache when it is filled.
inline long trajectoryCell(const Trajectory2D& t, std::size_t i, const Costmap2D& costmap) {
  return t.cells.size() == t.poses.size() ? t.cells[i]
                                          : costmap.worldToIndex(t.poses[i].position());
}

/// What every critic sees when a cycle starts.
struct CriticData {
  const Costmap2D* costmap{nullptr};
  Pose2D pose{};                             ///< robot, costmap frame
  Pose2D velocity{};                         ///< current base-frame velocity (x, y, theta)
  Pose2D goal{};                             ///< last pose of the global plan, costmap frame
  const std::vector<Pose2D>* plan{nullptr};  ///< transformed (pruned) plan, costmap frame
  Time now{};
  uint64_t cycle{0};  ///< increases every controller cycle
};

class TrajectoryCritic {
 public:
  explicit TrajectoryCritic(const CriticParams& params)
      : name_(params.name), scale_(params.scale) {}
  virtual ~TrajectoryCritic() = default;
  const std::string& name() const { return name_; }
  /// The weight of this critic this cycle (some critics switch themselves off near the goal).
  virtual double scale() const { return scale_; }
  /// Called once per cycle before scoring; false when the critic could not prepare (DWB warns
  /// and scores with what it has).
  virtual bool prepare(const CriticData& data) = 0;
  /// The raw score (lower is better), or nothing for an illegal trajectory.
  virtual std::optional<double> score(const Trajectory2D& trajectory) = 0;
  /// The chosen command, after scoring.
  virtual void debrief(const Pose2D& /*cmd_vel*/, Time /*now*/) {}
  /// A new plan arrived (DWB's setPlan resets every critic).
  virtual void reset() {}

 private:
  std::string name_;
  double scale_{1.0};
};

}  // namespace dmsnav::nav
