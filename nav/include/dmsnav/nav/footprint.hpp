#pragma once
/// Robot footprints and footprint costs (nav2_costmap_2d/footprint.hpp and
/// nav2_costmap_2d::FootprintCollisionChecker).

#include <cstdint>
#include <string>
#include <type_traits>

#include "dmsnav/core/geometry.hpp"
#include "dmsnav/nav/costmap_2d.hpp"

namespace dmsnav::nav {

/// Nav2's 16-vertex circle for a `robot_radius` footprint (makeFootprintFromRadius).
Polygon footprintFromRadius(double radius);
/// Moves every vertex outwards by `padding` along each axis (Nav2's padFootprint).
Polygon padFootprint(const Polygon& footprint, double padding);
/// Parses Nav2's footprint string "[[x, y], [x, y], ...]" (at least 3 points); nothing on error.
std::optional<Polygon> parseFootprint(const std::string& text);

/// Calls `visit(x, y)` for every cell of the Bresenham line from `a` to `b`, both included. A
/// visitor that returns bool stops the walk by returning false.
template <typename Visit>
void forEachLineCell(Cell a, Cell b, Visit&& visit) {
  int dx = b.x - a.x;
  int dy = b.y - a.y;
  const int sx = dx >= 0 ? 1 : -1;
  const int sy = dy >= 0 ? 1 : -1;
  dx = dx >= 0 ? dx : -dx;
  dy = dy >= 0 ? dy : -dy;
  int x = a.x;
  int y = a.y;
  int err = dx - dy;
  while (true) {
    if constexpr (std::is_same_v<std::invoke_result_t<Visit&, int, int>, bool>) {
      if (!visit(x, y)) break;
    } else {
      visit(x, y);
    }
    if (x == b.x && y == b.y) break;
    const int e2 = 2 * err;
    if (e2 > -dy) {
      err -= dy;
      x += sx;
    }
    if (e2 < dx) {
      err += dx;
      y += sy;
    }
  }
}

/// The highest cost under the footprint's outline at `pose` (FootprintCollisionChecker::
/// footprintCostAtPose): kLethalObstacle when any vertex is off the grid.
uint8_t footprintCost(const Costmap2D& costmap, const Polygon& footprint, const Pose2D& pose);

}  // namespace dmsnav::nav
