#include <gtest/gtest.h>

#include "dmsnav/core/error.hpp"
#include "dmsnav/core/messages.hpp"
#include "support/sim_fixture.hpp"

namespace dmsnav::sim {
namespace {

using testing::ConstantDriver;
using testing::Harness;

FaultConfig dropout(FaultTarget target, double at, int restarts_needed) {
  FaultConfig f;
  f.target = target;
  f.kind = FaultKind::kDropout;
  f.at.time = at;
  f.restarts_needed = restarts_needed;
  return f;
}

msg::RestartSensorResponse restart(Harness& h, const std::string& sensor) {
  auto r = h.bus.call<msg::RestartSensorRequest, msg::RestartSensorResponse>(
      "/restart_sensor", msg::RestartSensorRequest{sensor});
  EXPECT_TRUE(r.has_value());
  return r.value_or(msg::RestartSensorResponse{});
}

TEST(FaultInjector, ADroppedOutLidarGoesSilentUntilRestarted) {
  WorldConfig c = testing::dynamicWorld();
  c.faults = {dropout(FaultTarget::kLidar, 1.0, 1)};
  Harness h(c);
  h.run(5.0);
  // Scans at 0, 0.2, ..., 0.8; the fault fires in the physics step at t = 1.0, before the scan.
  EXPECT_EQ(h.bus.publishedCount("/scan"), 5u);
  EXPECT_EQ(h.bus.lastPublished("/scan"), Time::fromSeconds(0.8));
  EXPECT_EQ(h.bus.publishedCount("/imu"), 251u);  // the others keep going
  const msg::RestartSensorResponse r = restart(h, "lidar");
  EXPECT_TRUE(r.success);
  h.run(6.0);
  EXPECT_EQ(h.bus.publishedCount("/scan"), 5u + 5u);  // 5.2 .. 6.0, after the restart
  const auto restarts = h.eventsOf("restart_requested");
  ASSERT_EQ(restarts.size(), 1u);
  EXPECT_EQ(restarts[0].text("target"), "lidar");
  EXPECT_EQ(std::get<bool>(restarts[0].fields[1].second), true);
  const auto faults = h.eventsOf("fault");
  ASSERT_EQ(faults.size(), 1u);
  EXPECT_EQ(faults[0].text("target"), "lidar");
  EXPECT_EQ(faults[0].text("kind"), "dropout");
  EXPECT_EQ(faults[0].stamp, Time::fromSeconds(1.0));
}

TEST(FaultInjector, ADriverNeedingTwoRestartsComesBackOnTheSecond) {
  WorldConfig c = testing::dynamicWorld();
  c.faults = {dropout(FaultTarget::kImu, 0.5, 2)};
  Harness h(c);
  h.run(1.0);
  const uint64_t silent = h.bus.publishedCount("/imu");
  EXPECT_FALSE(restart(h, "imu").success);
  h.run(2.0);
  EXPECT_EQ(h.bus.publishedCount("/imu"), silent);
  EXPECT_TRUE(restart(h, "imu").success);
  h.run(3.0);
  EXPECT_GT(h.bus.publishedCount("/imu"), silent);
}

TEST(FaultInjector, APermanentFailureNeverComesBack) {
  WorldConfig c = testing::dynamicWorld();
  c.faults = {dropout(FaultTarget::kOdom, 0.5, -1)};
  Harness h(c);
  h.run(1.0);
  const uint64_t silent = h.bus.publishedCount("/odom");
  for (int i = 0; i < 5; ++i) EXPECT_FALSE(restart(h, "odom").success);
  h.run(5.0);
  EXPECT_EQ(h.bus.publishedCount("/odom"), silent);
  EXPECT_FALSE(restart(h, "sonar").success);  // unknown driver
  EXPECT_TRUE(restart(h, "lidar").success);   // a healthy driver restarts fine
}

TEST(FaultInjector, SpeedAndTurnTriggersUseTheTrueMotion) {
  WorldConfig c = testing::dynamicWorld();
  FaultConfig f = dropout(FaultTarget::kLidar, 0.0, 1);
  f.at.time.reset();
  f.at.speed_above = 0.24;
  FaultConfig g = dropout(FaultTarget::kImu, 0.0, 1);
  g.at.time.reset();
  g.at.speed_above = 0.1;
  g.at.turn_rate_above = 0.45;  // both must hold
  c.faults = {f, g};
  Harness h(c);
  ConstantDriver drive(h.bus, 0.26, 0.0);
  h.executor.add(drive, -200);
  h.run(3.0);
  auto faults = h.eventsOf("fault");
  ASSERT_EQ(faults.size(), 1u);
  EXPECT_EQ(faults[0].text("target"), "lidar");
  // 0.24 m/s is passed in the 10th step at 2.5 m/s^2 (0.25 m/s at t = 0.1 s).
  EXPECT_EQ(faults[0].stamp, Time::fromSeconds(0.1));
  drive.set(0.26, 1.0);
  h.run(4.0);
  faults = h.eventsOf("fault");
  ASSERT_EQ(faults.size(), 2u);
  EXPECT_EQ(faults[1].text("target"), "imu");
}

TEST(FaultInjector, OnCollisionFiresAtTheFirstContactOnly) {
  WorldConfig c = testing::dynamicWorld();
  c.robot.start = {9.5, 2.5, 0.0};
  FaultConfig tilt;
  tilt.target = FaultTarget::kRobot;
  tilt.kind = FaultKind::kTilt;
  tilt.at.on_collision = true;
  tilt.roll_deg = 12.0;
  c.faults = {tilt};
  Harness h(c);
  h.run(2.0);
  EXPECT_TRUE(h.eventsOf("fault").empty());
  ConstantDriver drive(h.bus, 0.26, 0.0);
  h.executor.add(drive, -200);
  h.run(10.0);
  ASSERT_EQ(h.eventsOf("fault").size(), 1u);
  EXPECT_EQ(h.eventsOf("fault")[0].stamp, h.eventsOf("contact")[0].stamp);
}

TEST(FaultInjector, PlannerDeactivationCallsTheLifecycleService) {
  WorldConfig c = testing::dynamicWorld();
  FaultConfig f;
  f.target = FaultTarget::kPlanner;
  f.kind = FaultKind::kDeactivate;
  f.at.time = 0.5;
  c.faults = {f};
  {
    Harness h(c);  // no navigation stack: the service is absent, which the event records
    h.run(1.0);
    ASSERT_EQ(h.eventsOf("fault").size(), 1u);
    EXPECT_EQ(h.eventsOf("fault")[0].text("target"), "planner");
    EXPECT_EQ(std::get<bool>(h.eventsOf("fault")[0].fields[2].second), false);
  }
  Harness h(c);
  std::vector<msg::LifecycleTransition> seen;
  h.bus.advertiseService<msg::ChangeStateRequest, msg::ChangeStateResponse>(
      "/planner_server/change_state", [&seen](const msg::ChangeStateRequest& r) {
        seen.push_back(r.transition);
        return msg::ChangeStateResponse{true};
      });
  h.run(1.0);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0], msg::LifecycleTransition::kDeactivate);
  EXPECT_EQ(std::get<bool>(h.eventsOf("fault")[0].fields[3].second), true);
}

TEST(FaultInjector, MismatchedTargetAndKindIsAnInputError) {
  WorldConfig c = testing::dynamicWorld();
  FaultConfig f = dropout(FaultTarget::kPlanner, 1.0, 1);
  c.faults = {f};
  Bus bus;
  Executor executor(bus);
  EXPECT_THROW(Simulation(c, bus, executor), InputError);
}

}  // namespace
}  // namespace dmsnav::sim
