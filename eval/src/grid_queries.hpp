#pragma once
// Occupancy-grid queries the scenario loader and the runner need: footprint checks, clearance
// (exact Euclidean distance transform), reachability and shortest path length on the true map.
// Private to eval.

#include <cstdint>
#include <optional>
#include <vector>

#include "dmsnav/core/geometry.hpp"
#include "dmsnav/core/messages.hpp"

namespace dmsnav::eval {

/// Cell index pair; valid only inside the grid it came from.
struct Cell {
  int x{0};
  int y{0};
  bool operator==(const Cell&) const = default;
};

/// A read-only view of an OccupancyGrid plus extra blocked polygons (real objects) rasterised on
/// top. A cell is blocked when it is occupied (value >= kOccupiedValue), unknown (-1) or covered by
/// an object. Outside the grid counts as blocked.
class GridView {
 public:
  /// map_server's default occupied_thresh 0.65 maps to 65 in scale mode; trinary gives 100.
  static constexpr int kOccupiedValue = 65;

  explicit GridView(const msg::OccupancyGrid& grid, const std::vector<Polygon>& objects = {});

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  bool inside(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_; }
  std::optional<Cell> worldToCell(Vec2 p) const;
  Vec2 cellCenter(Cell c) const;
  bool containsPoint(Vec2 p) const { return worldToCell(p).has_value(); }
  bool blocked(Cell c) const { return !inside(c) || blocked_[index(c)] != 0; }
  /// True when every point of `footprint` placed at `pose` lies on unblocked cells (sampled at
  /// half the resolution over its area and along its edges).
  bool footprintFree(const Polygon& footprint, const Pose2D& pose) const;
  /// Metres from each cell centre to the nearest blocked cell centre (exact EDT, Felzenszwalb and
  /// Huttenlocher 2012); row-major like the grid.
  std::vector<double> clearance() const;
  std::size_t index(Cell c) const {
    return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(c.x);
  }
  Cell cellAt(std::size_t i) const {
    return {static_cast<int>(i % static_cast<std::size_t>(width_)),
            static_cast<int>(i / static_cast<std::size_t>(width_))};
  }

 private:
  int width_{0};
  int height_{0};
  double resolution_{0.05};
  Vec2 origin_{};
  std::vector<uint8_t> blocked_{};
};

/// Cells reachable from `from` through 8-connected cells where `passable` is true (BFS).
std::vector<uint8_t> reachableCells(const GridView& grid, const std::vector<uint8_t>& passable,
                                    Cell from);

/// Length of the shortest path from `start` to `goal` keeping the robot centre at least
/// `min_clearance` m from blocked cells: 8-connected Dijkstra, then line-of-sight shortcuts so the
/// 8-neighbourhood's zig-zag does not inflate it. Nothing when no such path exists.
std::optional<double> shortestPathLength(const GridView& grid, Vec2 start, Vec2 goal,
                                         double min_clearance);

}  // namespace dmsnav::eval
