#pragma once
/// Nav2's behavior-tree nodes under Nav2's names and ports (nav2_behavior_tree, Humble):
/// controls PipelineSequence, RecoveryNode, RoundRobin; decorators RateController,
/// DistanceController, SpeedController, GoalUpdater, SingleTrigger, PathLongerOnApproach,
/// GoalUpdatedController; conditions GoalUpdated, GlobalUpdatedGoal, GoalReached, IsStuck,
/// IsBatteryLow, IsBatteryCharging, TransformAvailable, InitialPoseReceived, IsPathValid,
/// TimeExpired, DistanceTraveled, PathExpiringTimer; actions ComputePathToPose, FollowPath,
/// Spin, BackUp, DriveOnHeading, Wait, ClearEntireCostmap, ClearCostmapExceptRegion,
/// ClearCostmapAroundRobot, TruncatePath, PlannerSelector, ControllerSelector,
/// GoalCheckerSelector, CancelControl, CancelSpin, CancelBackUp, CancelWait,
/// CancelDriveOnHeading. Nav2's asynchronous action nodes (BtActionNode) are stateful nodes
/// talking to the in-process servers; see docs/nav.md for the timing differences.

#include <map>
#include <string>

#include "dmsnav/bt/factory.hpp"
#include "dmsnav/core/bus.hpp"
#include "dmsnav/core/messages.hpp"

namespace dmsnav::nav {

class RobotState;
class PlannerServer;
class ControllerServer;
class BehaviorServer;

/// What the nodes talk to. Every pointer must outlive the trees built with it.
struct NavNodeContext {
  Bus* bus{nullptr};
  const RobotState* robot{nullptr};
  PlannerServer* planner{nullptr};
  ControllerServer* controller{nullptr};
  BehaviorServer* behaviors{nullptr};
  /// Recovery counts (clear_costmap is counted here; behaviors by the behavior server).
  std::map<std::string, int>* recovery_counts{nullptr};
  /// bt_navigator's goal_reached_tol (m).
  double goal_reached_tol{0.25};
};

/// Registers every implemented node. With a null context the models are registered for
/// validation (the CLI checks trees against the real port lists); creating a tree then fails.
void registerNavNodes(bt::BtFactory& factory, NavNodeContext* context = nullptr);

}  // namespace dmsnav::nav

namespace dmsnav::bt {
/// "x;y;theta" (map frame) or Nav2's "stamp;frame;x;y;z;qx;qy;qz;qw".
template <>
msg::PoseStamped convertFromString<msg::PoseStamped>(std::string_view text);
}  // namespace dmsnav::bt
