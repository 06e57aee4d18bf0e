#include <gtest/gtest.h>

#include <cmath>

#include "dmsnav/core/messages.hpp"
#include "support/sim_fixture.hpp"

namespace dmsnav::sim {
namespace {

using testing::ConstantDriver;
using testing::Harness;

TEST(Physics, AccelerationAndVelocityLimitsHold) {
  Harness h(testing::dynamicWorld());
  ConstantDriver drive(h.bus, 1.0, 5.0);  // beyond both limits
  h.executor.add(drive, -200);
  h.run(0.05);
  const RobotConfig limits;
  // 5 physics steps of 0.01 s at 2.5 m/s^2 and 3.2 rad/s^2.
  EXPECT_NEAR(h.sim->truth().linear_speed, 5 * 0.01 * limits.max_linear_acceleration, 1e-9);
  EXPECT_NEAR(h.sim->truth().angular_speed, 5 * 0.01 * limits.max_angular_acceleration, 1e-9);
  h.run(1.0);
  EXPECT_DOUBLE_EQ(h.sim->truth().linear_speed, limits.max_linear_velocity);
  EXPECT_DOUBLE_EQ(h.sim->truth().angular_speed, limits.max_angular_velocity);
}

TEST(Physics, AStaleCommandMeansStop) {
  Harness h(testing::dynamicWorld());
  ConstantDriver drive(h.bus, 0.2, 0.0, 1.0);  // goes silent at t = 1 s
  h.executor.add(drive, -200);
  h.run(1.4);
  EXPECT_DOUBLE_EQ(h.sim->truth().linear_speed, 0.2);  // last command 0.95 s, still fresh
  h.run(1.5);
  EXPECT_GT(h.sim->truth().linear_speed, 0.0);
  h.run(1.7);  // 0.5 s after the last command the robot brakes at its deceleration limit
  EXPECT_DOUBLE_EQ(h.sim->truth().linear_speed, 0.0);
  EXPECT_NEAR(h.sim->truth().path_length, h.sim->truth().pose.x - 1.0, 1e-9);
}

TEST(Physics, DrivesStraightAndTurnsAsCommanded) {
  Harness h(testing::dynamicWorld());
  ConstantDriver drive(h.bus, 0.2, 0.0);
  h.executor.add(drive, -200);
  h.run(10.0);
  EXPECT_NEAR(h.sim->truth().pose.x, 1.0 + 0.2 * 10.0 - 0.2 * 0.2 / (2 * 2.5), 0.01);
  EXPECT_NEAR(h.sim->truth().pose.y, 2.5, 1e-12);
  drive.set(0.0, 1.0);
  // Ramping up to 1 rad/s at 3.2 rad/s^2 loses 1 / (2 * 3.2) = 0.156 rad against the clock.
  // The new command goes out with the driver's next tick, 0.05 s later.
  h.run(10.05 + kPi / 2.0 + 0.156);
  EXPECT_NEAR(h.sim->truth().pose.theta, kPi / 2.0, 0.02);
}

TEST(Physics, AWallStopsTheRobotAndCountsOneCollision) {
  WorldConfig c = testing::dynamicWorld();
  c.robot.start = {9.0, 2.5, 0.0};
  Harness h(c);
  ConstantDriver drive(h.bus, 0.26, 0.0);
  h.executor.add(drive, -200);
  h.run(10.0);  // would be 2.6 m: through the wall at x = 10
  const GroundTruth& t = h.sim->truth();
  const double front = t.pose.x + RobotConfig{}.footprint_length_x / 2.0;
  EXPECT_LE(front, 10.0 + 1e-6);  // float map resolution: the wall is at 10 +- 1e-7
  EXPECT_GT(front, 10.0 - 0.002);
  EXPECT_EQ(t.contact, ContactKind::kWall);
  EXPECT_EQ(t.collisions, 1);  // pushing for seconds is one contact episode
  const auto contacts = h.eventsOf("contact");
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].text("phase"), "start");
  EXPECT_EQ(contacts[0].text("with"), "wall");
  EXPECT_NEAR(contacts[0].stamp.seconds(), (10.0 - 0.1405 - 9.0) / 0.26 + 0.05, 0.05);
  const auto* bumper = h.bus.latest<msg::BumperState>("/bumper_states");
  ASSERT_NE(bumper, nullptr);
  EXPECT_TRUE(bumper->contact);
  // Backing off ends the contact.
  drive.set(-0.2, 0.0);
  h.run(11.0);
  EXPECT_EQ(h.sim->truth().contact, ContactKind::kNone);
  EXPECT_EQ(h.eventsOf("contact").back().text("phase"), "end");
  EXPECT_FALSE(h.bus.latest<msg::BumperState>("/bumper_states")->contact);
  EXPECT_EQ(h.sim->truth().collisions, 1);
}

TEST(Physics, ALowBoxStopsTheRobotAndPressesTheBumper) {
  WorldConfig c = testing::dynamicWorld();
  ObjectConfig box;
  box.center = {2.0, 2.5};
  box.size = {0.3, 0.3};
  box.height = 0.05;
  c.objects = {box};
  Harness h(c);
  ConstantDriver drive(h.bus, 0.2, 0.0);
  h.executor.add(drive, -200);
  h.run(6.0);
  EXPECT_NEAR(h.sim->truth().pose.x, 2.0 - 0.15 - 0.1405, 0.002);
  EXPECT_EQ(h.sim->truth().contact, ContactKind::kObject);
  EXPECT_EQ(h.sim->truth().collisions, 1);
  EXPECT_TRUE(h.bus.latest<msg::BumperState>("/bumper_states")->contact);
}

TEST(Physics, ASideContactDoesNotPressTheFrontBumper) {
  WorldConfig c = testing::dynamicWorld();
  c.robot.start = {5.0, 0.16, 0.0};  // 7 mm from the south wall, driving along it
  c.robot.footprint_width_y = 0.306;
  Harness h(c);
  ConstantDriver drive(h.bus, 0.0, -0.5);  // turning clockwise swings the right side in
  h.executor.add(drive, -200);
  h.run(2.0);
  EXPECT_EQ(h.sim->truth().contact, ContactKind::kWall);
  EXPECT_FALSE(h.bus.latest<msg::BumperState>("/bumper_states")->contact);
}

TEST(Physics, APedestrianWalkingIntoTheRobotIsACollision) {
  WorldConfig c = testing::dynamicWorld();
  c.robot.start = {3.0, 2.5, 0.0};
  PedestrianConfig p;
  p.waypoints = {{3.0, 0.5}, {3.0, 4.5}};
  p.speed = 1.0;
  p.mode = PedestrianMode::kOnce;
  c.pedestrians = {p};
  Harness h(c);
  h.run(5.0);
  const GroundTruth& t = h.sim->truth();
  EXPECT_EQ(t.collisions, 1);
  EXPECT_DOUBLE_EQ(t.min_pedestrian_distance, 0.0);
  EXPECT_EQ(h.eventsOf("contact").front().text("with"), "pedestrian");
  EXPECT_NEAR(t.pose.x, 3.0, 1e-12);  // a scripted walker ignores the robot and passes
}

TEST(Physics, MinimumPedestrianDistanceIsFootprintToDisc) {
  WorldConfig c = testing::dynamicWorld();
  c.pedestrians = {testing::standingPedestrian({1.0, 3.5}, 0.15)};
  Harness h(c);
  h.run(1.0);
  EXPECT_NEAR(h.sim->truth().min_pedestrian_distance, 1.0 - 0.153 - 0.15, 1e-9);
  EXPECT_EQ(h.sim->truth().collisions, 0);
}

TEST(Physics, TheRobotCannotDriveThroughAStandingPedestrian) {
  WorldConfig c = testing::dynamicWorld();
  c.pedestrians = {testing::standingPedestrian({2.0, 2.5}, 0.15)};
  Harness h(c);
  ConstantDriver drive(h.bus, 0.2, 0.0);
  h.executor.add(drive, -200);
  h.run(8.0);
  EXPECT_LT(h.sim->truth().pose.x, 2.0 - 0.15 - 0.1405 + 1e-9);
  EXPECT_EQ(h.sim->truth().contact, ContactKind::kPedestrian);
  EXPECT_EQ(h.sim->truth().collisions, 1);
}

}  // namespace
}  // namespace dmsnav::sim
