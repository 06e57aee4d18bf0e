#include "dmsnav/nav/navfn_planner.hpp"

#include <gtest/gtest.h>

#include "dmsnav/nav/layered_costmap.hpp"
#include "dmsnav/nav/layers/inflation_layer.hpp"

namespace dmsnav::nav {
namespace {

/// A 5 x 5 m free costmap at 0.05 m with a lethal wall x in [2.4, 2.6], y < 3.5, inflated.
Costmap2D wallCostmap(bool with_wall = true) {
  LayeredCostmap lc(false, false);
  lc.resizeMap(100, 100, 0.05, {0.0, 0.0});
  lc.setFootprint({{0.2, 0.0}, {0.0, 0.2}, {-0.2, 0.0}, {0.0, -0.2}});
  auto& m = lc.costmap();
  if (with_wall) {
    for (int y = 0; y < 70; ++y) {
      for (int x = 48; x < 52; ++x) m.setCost(x, y, msg::kLethalObstacle);
    }
  }
  InflationLayerParams ip;
  ip.inflation_radius = 0.55;
  ip.cost_scaling_factor = 3.0;
  InflationLayer inflation(ip, lc);
  inflation.matchSize(m);
  inflation.onFootprintChanged();
  inflation.updateCosts(m, {0, 0, 100, 100});
  return m;
}

double pathLength(const std::vector<Pose2D>& p) {
  double total = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i)
    total += distance(p[i - 1].position(), p[i].position());
  return total;
}

TEST(NavfnPlanner, PlansAroundAWallFromRobotToGoal) {
  NavfnPlanner planner(NavfnParams{});
  const Costmap2D m = wallCostmap();
  const PlanResult r = planner.makePlan(m, {1.0, 1.0, 0.0}, {4.0, 1.0, 0.5});
  ASSERT_TRUE(r.ok()) << toString(r.error);
  ASSERT_GE(r.path.size(), 10u);
  EXPECT_LT(distance(r.path.front().position(), {1.0, 1.0}), 0.1);
  EXPECT_DOUBLE_EQ(r.path.back().x, 4.0);
  EXPECT_DOUBLE_EQ(r.path.back().theta, 0.5);
  double max_y = 0.0;
  for (const auto& p : r.path) {
    max_y = std::max(max_y, p.y);
    const auto c = m.worldToMap(p.position());
    ASSERT_TRUE(c);
    EXPECT_LT(m.cost(c->x, c->y), msg::kInscribedInflatedObstacle);
  }
  EXPECT_GT(max_y, 3.5);  // around the wall's end
  EXPECT_GT(pathLength(r.path), 6.0);
  for (std::size_t i = 1; i < r.path.size(); ++i) {
    EXPECT_LT(distance(r.path[i - 1].position(), r.path[i].position()), 0.1);
  }
}

TEST(NavfnPlanner, StraightLineInFreeSpace) {
  NavfnPlanner planner(NavfnParams{});
  const Costmap2D m = wallCostmap(false);
  const PlanResult r = planner.makePlan(m, {1.0, 1.0, 0.0}, {4.0, 4.0, 0.0});
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(pathLength(r.path), std::hypot(3.0, 3.0), 0.25);
}

TEST(NavfnPlanner, GoalInAWallUsesTheToleranceRegion) {
  NavfnPlanner planner(NavfnParams{});
  const Costmap2D m = wallCostmap();
  const PlanResult r = planner.makePlan(m, {1.0, 1.0, 0.0}, {2.5, 1.0, 0.0});
  ASSERT_TRUE(r.ok()) << toString(r.error);
  EXPECT_LE(distance(r.path.back().position(), {2.5, 1.0}), 0.5 + 1e-9);
  EXPECT_LT(r.path.back().x, 2.5);
}

TEST(NavfnPlanner, GoalInAWallWithoutToleranceFails) {
  NavfnParams p;
  p.tolerance = 0.0;
  NavfnPlanner planner(p);
  const PlanResult r = planner.makePlan(wallCostmap(), {1.0, 1.0, 0.0}, {2.5, 1.0, 0.0});
  EXPECT_EQ(r.error, PlanError::kNoValidPath);
}

TEST(NavfnPlanner, GoalOutsideTheMapIsAnError) {
  NavfnPlanner planner(NavfnParams{});
  EXPECT_EQ(planner.makePlan(wallCostmap(), {1.0, 1.0, 0.0}, {9.0, 1.0, 0.0}).error,
            PlanError::kGoalOutsideMap);
  EXPECT_EQ(planner.makePlan(wallCostmap(), {-1.0, 1.0, 0.0}, {1.0, 1.0, 0.0}).error,
            PlanError::kStartOutsideMap);
}

TEST(NavfnPlanner, StartAndGoalInOneCellGiveOnePose) {
  NavfnPlanner planner(NavfnParams{});
  const PlanResult r = planner.makePlan(wallCostmap(), {1.0, 1.0, 0.0}, {1.01, 1.01, 0.3});
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.path.size(), 1u);
  EXPECT_DOUBLE_EQ(r.path[0].theta, 0.3);
}

}  // namespace
}  // namespace dmsnav::nav
