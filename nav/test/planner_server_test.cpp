#include "dmsnav/nav/planner_server.hpp"

#include <gtest/gtest.h>

#include "dmsnav/nav/nav_params.hpp"
#include "support/costmap_fixture.hpp"
#include "support/unicycle_sim.hpp"

namespace dmsnav::nav {
namespace {

struct Fixture : test::CostmapFixture {
  NavParams params = loadNavParams({});
  LayerRegistry registry = LayerRegistry::withBuiltins();
  std::unique_ptr<CostmapNode> global;
  std::unique_ptr<PlannerServer> planner;
  Fixture() : CostmapFixture(false, true) {
    bus.publish("/map", test::makeGrid(6.0, 4.0, 0.05, {{2.9, 0.0, 3.1, 3.0}}));
    setPose({1.0, 1.0, 0.0});
    global = std::make_unique<CostmapNode>(params.global_costmap, bus, *robot, registry, report);
    global->update();
    planner = std::make_unique<PlannerServer>(params.planner, bus, *global, *robot);
  }
};

TEST(PlannerServer, PlansOnTheGlobalCostmapAndPublishesThePath) {
  Fixture f;
  EXPECT_EQ(f.global->costmap().sizeX(), 120);
  const PlanResult r = f.planner->computePathToPose({5.0, 1.0, 0.0}, std::nullopt, "GridBased");
  ASSERT_TRUE(r.ok()) << toString(r.error);
  EXPECT_EQ(f.bus.publishedCount("/plan"), 1u);
}

TEST(PlannerServer, DeactivatedPlannerRefusesWithAnErrorCode) {
  Fixture f;
  const auto response = f.bus.call<msg::ChangeStateRequest, msg::ChangeStateResponse>(
      "/planner_server/change_state", {msg::LifecycleTransition::kDeactivate});
  ASSERT_TRUE(response);
  EXPECT_TRUE(response->success);
  const auto state =
      f.bus.call<msg::GetStateRequest, msg::GetStateResponse>("/planner_server/get_state", {});
  EXPECT_EQ(state->state, msg::LifecycleState::kInactive);
  EXPECT_EQ(f.planner->computePathToPose({5.0, 1.0, 0.0}, std::nullopt, "GridBased").error,
            PlanError::kInactive);
  f.bus.call<msg::ChangeStateRequest, msg::ChangeStateResponse>(
      "/planner_server/change_state", {msg::LifecycleTransition::kActivate});
  EXPECT_TRUE(f.planner->computePathToPose({5.0, 1.0, 0.0}, std::nullopt, "GridBased").ok());
}

TEST(PlannerServer, InvalidTransitionsAreRefused) {
  Fixture f;
  Lifecycle& lc = f.planner->lifecycle();
  EXPECT_FALSE(lc.apply(msg::LifecycleTransition::kActivate));  // already active
  EXPECT_FALSE(lc.apply(msg::LifecycleTransition::kCleanup));   // only from inactive
  EXPECT_TRUE(lc.apply(msg::LifecycleTransition::kShutdown));
  EXPECT_EQ(lc.state(), msg::LifecycleState::kFinalized);
  EXPECT_FALSE(lc.apply(msg::LifecycleTransition::kConfigure));
}

TEST(PlannerServer, UnknownPlannerIdAndGoalInAWall) {
  Fixture f;
  EXPECT_EQ(f.planner->computePathToPose({5.0, 1.0, 0.0}, std::nullopt, "Smac").error,
            PlanError::kUnknownPlanner);
  // A goal inside the wall is moved to the nearest reachable point within 0.5 m.
  const PlanResult r = f.planner->computePathToPose({3.0, 1.0, 0.0}, std::nullopt, "");
  ASSERT_TRUE(r.ok());
  EXPECT_LE(distance(r.path.back().position(), {3.0, 1.0}), 0.5 + 1e-9);
}

TEST(PlannerServer, IsPathValidRejectsPathsThroughWalls) {
  Fixture f;
  EXPECT_TRUE(f.planner->isPathValid({{1.0, 1.0, 0.0}, {2.0, 1.0, 0.0}}));
  EXPECT_FALSE(f.planner->isPathValid({{1.0, 1.0, 0.0}, {3.0, 1.0, 0.0}}));
  EXPECT_FALSE(f.planner->isPathValid({}));
}

}  // namespace
}  // namespace dmsnav::nav
