// Same configuration and seed: the same trajectory and the same sensor data, bit for bit
// (STYLE 9). The pinned hash guards against unintended changes of the physics.
#include <gtest/gtest.h>

#include "dmsnav/core/messages.hpp"
#include "support/sim_fixture.hpp"

namespace dmsnav::sim {
namespace {

using testing::ConstantDriver;
using testing::Harness;

WorldConfig busyWorld(uint64_t seed) {
  WorldConfig c = testing::dynamicWorld(seed);
  for (double x : {3.0, 5.0, 7.0}) {
    PedestrianConfig p;
    p.waypoints = {{x, 0.5}, {x, 4.5}};
    p.speed = 1.0;
    p.phase.reset();  // random from the seed
    c.pedestrians.push_back(p);
  }
  return c;
}

struct RunResult {
  uint64_t hash{0};
  std::vector<float> last_scan;
  Pose2D odom{};
  int collisions{0};
  Vec2 pedestrian{};
};

RunResult runOnce(uint64_t seed) {
  Harness h(busyWorld(seed));
  ConstantDriver drive(h.bus, 0.26, 0.05);
  h.executor.add(drive, -200);
  h.run(30.0);
  RunResult r;
  r.hash = h.sim->trajectoryHash();
  r.last_scan = h.bus.latest<msg::LaserScan>("/scan")->ranges;
  r.odom = msg::toPose2D(h.bus.latest<msg::Odometry>("/odom")->pose.pose);
  r.collisions = h.sim->truth().collisions;
  r.pedestrian = h.sim->truth().pedestrians[0].position;
  return r;
}

TEST(Determinism, SameSeedSameTrajectoryAndSensorData) {
  const RunResult a = runOnce(7);
  const RunResult b = runOnce(7);
  EXPECT_EQ(a.hash, b.hash);
  EXPECT_EQ(a.last_scan, b.last_scan);
  EXPECT_EQ(a.odom, b.odom);
  EXPECT_EQ(a.collisions, b.collisions);
  EXPECT_EQ(a.pedestrian, b.pedestrian);
}

TEST(Determinism, DifferentSeedDifferentNoiseAndPhases) {
  const RunResult a = runOnce(7);
  const RunResult b = runOnce(8);
  EXPECT_NE(a.last_scan, b.last_scan);
  EXPECT_NE(a.odom, b.odom);
  EXPECT_NE(a.pedestrian, b.pedestrian);  // random phases come from the seed
}

TEST(Determinism, OpenLoopTrajectoryHashIsPinned) {
  // No pedestrians: the trajectory depends only on the physics, not on the seed.
  Harness h(testing::dynamicWorld(3));
  ConstantDriver drive(h.bus, 0.26, 0.1);
  h.executor.add(drive, -200);
  h.run(20.0);
  Harness g(testing::dynamicWorld(4));
  ConstantDriver drive_g(g.bus, 0.26, 0.1);
  g.executor.add(drive_g, -200);
  g.run(20.0);
  EXPECT_EQ(h.sim->trajectoryHash(), g.sim->trajectoryHash());
  EXPECT_EQ(h.sim->trajectoryHash(), 11600270282300989246ULL)
      << "pin: update when the physics changes on purpose";
}

}  // namespace
}  // namespace dmsnav::sim
