#include "dmsnav/nav/behavior_server.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "dmsnav/core/event.hpp"
#include "dmsnav/nav/nav_params.hpp"
#include "support/unicycle_sim.hpp"

namespace dmsnav::nav {
namespace {

struct Fixture {
  Bus bus;
  Executor executor{bus};
  NavParams params = loadNavParams({});
  LayerRegistry registry = LayerRegistry::withBuiltins();
  ParamReport report;
  std::unique_ptr<test::UnicycleSim> sim;
  std::unique_ptr<RobotState> robot;
  std::unique_ptr<CostmapNode> local;
  std::unique_ptr<BehaviorServer> server;
  std::vector<Event> events;

  explicit Fixture(Pose2D start) {
    test::UnicycleSimOptions o;
    o.start = start;
    sim = std::make_unique<test::UnicycleSim>(
        bus, test::makeGrid(4.0, 4.0, 0.05, {{2.6, 0.0, 4.0, 4.0}}), o);
    executor.add(*sim, 0);
    sim->publishStart();
    robot = std::make_unique<RobotState>(bus, std::make_unique<OdometryLocalization>(bus));
    local = std::make_unique<CostmapNode>(params.local_costmap, bus, *robot, registry, report);
    server = std::make_unique<BehaviorServer>(params.behavior, bus, *local, *robot, true);
    executor.add(*local, 10);
    executor.add(*server, 11);
    bus.subscribe<Event>(kEventsTopic, [this](const Event& e) { events.push_back(e); });
    executor.runFor(Duration::fromSeconds(0.5));
  }
  ActionState runUntilDone(double limit_s) {
    const Time end = bus.now() + Duration::fromSeconds(limit_s);
    while (server->state() == ActionState::kRunning && bus.now() < end) {
      executor.runFor(Duration::fromMilliseconds(50));
    }
    return server->state();
  }
};

TEST(BehaviorServer, SpinTurnsByTheRequestedAngle) {
  Fixture f({1.0, 2.0, 0.0});
  BehaviorGoal g;
  g.target_yaw = 1.57;
  ASSERT_TRUE(f.server->start(BehaviorKind::kSpin, g));
  EXPECT_EQ(f.runUntilDone(20.0), ActionState::kSucceeded) << f.server->error();
  EXPECT_NEAR(f.sim->pose().theta, 1.57, 0.15);
  ASSERT_FALSE(f.events.empty());
  EXPECT_EQ(f.events.front().type, "recovery");
  EXPECT_EQ(f.events.front().text("name"), "spin");
  EXPECT_EQ(f.server->starts().at("spin"), 1);
}

TEST(BehaviorServer, BackUpDrivesBackwardsTheDistance) {
  Fixture f({1.5, 2.0, 0.0});
  BehaviorGoal g;
  g.target_distance = 0.3;
  g.speed = 0.05;
  ASSERT_TRUE(f.server->start(BehaviorKind::kBackUp, g));
  EXPECT_EQ(f.runUntilDone(20.0), ActionState::kSucceeded) << f.server->error();
  EXPECT_NEAR(f.sim->pose().x, 1.2, 0.03);
}

TEST(BehaviorServer, DriveOnHeadingStopsBeforeAWall) {
  // The wall starts at x = 2.6; the robot (radius 0.22) at x = 1.9 facing it.
  Fixture f({1.9, 2.0, 0.0});
  BehaviorGoal g;
  g.target_distance = 1.0;
  g.speed = 0.2;
  ASSERT_TRUE(f.server->start(BehaviorKind::kDriveOnHeading, g));
  EXPECT_EQ(f.runUntilDone(20.0), ActionState::kAborted);
  EXPECT_EQ(f.server->error(), "Collision Ahead - Exiting DriveOnHeading");
  EXPECT_FALSE(f.sim->contact());
  EXPECT_LT(f.sim->pose().x, 2.6 - 0.22);
}

TEST(BehaviorServer, WaitTakesItsDuration) {
  Fixture f({1.0, 2.0, 0.0});
  BehaviorGoal g;
  g.wait_duration = Duration::fromSeconds(5.0);
  const Time start = f.bus.now();
  ASSERT_TRUE(f.server->start(BehaviorKind::kWait, g));
  EXPECT_EQ(f.runUntilDone(20.0), ActionState::kSucceeded);
  EXPECT_NEAR((f.bus.now() - start).seconds(), 5.0, 0.15);
}

TEST(BehaviorServer, MismatchedDriveSignIsRefused) {
  Fixture f({1.0, 2.0, 0.0});
  BehaviorGoal g;
  g.target_distance = 1.0;
  g.speed = -0.1;
  EXPECT_FALSE(f.server->start(BehaviorKind::kDriveOnHeading, g));
}

}  // namespace
}  // namespace dmsnav::nav
