#include "dmsnav/nav/dwb_controller.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "dmsnav/core/random.hpp"
#include "dmsnav/nav/critics/base_obstacle_critic.hpp"
#include "dmsnav/nav/critics/map_grid_critic.hpp"
#include "dmsnav/nav/critics/oscillation_critic.hpp"
#include "dmsnav/nav/critics/rotate_to_goal_critic.hpp"
#include "dmsnav/nav/nav_params.hpp"

namespace dmsnav::nav {
namespace {

DwbParams defaultDwb() { return loadNavParams({}).controller.controllers.at("FollowPath"); }

Costmap2D freeCostmap() { return Costmap2D(60, 60, 0.05, {-1.5, -1.5}, msg::kFreeSpace); }

std::vector<Pose2D> straightPlan(double length, double y = 0.0) {
  std::vector<Pose2D> plan;
  for (double x = 0.0; x <= length + 1e-9; x += 0.025) plan.push_back({x, y, 0.0});
  return plan;
}

TEST(DwbController, WindowSpansWhatIsReachableWithinSimTime) {
  // dwb_plugins' StandardTrajectoryGenerator::startNewIteration passes sim_time (1.7 s) to the
  // velocity iterator as the acceleration time, so from rest the window is the whole range:
  // vx in [0, 0.26] (2.5 m/s^2 * 1.7 s > 0.26), vtheta in [-1, 1] (3.2 rad/s^2 * 1.7 s > 1).
  DwbController dwb(defaultDwb());
  const auto samples = dwb.velocitySamples({0.0, 0.0, 0.0});
  // 20 x 20 plus the iterator's exact zero in theta, minus the (0, 0) sample that
  // isValidSpeed rejects.
  EXPECT_EQ(samples.size(), 20u * 21u - 1u);
  double max_x = 0.0, max_theta = 0.0, min_theta = 0.0;
  for (const auto& s : samples) {
    EXPECT_GE(s.x, 0.0);
    EXPECT_DOUBLE_EQ(s.y, 0.0);
    max_x = std::max(max_x, s.x);
    max_theta = std::max(max_theta, s.theta);
    min_theta = std::min(min_theta, s.theta);
  }
  EXPECT_NEAR(max_x, 0.26, 1e-9);
  EXPECT_NEAR(max_theta, 1.0, 1e-9);
  EXPECT_NEAR(min_theta, -1.0, 1e-9);
}

TEST(DwbController, WindowIsLimitedByAccelerationOverSimTime) {
  DwbParams p = defaultDwb();
  p.acc_lim_theta = 0.1;  // reaches only 0.17 rad/s in 1.7 s
  p.decel_lim_theta = -0.1;
  DwbController dwb(p);
  for (const auto& s : dwb.velocitySamples({0.26, 0.0, 0.5})) {
    EXPECT_LE(s.x, 0.26 + 1e-9);
    EXPECT_LE(s.theta, 0.5 + 0.17 + 1e-9);
    EXPECT_GE(s.theta, 0.5 - 0.17 - 1e-9);
  }
}

TEST(DwbController, TrajectoryIntegratesTheCommandOverSimTime) {
  DwbController dwb(defaultDwb());
  const Trajectory2D t = dwb.generateTrajectory({0, 0, 0}, {0.2, 0, 0}, {0.2, 0, 0});
  EXPECT_NEAR(t.poses.back().x, 0.2 * 1.7, 1e-9);
  // The start, ceil(0.34 / 0.05) steps, and the last pose again (include_last_point).
  EXPECT_EQ(t.poses.size(), 1u + 7u + 1u);
  const Trajectory2D turn = dwb.generateTrajectory({0, 0, 0}, {0, 0, 0.5}, {0, 0, 0.5});
  EXPECT_NEAR(turn.poses.back().theta, 0.85, 1e-9);
  EXPECT_EQ(turn.poses.size(), 1u + 34u + 1u);  // ceil(0.85 / 0.025)
}

TEST(DwbController, DrivesForwardAlongAStraightPlan) {
  DwbController dwb(defaultDwb());
  dwb.setPlan(straightPlan(3.0));
  const Costmap2D m = freeCostmap();
  const ControlResult r = dwb.computeVelocityCommands(m, {0, 0, 0}, {0.2, 0, 0}, {}, {});
  ASSERT_TRUE(r.cmd_vel);
  EXPECT_GT(r.cmd_vel->x, 0.15);
  EXPECT_LT(std::fabs(r.cmd_vel->theta), 0.05);
}

TEST(DwbController, TurnsTowardsAPlanOnItsLeft) {
  DwbController dwb(defaultDwb());
  std::vector<Pose2D> plan;
  for (double y = 0.0; y <= 2.0; y += 0.025) plan.push_back({0.0, y, 0.0});
  dwb.setPlan(plan);
  const ControlResult r = dwb.computeVelocityCommands(freeCostmap(), {0, 0, 0}, {0, 0, 0}, {}, {});
  ASSERT_TRUE(r.cmd_vel);
  EXPECT_GT(r.cmd_vel->theta, 0.0);
}

TEST(DwbController, BoxedInOnlyTrajectoriesInsideTheBoxAreLegal) {
  // Every trajectory leaving the 3 x 3 free box hits an obstacle (BaseObstacle); the map-grid
  // critics do not mind walls (Humble), so turns in place and creeping within the box stay legal.
  DwbController dwb(defaultDwb());
  dwb.setPlan(straightPlan(3.0));
  Costmap2D m = freeCostmap();
  for (int y = 0; y < 60; ++y) {
    for (int x = 0; x < 60; ++x) {
      if (std::abs(x - 30) > 1 || std::abs(y - 30) > 1) m.setCost(x, y, msg::kLethalObstacle);
    }
  }
  const ControlResult r = dwb.computeVelocityCommands(m, {0, 0, 0}, {0.0, 0, 0}, {}, {});
  ASSERT_TRUE(r.cmd_vel);
  EXPECT_GE(r.legal, 19);  // at least the 20 rotation samples without the zero twist
  EXPECT_GT(r.illegal, 300);
  for (const Pose2D& p : r.best.poses) {
    const Cell c = *m.worldToMap(p.position());
    EXPECT_LE(std::abs(c.x - 30), 1);
    EXPECT_LE(std::abs(c.y - 30), 1);
  }
}

TEST(DwbController, NoLegalTrajectoryFromInsideAnObstacle) {
  // The start pose is part of every trajectory, so BaseObstacle rejects them all.
  DwbController dwb(defaultDwb());
  dwb.setPlan(straightPlan(3.0));
  Costmap2D m = freeCostmap();
  for (int y = 0; y < 60; ++y) {
    for (int x = 0; x < 60; ++x) {
      if (std::abs(x - 30) <= 1 && std::abs(y - 30) <= 1) m.setCost(x, y, msg::kLethalObstacle);
    }
  }
  const ControlResult r = dwb.computeVelocityCommands(m, {0, 0, 0}, {0.2, 0, 0}, {}, {});
  EXPECT_FALSE(r.cmd_vel);
  EXPECT_EQ(r.error, ControlError::kNoLegalTrajectory);
  EXPECT_EQ(r.legal, 0);
}

TEST(DwbController, EmptyTransformedPlanIsAnError) {
  DwbController dwb(defaultDwb());
  dwb.setPlan(straightPlan(1.0, 10.0));  // far outside the local costmap
  const ControlResult r = dwb.computeVelocityCommands(freeCostmap(), {0, 0, 0}, {0, 0, 0}, {}, {});
  EXPECT_EQ(r.error, ControlError::kEmptyPlan);
}

TEST(DwbController, PlanIsPrunedBehindTheRobot) {
  DwbController dwb(defaultDwb());
  std::vector<Pose2D> plan;
  for (double x = -3.0; x <= 3.0; x += 0.025) plan.push_back({x, 0.0, 0.0});
  dwb.setPlan(plan);
  dwb.computeVelocityCommands(freeCostmap(), {0, 0, 0}, {0, 0, 0}, {}, {});
  EXPECT_GT(dwb.plan().front().x, -1.5 - 1e-6);
  for (const auto& p : dwb.transformedPlan()) EXPECT_LE(std::fabs(p.x), 1.5 + 1e-6);
}

CriticParams critic(const std::string& name, double scale = 1.0) {
  CriticParams c;
  c.name = name;
  c.scale = scale;
  return c;
}

TEST(BaseObstacleCritic, LethalOrInscribedCellsAreIllegal) {
  Costmap2D m = freeCostmap();
  m.setCost(40, 30, msg::kInscribedInflatedObstacle);
  m.setCost(35, 30, 100);
  BaseObstacleCritic c(critic("BaseObstacle"));
  c.prepare({&m});
  Trajectory2D through{{}, {{0.0, 0.0, 0}, {0.52, 0.02, 0}}};
  EXPECT_FALSE(c.score(through));
  Trajectory2D near{{}, {{0.0, 0.0, 0}, {0.27, 0.02, 0}}};
  EXPECT_EQ(c.score(near).value(), 100.0);  // the last pose's cost
  Trajectory2D off{{}, {{0.0, 0.0, 0}, {5.0, 0.0, 0}}};
  EXPECT_FALSE(c.score(off));
}

TEST(MapGridCritic, PathDistIsManhattanCellsToThePath) {
  const Costmap2D m = freeCostmap();
  const auto plan = straightPlan(1.4);
  MapGridCritic c(critic("PathDist"), MapGridCritic::Kind::kPathDist);
  ASSERT_TRUE(c.prepare({&m, {}, {}, {1.4, 0, 0}, &plan}));
  EXPECT_EQ(c.valueAt(*m.worldToMap({0.5, 0.0})), 0.0);
  EXPECT_EQ(c.valueAt(*m.worldToMap({0.5, 0.26})), 5.0);
  Trajectory2D t{{}, {{0, 0, 0}, {0.5, 0.26, 0}}};
  EXPECT_EQ(c.score(t).value(), 5.0);
}

TEST(MapGridCritic, GoalDistSeedsTheLastPlanPoseOnTheCostmap) {
  const Costmap2D m = freeCostmap();
  const auto plan = straightPlan(3.0);  // leaves the 3 m window at x = 1.5
  MapGridCritic c(critic("GoalDist"), MapGridCritic::Kind::kGoalDist);
  ASSERT_TRUE(c.prepare({&m, {}, {}, {3.0, 0, 0}, &plan}));
  const Cell edge = *m.worldToMap({1.49, 0.0});
  EXPECT_EQ(c.valueAt(edge), 0.0);
  EXPECT_EQ(c.valueAt(*m.worldToMap({0.0, 0.0})), 29.0);
}

TEST(MapGridCritic, DistancesRunStraightThroughWalls) {
  // Humble's MapGridQueue::validCellToQueue accepts every cell: the grid is the Manhattan
  // distance to the target as if there were no obstacles (obstacles are BaseObstacle's job).
  Costmap2D m = freeCostmap();
  for (int y = 0; y < 60; ++y) m.setCost(40, y, msg::kLethalObstacle);  // a wall at x = 0.5 m
  const auto plan = straightPlan(1.4);                                  // crosses the wall
  MapGridCritic c(critic("GoalDist"), MapGridCritic::Kind::kGoalDist);
  ASSERT_TRUE(c.prepare({&m, {}, {}, {1.4, 0, 0}, &plan}));
  const Cell goal = *m.worldToMap({1.4, 0.0});
  const Cell here = *m.worldToMap({0.0, 0.0});
  EXPECT_EQ(c.valueAt(here), std::abs(goal.x - here.x));
  EXPECT_EQ(c.valueAt({40, 30}), std::abs(goal.x - 40));  // the wall cell has a distance too
  Trajectory2D through{{}, {{0, 0, 0}, {0.5, 0.0, 0}, {1.0, 0.0, 0}}};
  EXPECT_TRUE(c.score(through));  // legal for GoalDist; BaseObstacle would reject it
}

/// Humble's costmap_queue spread, literally: MapBasedQueue bins by Manhattan distance to the
/// source (std::map of vectors, back() of the lowest bin first), CostmapQueue::enqueueCell
/// claiming a cell when first queued, getNextCell queueing x-1, y-1, x+1, y+1, and
/// MapGridCritic::propogateManhattanDistances writing |dx| + |dy| to the claiming source.
std::vector<double> costmapQueueSpread(int sx, int sy, const std::vector<Cell>& seeds) {
  struct Item {
    int x, y, src_x, src_y;
  };
  std::map<int, std::vector<Item>> bins;
  std::vector<uint8_t> seen(static_cast<std::size_t>(sx) * sy, 0);
  std::vector<double> values(seen.size(), -1.0);
  auto enqueue = [&](int x, int y, int src_x, int src_y) {
    const std::size_t i = static_cast<std::size_t>(y) * sx + x;
    if (seen[i]) return;
    seen[i] = 1;
    bins[std::abs(x - src_x) + std::abs(y - src_y)].push_back({x, y, src_x, src_y});
  };
  for (const Cell& c : seeds) enqueue(c.x, c.y, c.x, c.y);
  while (!bins.empty()) {
    auto lowest = bins.begin();
    const Item it = lowest->second.back();
    lowest->second.pop_back();
    if (lowest->second.empty()) bins.erase(lowest);
    if (it.x > 0) enqueue(it.x - 1, it.y, it.src_x, it.src_y);
    if (it.y > 0) enqueue(it.x, it.y - 1, it.src_x, it.src_y);
    if (it.x < sx - 1) enqueue(it.x + 1, it.y, it.src_x, it.src_y);
    if (it.y < sy - 1) enqueue(it.x, it.y + 1, it.src_x, it.src_y);
    values[static_cast<std::size_t>(it.y) * sx + it.x] =
        std::abs(it.src_x - it.x) + std::abs(it.src_y - it.y);
  }
  return values;
}

TEST(MapGridCritic, PathGridEqualsCostmapQueueSpread) {
  // The critic computes the grid as an L1 distance transform; it must equal Humble's queue
  // spread cell for cell, for winding plans of every kind (seeded, so the test is fixed).
  const Costmap2D m = freeCostmap();
  Rng rng(17);
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<Pose2D> plan;
    Pose2D p{rng.uniform(-1.4, 1.4), rng.uniform(-1.4, 1.4), 0.0};
    const int n = 1 + static_cast<int>(rng.index(120));
    double heading = rng.uniform(-kPi, kPi);
    for (int i = 0; i < n; ++i) {
      plan.push_back(p);
      heading += rng.uniform(-0.6, 0.6);
      p.x += 0.05 * std::cos(heading);
      p.y += 0.05 * std::sin(heading);
    }
    MapGridCritic c(critic("PathDist"), MapGridCritic::Kind::kPathDist);
    ASSERT_TRUE(c.prepare({&m, plan.front(), {}, plan.back(), &plan, {}, 1}));
    std::vector<Cell> seeds;
    for (const Pose2D& q : adjustPlanResolution(plan, m.resolution())) {
      const auto cell = m.worldToMap(q.position());
      if (cell) {
        seeds.push_back(*cell);
      } else if (!seeds.empty()) {
        break;
      }
    }
    const std::vector<double> reference = costmapQueueSpread(m.sizeX(), m.sizeY(), seeds);
    for (int y = 0; y < m.sizeY(); ++y) {
      for (int x = 0; x < m.sizeX(); ++x) {
        ASSERT_EQ(c.valueAt({x, y}), reference[m.index(x, y)])
            << "trial " << trial << " cell " << x << ", " << y;
      }
    }
  }
}

TEST(MapGridCritic, GoalAlignMovesOnlyTheLastPoseTowardsTheGoal) {
  // GoalAlignCritic::prepare shifts the plan's last pose forward_point_distance along the
  // direction from the robot to the goal and scores the point ahead of the trajectory's end.
  const Costmap2D m = freeCostmap();
  const std::vector<Pose2D> plan{{0.0, 0.0, 0.0}, {0.5, 0.0, 1.5}};  // last yaw points sideways
  CriticParams p = critic("GoalAlign", 24.0);
  p.values["forward_point_distance"] = 0.5;
  MapGridCritic c(p, MapGridCritic::Kind::kGoalAlign);
  ASSERT_TRUE(c.prepare({&m, {0.0, 0.0, 0.0}, {}, {0.5, 0.0, 1.5}, &plan}));
  EXPECT_EQ(c.valueAt(*m.worldToMap({1.0, 0.0})), 0.0);        // 0.5 m on along x, not along yaw
  Trajectory2D ahead{{}, {{0.0, 0.0, 0.0}, {0.5, 0.0, 0.0}}};  // its forward point is the target
  EXPECT_EQ(c.score(ahead).value(), 0.0);
}

TEST(MapGridCritic, AlignCriticsSwitchOffNearTheGoal) {
  const Costmap2D m = freeCostmap();
  const auto plan = straightPlan(1.0);
  CriticParams p = critic("PathAlign", 32.0);
  p.values["forward_point_distance"] = 0.1;
  MapGridCritic c(p, MapGridCritic::Kind::kPathAlign);
  c.prepare({&m, {0.95, 0, 0}, {}, {1.0, 0, 0}, &plan});
  EXPECT_EQ(c.scale(), 0.0);
  c.prepare({&m, {0.0, 0, 0}, {}, {1.0, 0, 0}, &plan});
  // MapGridCritic::getScale: scale * resolution / 2 (grid values count cells).
  EXPECT_DOUBLE_EQ(c.scale(), 32.0 * 0.05 * 0.5);
}

TEST(MapGridCritic, ScaleIsHalfTheResolutionTimesTheConfiguredScale) {
  // dwb_critics weigh every map-grid critic (PathDist, GoalDist, PathAlign, GoalAlign) by
  // resolution * 0.5 * scale, so at 0.05 m cells RotateToGoal.scale 32 (radians) is 40 times
  // heavier than PathAlign.scale 32 (cells): the robot can turn to the goal heading at the end.
  const Costmap2D m = freeCostmap();
  const auto plan = straightPlan(1.4);
  MapGridCritic c(critic("PathDist", 32.0), MapGridCritic::Kind::kPathDist);
  ASSERT_TRUE(c.prepare({&m, {}, {}, {1.4, 0, 0}, &plan}));
  EXPECT_DOUBLE_EQ(c.scale(), 0.8);
}

TEST(RotateToGoalCritic, OnlyRotationsOnceStoppedInTheGoalWindow) {
  CriticParams p = critic("RotateToGoal", 32.0);
  RotateToGoalCritic c(p, 0.25, 0.25);
  const Costmap2D m = freeCostmap();
  const std::vector<Pose2D> plan{{0.1, 0, 1.0}};
  c.prepare({&m, {0, 0, 0}, {0.1, 0, 0}, {0.1, 0, 1.0}, &plan});
  EXPECT_TRUE(c.rotating());
  Trajectory2D forward{{0.1, 0, 0}, {{0, 0, 0}, {0.1, 0, 0}}};
  EXPECT_FALSE(c.score(forward));
  Trajectory2D turn{{0, 0, 0.5}, {{0, 0, 0}, {0, 0, 0.8}}};
  EXPECT_NEAR(c.score(turn).value(), 0.2, 1e-9);
  c.reset();
  c.prepare({&m, {2, 0, 0}, {0.2, 0, 0}, {0.1, 0, 1.0}, &plan});
  EXPECT_EQ(c.score(forward).value(), 0.0);
}

TEST(OscillationCritic, ForbidsReversingUntilTheRobotMoved) {
  OscillationCritic c(critic("Oscillation"));
  const Costmap2D m = freeCostmap();
  c.prepare({&m, {0, 0, 0}});
  c.debrief({0.1, 0, 0}, {});
  c.debrief({-0.1, 0, 0}, {});  // a flip: forward is now forbidden
  Trajectory2D forward{{0.1, 0, 0}, {{0, 0, 0}}};
  EXPECT_FALSE(c.score(forward));
  c.prepare({&m, {0.2, 0, 0}});  // moved more than oscillation_reset_dist
  c.debrief({-0.1, 0, 0}, {});
  EXPECT_TRUE(c.score(forward));
}

}  // namespace
}  // namespace dmsnav::nav
