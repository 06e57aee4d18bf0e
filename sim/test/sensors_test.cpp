#include <gtest/gtest.h>

#include <cmath>

#include "dmsnav/core/messages.hpp"
#include "support/sim_fixture.hpp"

namespace dmsnav::sim {
namespace {

using testing::ConstantDriver;
using testing::Harness;

TEST(OdomSensor, StartsAtTheTrueStartPoseAndDriftsFromTruth) {
  // OdomOrigin::kWorld (default): the odom frame is the world frame at the start, like the
  // world-referenced odometry of Gazebo's diff-drive plugin in the TurtleBot3 simulation.
  Harness h(testing::dynamicWorld());
  auto odom = h.bus.subscription<msg::Odometry>("/odom", 1000);
  h.run(0.0);
  const auto first = odom.take();
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].header.frame_id, "odom");
  EXPECT_EQ(first[0].child_frame_id, "base_footprint");
  EXPECT_EQ(msg::toPose2D(first[0].pose.pose), testing::dynamicWorld().robot.start);
  ConstantDriver drive(h.bus, 0.2, 0.3);
  h.executor.add(drive, -200);
  h.run(20.0);
  const auto all = odom.take();
  EXPECT_EQ(all.size(), 600u);               // 30 Hz
  const Pose2D truth = h.sim->truth().pose;  // what perfect odometry would read
  const Pose2D measured = msg::toPose2D(all.back().pose.pose);
  const double error = distance(truth.position(), measured.position());
  EXPECT_GT(error, 1e-3) << "odometry must not be ground truth";
  EXPECT_LT(error, 0.5) << "but it tracks it";
  EXPECT_GT(std::abs(angleDiff(truth.theta, measured.theta)), 1e-4);
  EXPECT_NEAR(all.back().twist.twist.linear.x, 0.2, 0.05);
  EXPECT_NEAR(all.back().twist.twist.angular.z, 0.3, 0.05);
}

TEST(OdomSensor, StandsStillWithoutDrift) {
  Harness h(testing::dynamicWorld());
  h.run(30.0);
  const auto* odom = h.bus.latest<msg::Odometry>("/odom");
  ASSERT_NE(odom, nullptr);
  EXPECT_EQ(msg::toPose2D(odom->pose.pose), testing::dynamicWorld().robot.start);
}

TEST(OdomSensor, StartOriginPutsTheOdomFrameAtTheStartPose) {
  WorldConfig c = testing::dynamicWorld();
  c.robot.start = {1.0, 2.5, 0.7};
  c.odom.origin = OdomOrigin::kStart;
  Harness h(c);
  ConstantDriver drive(h.bus, 0.2, 0.0);
  h.executor.add(drive, -200);
  auto odom = h.bus.subscription<msg::Odometry>("/odom", 1000);
  h.run(0.0);
  EXPECT_EQ(msg::toPose2D(odom.take().at(0).pose.pose), Pose2D{});
  h.run(5.0);
  // Driving straight ahead reads as motion along the odom frame's x axis.
  const Pose2D last = msg::toPose2D(odom.take().back().pose.pose);
  EXPECT_GT(last.x, 0.8);
  EXPECT_LT(std::abs(last.y), 0.1);
}

TEST(ImuSensor, ReportsGravityYawAndTurnRateWithNoise) {
  WorldConfig c = testing::dynamicWorld();
  c.robot.start.theta = 0.7;
  Harness h(c);
  ConstantDriver drive(h.bus, 0.0, 0.5);
  h.executor.add(drive, -200);
  auto imu = h.bus.subscription<msg::Imu>("/imu", 1000);
  h.run(2.0);
  const auto all = imu.take();
  EXPECT_EQ(all.size(), 101u);  // 50 Hz from t = 0
  const msg::Imu& last = all.back();
  EXPECT_EQ(last.header.frame_id, "imu_link");
  EXPECT_NEAR(last.linear_acceleration.z, 9.80665, 0.1);
  EXPECT_NEAR(last.angular_velocity.z, 0.5, 0.02);
  EXPECT_NEAR(yawFromQuaternion(last.orientation), h.sim->truth().pose.theta, 0.01);
  EXPECT_NE(last.angular_velocity.z, 0.5);  // noisy
}

TEST(ImuSensor, SeesATiltEvent) {
  WorldConfig c = testing::dynamicWorld();
  FaultConfig tilt;
  tilt.target = FaultTarget::kRobot;
  tilt.kind = FaultKind::kTilt;
  tilt.at.time = 1.0;
  tilt.roll_deg = 12.0;
  tilt.pitch_deg = -5.0;
  tilt.duration = 3.0;
  c.faults = {tilt};
  Harness h(c);
  h.run(0.5);
  RollPitchYaw rpy = rpyFromQuaternion(h.bus.latest<msg::Imu>("/imu")->orientation);
  EXPECT_NEAR(rpy.roll, 0.0, 0.01);
  h.run(2.5);
  rpy = rpyFromQuaternion(h.bus.latest<msg::Imu>("/imu")->orientation);
  EXPECT_NEAR(radToDeg(rpy.roll), 12.0, 0.5);
  EXPECT_NEAR(radToDeg(rpy.pitch), -5.0, 0.5);
  EXPECT_NEAR(h.sim->truth().roll, degToRad(12.0), 1e-9);
  // Gravity leans into the body's y axis: g sin(roll) cos(pitch).
  EXPECT_NEAR(h.bus.latest<msg::Imu>("/imu")->linear_acceleration.y,
              9.80665 * std::sin(degToRad(12.0)) * std::cos(degToRad(5.0)), 0.1);
  h.run(4.5);
  rpy = rpyFromQuaternion(h.bus.latest<msg::Imu>("/imu")->orientation);
  EXPECT_NEAR(rpy.roll, 0.0, 0.01);
  ASSERT_EQ(h.eventsOf("fault").size(), 1u);
  EXPECT_EQ(h.eventsOf("fault")[0].text("kind"), "tilt");
}

TEST(BatterySensor, DrainsAtIdlePlusDriveConsumption) {
  WorldConfig c = testing::dynamicWorld();
  c.battery = {80.0, 0.01, 0.5, 1.0};
  Harness h(c);
  h.run(100.0);
  EXPECT_NEAR(h.bus.latest<msg::BatteryState>("/battery_state")->percentage, 79.0, 1e-3);
  ConstantDriver drive(h.bus, 0.2, 0.0);
  h.executor.add(drive, -200);
  h.run(110.0);  // 10 s idle 0.1 % + about 10 s * 0.2 m/s * 0.5 %/(m/s) = 1 %
  EXPECT_NEAR(h.sim->truth().battery_percentage, 79.0 - 0.1 - 1.0, 0.01);
  EXPECT_EQ(h.bus.publishedCount("/battery_state"), 111u);
}

TEST(BumperSensor, PublishesAt50HzAndIsFreeInTheOpen) {
  Harness h(testing::dynamicWorld());
  h.run(1.0);
  EXPECT_EQ(h.bus.publishedCount("/bumper_states"), 51u);
  EXPECT_FALSE(h.bus.latest<msg::BumperState>("/bumper_states")->contact);
}

}  // namespace
}  // namespace dmsnav::sim
