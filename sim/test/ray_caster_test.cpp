#include "dmsnav/sim/ray_caster.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/sim_fixture.hpp"

namespace dmsnav::sim {
namespace {

TEST(RayCaster, WallSegmentsOfAClosedRoomAreItsFaces) {
  const WorldConfig room = testing::emptyRoom(2.0);
  const std::vector<Segment> segments = wallSegments(room.map);
  // A one-cell frame: 4 inner faces and 4 outer faces, each one maximal segment.
  EXPECT_EQ(segments.size(), 8u);
}

// The map's resolution is a float (nav_msgs), so walls sit within 1e-7 m of the decimal value.
TEST(RayCaster, BeamsMeasureTheExactDistanceToTheWalls) {
  const WorldConfig room = testing::emptyRoom(2.0);
  RayCaster caster(wallSegments(room.map), 360);
  std::vector<double> ranges;
  caster.cast({0.5, 1.0}, 0.0, 8.0, {}, {}, ranges);
  ASSERT_EQ(ranges.size(), 360u);
  EXPECT_NEAR(ranges[0], 1.5, 1e-6);    // +x to the wall at x = 2
  EXPECT_NEAR(ranges[180], 0.5, 1e-6);  // -x to x = 0
  EXPECT_NEAR(ranges[90], 1.0, 1e-6);   // +y
  EXPECT_NEAR(ranges[45], 1.0 / std::cos(degToRad(45.0)), 1e-6);
  // Rotating the fan rotates which beam sees what.
  caster.cast({0.5, 1.0}, kPi / 2.0, 8.0, {}, {}, ranges);
  EXPECT_NEAR(ranges[0], 1.0, 1e-6);
  EXPECT_NEAR(ranges[270], 1.5, 1e-6);
}

TEST(RayCaster, EveryBeamOfAClosedRoomHits) {
  const WorldConfig room = testing::emptyRoom(3.0);
  RayCaster caster(wallSegments(room.map), 360);
  std::vector<double> ranges;
  for (double yaw : {0.0, 0.3, -2.0, 3.1}) {
    caster.cast({0.7, 2.2}, yaw, 8.0, {}, {}, ranges);
    for (std::size_t i = 0; i < ranges.size(); ++i) {
      ASSERT_TRUE(std::isfinite(ranges[i])) << "beam " << i << " yaw " << yaw;
    }
  }
}

TEST(RayCaster, ABeamDoesNotMissADiscInItsPath) {
  RayCaster caster({}, 360);
  std::vector<double> ranges;
  // A 0.15 m pedestrian 2 m ahead and a second one behind it: the beam stops at the first.
  caster.cast({0.0, 0.0}, 0.0, 8.0, {}, {{{2.0, 0.0}, 0.15}, {{3.0, 0.0}, 0.15}}, ranges);
  EXPECT_NEAR(ranges[0], 1.85, 1e-9);
  // Its angular half-width is asin(0.15 / 2) = 4.3 deg: beams 1..4 hit, beam 5 and 355 see past.
  for (int i : {1, 2, 3, 4, 356, 359}) EXPECT_TRUE(std::isfinite(ranges[i])) << i;
  EXPECT_FALSE(std::isfinite(ranges[5]));
  EXPECT_FALSE(std::isfinite(ranges[180]));
  // A small disc between two beams is not seen (a real LIDAR's angular resolution).
  caster.cast({0.0, 0.0}, 0.0, 8.0, {}, {{Vec2{5.0, 0.0}.rotated(degToRad(0.5)), 0.01}}, ranges);
  EXPECT_FALSE(std::isfinite(ranges[0]));
}

TEST(RayCaster, BoxFacesOccludeAndAreOneSided) {
  RayCaster caster(boxSegments({2.0, 0.0}, {0.4, 0.4}, 0.0), 360);
  std::vector<double> ranges;
  caster.cast({0.0, 0.0}, 0.0, 8.0, {}, {}, ranges);
  EXPECT_NEAR(ranges[0], 1.8, 1e-9);                  // the near face, not the far one
  caster.cast({2.0, 0.0}, 0.0, 8.0, {}, {}, ranges);  // inside: faces seen from behind
  EXPECT_FALSE(std::isfinite(ranges[0]));
}

TEST(RayCaster, BeyondMaxRangeIsInfinity) {
  RayCaster caster(boxSegments({9.0, 0.0}, {0.4, 0.4}, 0.0), 360);
  std::vector<double> ranges;
  caster.cast({0.0, 0.0}, 0.0, 8.0, {}, {}, ranges);
  EXPECT_TRUE(std::isinf(ranges[0]));
}

}  // namespace
}  // namespace dmsnav::sim
