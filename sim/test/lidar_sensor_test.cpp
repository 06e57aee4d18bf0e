#include <gtest/gtest.h>

#include <cmath>

#include "dmsnav/core/messages.hpp"
#include "support/sim_fixture.hpp"

namespace dmsnav::sim {
namespace {

using testing::Harness;

msg::LaserScan firstScan(const WorldConfig& config) {
  Harness h(config);
  auto scans = h.bus.subscription<msg::LaserScan>("/scan", 10);
  h.run(0.0);
  const auto got = scans.take();
  EXPECT_EQ(got.size(), 1u);
  return got.empty() ? msg::LaserScan{} : got.front();
}

TEST(LidarSensor, PublishesA360BeamScanAt5Hz) {
  Harness h(testing::dynamicWorld());
  auto scans = h.bus.subscription<msg::LaserScan>("/scan", 100);
  h.run(2.0);
  const auto got = scans.take();
  ASSERT_EQ(got.size(), 11u);  // t = 0, 0.2, ..., 2.0
  const msg::LaserScan& s = got.back();
  EXPECT_EQ(s.header.frame_id, "base_scan");
  EXPECT_EQ(s.header.stamp, Time::fromSeconds(2.0));
  EXPECT_EQ(s.ranges.size(), 360u);
  EXPECT_FLOAT_EQ(s.range_min, 0.2F);
  EXPECT_FLOAT_EQ(s.range_max, 8.0F);
  EXPECT_NEAR(s.angle_increment, 2.0 * kPi / 360.0, 1e-7);
  // From (1, 2.5) facing +x: the west wall 1 m behind, the north wall 2.5 m to the left, and
  // the east wall 9 m ahead is out of range.
  EXPECT_NEAR(s.ranges[180], 1.0, 0.05);
  EXPECT_NEAR(s.ranges[90], 2.5, 0.05);
  EXPECT_TRUE(std::isinf(s.ranges[0]) && s.ranges[0] > 0);
}

TEST(LidarSensor, SeesAPedestrianInItsPath) {
  WorldConfig c = testing::dynamicWorld();
  const msg::LaserScan before = firstScan(c);
  c.pedestrians.push_back(testing::standingPedestrian({3.0, 2.5}, 0.15));
  const msg::LaserScan with = firstScan(c);
  EXPECT_TRUE(std::isinf(before.ranges[0]));
  EXPECT_NEAR(with.ranges[0], 3.0 - 1.0 - 0.15, 0.05);
  EXPECT_NEAR(with.ranges[2], 1.85, 0.06);
  EXPECT_TRUE(std::isinf(with.ranges[10]));
}

TEST(LidarSensor, ALowBoxIsInvisibleAndATallOneIsSeen) {
  WorldConfig c = testing::dynamicWorld();
  ObjectConfig box;
  box.shape = ObjectShape::kBox;
  box.center = {3.0, 2.5};
  box.size = {0.3, 0.3};
  box.height = 0.05;  // below the 0.2 m beam plane
  c.objects = {box};
  EXPECT_TRUE(std::isinf(firstScan(c).ranges[0]));
  c.objects[0].height = 0.5;
  EXPECT_NEAR(firstScan(c).ranges[0], 3.0 - 0.15 - 1.0, 0.05);
  ObjectConfig disc;
  disc.shape = ObjectShape::kDisc;
  disc.center = {1.0, 1.0};
  disc.radius = 0.2;
  disc.height = 1.0;
  c.objects = {disc};
  EXPECT_NEAR(firstScan(c).ranges[270], 1.5 - 0.2, 0.05);
}

TEST(LidarSensor, RangesCarryGaussianNoiseOfTheConfiguredSigma) {
  WorldConfig c = testing::emptyRoom(4.0);
  Harness h(c);
  auto scans = h.bus.subscription<msg::LaserScan>("/scan", 1000);
  h.run(40.0);
  // Beam 0 from the room centre sees the wall 2 m away; its readings scatter with sigma 0.01.
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (const auto& s : scans.take()) {
    const double e = s.ranges[0] - 2.0;
    sum += e;
    sum2 += e * e;
    ++n;
  }
  ASSERT_EQ(n, 201);
  const double mean = sum / n;
  const double sigma = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.003);
  EXPECT_NEAR(sigma, 0.01, 0.002);
}

}  // namespace
}  // namespace dmsnav::sim
