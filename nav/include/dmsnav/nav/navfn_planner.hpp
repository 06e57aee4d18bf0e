#pragma once
/// A NavFn-equivalent global planner (nav2_navfn_planner): costs become NavFn traversal costs
/// (50 + 0.8 * cost below 253, unknown 253 when allowed, else an obstacle), a wavefront spreads
/// the potential outward from the robot with NavFn's quadratic two-neighbour update, and the path
/// is followed down the interpolated potential gradient from the goal, then reversed. A goal
/// without potential is replaced by the reachable point nearest to it within `tolerance`
/// (Nav2's tolerance search). The last pose is the goal (with its heading); the others carry
/// yaw 0, as NavFn leaves them.

#include <optional>
#include <string>
#include <vector>

#include "dmsnav/core/geometry.hpp"
#include "dmsnav/nav/costmap_2d.hpp"
#include "dmsnav/nav/nav_params.hpp"

namespace dmsnav::nav {

enum class PlanError {
  kNone,
  kStartOutsideMap,
  kGoalOutsideMap,
  kNoValidPath,  ///< no reachable point within tolerance of the goal
  kInactive,     ///< the planner server is not active
  kUnknownPlanner,
};

const char* toString(PlanError error);

struct PlanResult {
  std::vector<Pose2D> path{};  ///< robot to goal, in the costmap's frame
  PlanError error{PlanError::kNone};
  bool ok() const { return error == PlanError::kNone; }
};

class NavfnPlanner {
 public:
  explicit NavfnPlanner(const NavfnParams& params) : params_(params) {}
  PlanResult makePlan(const Costmap2D& costmap, const Pose2D& start, const Pose2D& goal);
  /// The potential of the last plan at a cell (kPotHigh when unreached), for tests.
  float potentialAt(Cell cell) const;
  static constexpr float kPotHigh = 1.0e10F;

 private:
  void setCosts(const Costmap2D& costmap, Cell robot);
  void propagate(Cell robot, Cell goal);
  bool push(std::vector<int>& buffer, int n);
  void updateCell(int n);
  std::optional<std::vector<Vec2>> tracePath(Cell from, Cell robot) const;
  Vec2 gradientAt(int n) const;

  NavfnParams params_;
  int nx_{0};
  int ny_{0};
  std::vector<float> cost_;
  std::vector<float> potential_;
  // NavFn's priority blocks: the current one, the next one under the threshold, the overflow.
  std::vector<uint8_t> pending_;
  std::vector<int> cur_;
  std::vector<int> next_;
  std::vector<int> over_;
  float threshold_{0.0F};
};

}  // namespace dmsnav::nav
