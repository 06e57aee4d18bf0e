#pragma once
/// The planner server (nav2_planner::PlannerServer): ComputePathToPose on the global costmap
/// with the planner named by planner_id, publishing the result on /plan. It is a lifecycle node
/// (/planner_server/change_state, /planner_server/get_state); while not active it refuses every
/// request with PlanError::kInactive, as Nav2's deactivated action server rejects goals.

#include <map>
#include <memory>
#include <optional>
#include <string>

#include "dmsnav/nav/costmap_node.hpp"
#include "dmsnav/nav/lifecycle.hpp"
#include "dmsnav/nav/navfn_planner.hpp"

namespace dmsnav::nav {

class PlannerServer {
 public:
  PlannerServer(const PlannerParams& params, Bus& bus, CostmapNode& global_costmap,
                const RobotState& robot);
  /// Plans from `start` (or the robot's pose in the map frame) to `goal` (map frame).
  PlanResult computePathToPose(const Pose2D& goal, const std::optional<Pose2D>& start,
                               const std::string& planner_id);
  /// Nav2's IsPathValid service: no pose of `path` (map frame) on a lethal cell.
  bool isPathValid(const std::vector<Pose2D>& path) const;
  Lifecycle& lifecycle() { return lifecycle_; }
  int plansComputed() const { return plans_; }
  /// The error of the last request (kNone after a success).
  PlanError lastError() const { return last_error_; }

 private:
  PlanResult plan(const Pose2D& goal, const std::optional<Pose2D>& start,
                  const std::string& planner_id);
  PlannerParams params_;
  Bus& bus_;
  CostmapNode& costmap_;
  const RobotState& robot_;
  Lifecycle lifecycle_;
  std::map<std::string, std::unique_ptr<NavfnPlanner>> planners_;
  int plans_{0};
  PlanError last_error_{PlanError::kNone};
};

/// A planned path as a nav_msgs/Path in `frame`.
msg::Path toPathMsg(const std::vector<Pose2D>& poses, Time stamp, const std::string& frame);
std::vector<Pose2D> fromPathMsg(const msg::Path& path);

}  // namespace dmsnav::nav
