#pragma once
// Oriented boxes and exact distances between them and to points: the footprint, the bumper
// plate, grid cells and box objects are all boxes.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "dmsnav/core/geometry.hpp"

namespace dmsnav::sim {

struct Box {
  Vec2 center{};
  double cos{1.0};
  double sin{0.0};
  double half_x{0.0};
  double half_y{0.0};

  static Box make(Vec2 center, double yaw, double half_x, double half_y) {
    return {center, std::cos(yaw), std::sin(yaw), half_x, half_y};
  }
  /// A box given in the frame `pose` (centre `local_center`, same yaw as the pose).
  static Box inFrame(const Pose2D& pose, Vec2 local_center, double half_x, double half_y) {
    return make(pose.transformPoint(local_center), pose.theta, half_x, half_y);
  }
  Vec2 toLocal(Vec2 p) const {
    const Vec2 d = p - center;
    return {cos * d.x + sin * d.y, -sin * d.x + cos * d.y};
  }
  Vec2 toWorld(Vec2 local) const {
    return {center.x + cos * local.x - sin * local.y, center.y + sin * local.x + cos * local.y};
  }
  std::array<Vec2, 4> corners() const {
    return {toWorld({half_x, half_y}), toWorld({-half_x, half_y}), toWorld({-half_x, -half_y}),
            toWorld({half_x, -half_y})};
  }
  /// Half extents of the axis-aligned bounding box.
  Vec2 aabbHalf() const {
    return {std::abs(cos) * half_x + std::abs(sin) * half_y,
            std::abs(sin) * half_x + std::abs(cos) * half_y};
  }
  /// Radius of the circumscribed circle.
  double radius() const { return std::sqrt(half_x * half_x + half_y * half_y); }
};

/// Distance from a point to the box, 0 inside.
inline double pointBoxDistance(Vec2 p, const Box& box) {
  const Vec2 l = box.toLocal(p);
  const double ex = std::max(std::abs(l.x) - box.half_x, 0.0);
  const double ey = std::max(std::abs(l.y) - box.half_y, 0.0);
  return std::sqrt(ex * ex + ey * ey);
}

/// The point of the box nearest to `p` (p itself when inside).
inline Vec2 nearestPointOnBox(Vec2 p, const Box& box) {
  const Vec2 l = box.toLocal(p);
  return box.toWorld(
      {std::clamp(l.x, -box.half_x, box.half_x), std::clamp(l.y, -box.half_y, box.half_y)});
}

/// True when the projections of a and b on every edge normal overlap (separating axis theorem).
inline bool boxesOverlap(const Box& a, const Box& b) {
  const auto separated = [](const Box& ref, const Box& other) {
    // In ref's frame ref spans [-half_x, half_x] x [-half_y, half_y].
    double min_x = std::numeric_limits<double>::infinity(), max_x = -min_x;
    double min_y = min_x, max_y = -min_x;
    for (const Vec2& c : other.corners()) {
      const Vec2 l = ref.toLocal(c);
      min_x = std::min(min_x, l.x);
      max_x = std::max(max_x, l.x);
      min_y = std::min(min_y, l.y);
      max_y = std::max(max_y, l.y);
    }
    return min_x > ref.half_x || max_x < -ref.half_x || min_y > ref.half_y || max_y < -ref.half_y;
  };
  return !separated(a, b) && !separated(b, a);
}

/// Exact distance between two boxes, 0 when they overlap. Between disjoint convex polygons the
/// nearest pair always involves a vertex of one of them.
inline double boxDistance(const Box& a, const Box& b) {
  if (boxesOverlap(a, b)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (const Vec2& c : a.corners()) best = std::min(best, pointBoxDistance(c, b));
  for (const Vec2& c : b.corners()) best = std::min(best, pointBoxDistance(c, a));
  return best;
}

}  // namespace dmsnav::sim
