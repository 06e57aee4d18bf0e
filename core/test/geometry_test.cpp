#include "dmsnav/core/geometry.hpp"

#include <gtest/gtest.h>

namespace dmsnav {
namespace {

TEST(Geometry, NormalizeAngleIsHalfOpen) {
  EXPECT_DOUBLE_EQ(normalizeAngle(kPi), -kPi);
  EXPECT_NEAR(normalizeAngle(3 * kPi + 0.1), -kPi + 0.1, 1e-12);
  EXPECT_NEAR(normalizeAngle(-3 * kPi - 0.1), kPi - 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(normalizeAngle(0.5), 0.5);
}

TEST(Geometry, PoseComposeWithInverseIsIdentity) {
  const Pose2D p{1.0, -2.0, 0.7};
  const Pose2D id = p.compose(p.inverse());
  EXPECT_NEAR(id.x, 0.0, 1e-12);
  EXPECT_NEAR(id.y, 0.0, 1e-12);
  EXPECT_NEAR(id.theta, 0.0, 1e-12);
}

TEST(Geometry, ComposeMovesAlongHeading) {
  const Pose2D p{1.0, 1.0, kPi / 2};
  const Pose2D q = p.compose({1.0, 0.0, 0.0});
  EXPECT_NEAR(q.x, 1.0, 1e-12);
  EXPECT_NEAR(q.y, 2.0, 1e-12);
  const Vec2 back = p.inverseTransformPoint({q.x, q.y});
  EXPECT_NEAR(back.x, 1.0, 1e-12);
  EXPECT_NEAR(back.y, 0.0, 1e-12);
}

TEST(Geometry, QuaternionRoundTripsRollPitchYaw) {
  const auto q = quaternionFromRpy(0.2, -0.1, 2.5);
  const auto rpy = rpyFromQuaternion(q);
  EXPECT_NEAR(rpy.roll, 0.2, 1e-12);
  EXPECT_NEAR(rpy.pitch, -0.1, 1e-12);
  EXPECT_NEAR(rpy.yaw, 2.5, 1e-12);
}

TEST(Geometry, FootprintRadii) {
  const Polygon fp = rectangleFootprint(0.281, 0.306);
  EXPECT_NEAR(inscribedRadius(fp), 0.1405, 1e-12);
  EXPECT_NEAR(circumscribedRadius(fp), std::hypot(0.1405, 0.153), 1e-12);
}

TEST(Geometry, RayHitsSegmentAndCircle) {
  auto t = raySegmentIntersection({0, 0}, {1, 0}, {2, -1}, {2, 1});
  ASSERT_TRUE(t);
  EXPECT_DOUBLE_EQ(*t, 2.0);
  EXPECT_FALSE(raySegmentIntersection({0, 0}, {-1, 0}, {2, -1}, {2, 1}));
  auto c = rayCircleIntersection({0, 0}, {1, 0}, {3, 0}, 0.5);
  ASSERT_TRUE(c);
  EXPECT_DOUBLE_EQ(*c, 2.5);
  EXPECT_FALSE(rayCircleIntersection({0, 0}, {1, 0}, {3, 1}, 0.5));
}

TEST(Geometry, PolygonDistanceIsZeroOnOverlap) {
  const Polygon a = rectangleFootprint(1, 1);
  const Polygon b = transformPolygon(a, {0.5, 0, 0});
  const Polygon c = transformPolygon(a, {3, 0, 0});
  EXPECT_EQ(polygonDistance(a, b), 0.0);
  EXPECT_NEAR(polygonDistance(a, c), 2.0, 1e-12);
}

}  // namespace
}  // namespace dmsnav
