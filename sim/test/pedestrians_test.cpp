#include "pedestrians.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/sim_fixture.hpp"

namespace dmsnav::sim {
namespace {

using testing::Harness;

PedestrianConfig walker(PedestrianMode mode, double phase, double speed = 1.0) {
  PedestrianConfig p;
  p.waypoints = {{3.0, 0.5}, {3.0, 4.5}};
  p.mode = mode;
  p.phase = phase;
  p.speed = speed;
  return p;
}

/// Positions of one pedestrian at the given times (a fresh simulation per call).
Vec2 positionAt(const PedestrianConfig& p, double t, uint64_t seed = 1) {
  WorldConfig c = testing::dynamicWorld(seed);
  c.pedestrians = {p};
  Harness h(c);
  h.run(t);
  return h.sim->truth().pedestrians.at(0).position;
}

TEST(Pedestrians, PingpongWalksThereAndBack) {
  const PedestrianConfig p = walker(PedestrianMode::kPingpong, 0.0);
  EXPECT_NEAR(positionAt(p, 0.0).y, 0.5, 1e-9);
  EXPECT_NEAR(positionAt(p, 2.0).y, 2.5, 1e-9);
  EXPECT_NEAR(positionAt(p, 5.0).y, 3.5, 1e-9);  // 4 m out, 1 m back
  EXPECT_NEAR(positionAt(p, 8.0).y, 0.5, 1e-9);  // a full cycle is 8 m
  EXPECT_NEAR(positionAt(p, 5.0).x, 3.0, 1e-12);
}

TEST(Pedestrians, PhaseIsTheFractionOfACycleAtTimeZero) {
  // One pingpong cycle is 8 m: out 4 m, back 4 m.
  EXPECT_NEAR(positionAt(walker(PedestrianMode::kPingpong, 0.25), 0.0).y, 2.5, 1e-9);
  EXPECT_NEAR(positionAt(walker(PedestrianMode::kPingpong, 0.5), 0.0).y, 4.5, 1e-9);
  EXPECT_NEAR(positionAt(walker(PedestrianMode::kPingpong, 0.875), 0.0).y, 1.5, 1e-9);
  // Half a second later the 0.875 walker is still on its way back down.
  EXPECT_NEAR(positionAt(walker(PedestrianMode::kPingpong, 0.875), 0.5).y, 1.0, 1e-9);
  // Random phase: drawn from the seed, reproducibly, and different across seeds.
  PedestrianConfig r = walker(PedestrianMode::kPingpong, 0.0);
  r.phase.reset();
  EXPECT_EQ(positionAt(r, 0.0, 7), positionAt(r, 0.0, 7));
  EXPECT_NE(positionAt(r, 0.0, 7), positionAt(r, 0.0, 8));
}

TEST(Pedestrians, LoopClosesThePolygonAndOnceStops) {
  PedestrianConfig loop;
  loop.waypoints = {{1.0, 1.0}, {3.0, 1.0}, {3.0, 3.0}, {1.0, 3.0}};
  loop.mode = PedestrianMode::kLoop;
  loop.speed = 1.0;
  const Vec2 p = positionAt(loop, 7.0);  // 2 + 2 + 2 + 1 m: back on the closing edge
  EXPECT_NEAR(p.x, 1.0, 1e-9);
  EXPECT_NEAR(p.y, 2.0, 1e-9);
  EXPECT_NEAR(positionAt(loop, 8.0).y, 1.0, 1e-9);
  const PedestrianConfig once = walker(PedestrianMode::kOnce, 0.0);
  EXPECT_NEAR(positionAt(once, 10.0).y, 4.5, 1e-9);
  WorldConfig c = testing::dynamicWorld();
  c.pedestrians = {once};
  Harness h(c);
  h.run(10.0);
  EXPECT_EQ(h.sim->truth().pedestrians[0].velocity, Vec2{});
}

TEST(Pedestrians, SocialForceWalkersAvoidEachOtherScriptedOnesDoNot) {
  const auto closest = [](PedestrianModel model) {
    WorldConfig c = testing::dynamicWorld();
    PedestrianConfig a, b;
    a.waypoints = {{2.0, 2.5}, {8.0, 2.5}};
    b.waypoints = {{8.0, 2.7}, {2.0, 2.7}};  // centres 0.2 m apart: scripted, they overlap
    a.mode = b.mode = PedestrianMode::kOnce;
    a.model = b.model = model;
    a.speed = b.speed = 1.0;
    c.pedestrians = {a, b};
    c.robot.start = {1.0, 0.5, 0.0};
    Harness h(c);
    double best = 1e9;
    for (int i = 1; i <= 800; ++i) {
      h.run(i * 0.01);
      const auto& p = h.sim->truth().pedestrians;
      best = std::min(best, distance(p[0].position, p[1].position));
    }
    return best;
  };
  EXPECT_LT(closest(PedestrianModel::kScripted), 0.21);
  EXPECT_GT(closest(PedestrianModel::kSocialForce), 0.3);  // two 0.15 m radii: no contact
}

TEST(Pedestrians, SocialForceWalkerIsRepelledByTheRobotAndWalls) {
  WorldConfig c = testing::dynamicWorld();
  c.robot.start = {5.0, 2.5, kPi / 2.0};
  PedestrianConfig p;
  // Scripted, this path would brush the robot (its top edge is at y = 2.64, the disc's
  // bottom at 2.55).
  p.waypoints = {{2.0, 2.7}, {8.0, 2.7}};
  p.mode = PedestrianMode::kOnce;
  p.model = PedestrianModel::kSocialForce;
  c.pedestrians = {p};
  Harness h(c);
  h.run(10.0);
  EXPECT_EQ(h.sim->truth().collisions, 0);  // a scripted walker on this path touches it
  EXPECT_GT(h.sim->truth().min_pedestrian_distance, 0.05);
  EXPECT_NEAR(h.sim->truth().pedestrians[0].position.x, 8.0, 0.4);  // it still got there
  c.pedestrians[0].model = PedestrianModel::kScripted;
  Harness scripted(c);
  scripted.run(10.0);
  EXPECT_EQ(scripted.sim->truth().collisions, 1);
  // A walker sent into a wall stops short of it.
  PedestrianConfig w = p;
  w.waypoints = {{5.0, 2.5}, {5.0, 6.0}};
  c.pedestrians = {w};
  c.robot.start = {1.0, 1.0, 0.0};
  Harness wall(c);
  wall.run(10.0);
  EXPECT_LT(wall.sim->truth().pedestrians[0].position.y, 5.0 - 0.15);
}

TEST(Pedestrians, TrajectoryReplaysWithLinearInterpolation) {
  WorldConfig c = testing::dynamicWorld();
  PedestrianConfig p;
  p.model = PedestrianModel::kTrajectory;
  p.trajectory = {{1.0, {2.0, 2.0}}, {2.0, {3.0, 2.0}}, {4.0, {3.0, 4.0}}};
  c.pedestrians = {p};
  Harness h(c);
  h.run(0.5);
  EXPECT_FALSE(h.sim->truth().pedestrians[0].active);  // not yet in the scene
  h.run(1.5);
  EXPECT_TRUE(h.sim->truth().pedestrians[0].active);
  EXPECT_NEAR(h.sim->truth().pedestrians[0].position.x, 2.5, 1e-9);
  EXPECT_NEAR(h.sim->truth().pedestrians[0].velocity.x, 1.0, 1e-9);
  h.run(3.0);
  EXPECT_NEAR(h.sim->truth().pedestrians[0].position.y, 3.0, 1e-9);
  h.run(4.5);
  EXPECT_FALSE(h.sim->truth().pedestrians[0].active);
}

}  // namespace
}  // namespace dmsnav::sim
