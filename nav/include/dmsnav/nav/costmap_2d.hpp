#pragma once
/// A 2D grid of Nav2 cost values (nav2_costmap_2d::Costmap2D): cells are half-open squares of
/// `resolution` metres, cell (0, 0)'s lower-left corner at `origin`, row-major from lower-left.

#include <cstdint>
#include <optional>
#include <vector>

#include "dmsnav/core/geometry.hpp"
#include "dmsnav/core/messages.hpp"

namespace dmsnav::nav {

/// A cell index pair; may lie outside the grid where a function says so.
struct Cell {
  int x{0};
  int y{0};
  bool operator==(const Cell&) const = default;
};

/// Costmap2D::worldToIndex by value: multiplies by the inverse resolution instead of dividing,
/// which can differ from worldToMap only for a point within one rounding error of a cell border.
struct CellIndexer {
  double origin_x{0.0};
  double origin_y{0.0};
  double inv_resolution{0.0};
  double size_x{0.0};
  double size_y{0.0};
  long row{0};
  /// The row-major cell index of `world`, or -1 off the grid.
  long index(Vec2 world) const {
    const double fx = (world.x - origin_x) * inv_resolution;
    const double fy = (world.y - origin_y) * inv_resolution;
    if (!(fx >= 0.0) || !(fy >= 0.0) || fx >= size_x || fy >= size_y) return -1;
    return static_cast<long>(static_cast<int>(fy)) * row + static_cast<int>(fx);
  }
};

class Costmap2D {
 public:
  Costmap2D() = default;
  /// `resolution` in metres per cell, `origin` in the costmap's frame.
  Costmap2D(int size_x, int size_y, double resolution, Vec2 origin, uint8_t default_value);

  /// Reallocates, filling with the default value.
  void resize(int size_x, int size_y, double resolution, Vec2 origin);
  int sizeX() const { return size_x_; }
  int sizeY() const { return size_y_; }
  double resolution() const { return resolution_; }
  Vec2 origin() const { return origin_; }
  double sizeMetersX() const { return size_x_ * resolution_; }
  double sizeMetersY() const { return size_y_ * resolution_; }
  uint8_t defaultValue() const { return default_value_; }
  void setDefaultValue(uint8_t value) { default_value_ = value; }

  bool inBounds(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < size_x_ && c.y < size_y_; }
  std::size_t index(int mx, int my) const {
    return static_cast<std::size_t>(my) * static_cast<std::size_t>(size_x_) +
           static_cast<std::size_t>(mx);
  }
  uint8_t cost(int mx, int my) const { return data_[index(mx, my)]; }
  void setCost(int mx, int my, uint8_t value) { data_[index(mx, my)] = value; }
  std::vector<uint8_t>& data() { return data_; }
  const std::vector<uint8_t>& data() const { return data_; }

  /// The cell containing `world`, or nothing when it is off the grid.
  std::optional<Cell> worldToMap(Vec2 world) const {
    if (world.x < origin_.x || world.y < origin_.y) return std::nullopt;
    const Cell c{static_cast<int>((world.x - origin_.x) / resolution_),
                 static_cast<int>((world.y - origin_.y) / resolution_)};
    if (!inBounds(c)) return std::nullopt;
    return c;
  }
  /// index(worldToMap(world)), or -1 off the grid: the DWB critics' per-pose lookup (see
  /// CellIndexer).
  long worldToIndex(Vec2 world) const { return indexer().index(world); }
  /// A value copy of what worldToIndex reads, for loops whose stores could otherwise alias the
  /// costmap's members (the compiler would then reload them at every step).
  CellIndexer indexer() const {
    return {origin_.x,
            origin_.y,
            inv_resolution_,
            static_cast<double>(size_x_),
            static_cast<double>(size_y_),
            static_cast<long>(size_x_)};
  }
  /// The cell containing `world`, possibly outside the grid.
  Cell worldToMapNoBounds(Vec2 world) const;
  /// The cell containing `world`, clamped onto the grid (Nav2's worldToMapEnforceBounds).
  Cell worldToMapEnforceBounds(Vec2 world) const;
  /// Centre of a cell.
  Vec2 mapToWorld(Cell cell) const;
  /// Cells covering `distance` metres, rounded up (Nav2's cellDistance).
  int cellDistance(double distance) const;

  /// Fills [x0, xn) x [y0, yn) with the default value.
  void resetMap(int x0, int y0, int xn, int yn);
  void resetAll() { resetMap(0, 0, size_x_, size_y_); }
  /// Moves the origin by whole cells towards `new_origin`, keeping the overlapping cells
  /// (Nav2's updateOrigin for rolling windows); new cells get the default value.
  void updateOrigin(Vec2 new_origin);

  /// The nav2_msgs/Costmap message of this grid.
  msg::Costmap toMsg(Time stamp, const std::string& frame_id) const;

 private:
  int size_x_{0};
  int size_y_{0};
  double resolution_{0.05};
  double inv_resolution_{20.0};
  Vec2 origin_{};
  uint8_t default_value_{msg::kFreeSpace};
  std::vector<uint8_t> data_{};
};

}  // namespace dmsnav::nav
