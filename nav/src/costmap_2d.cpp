#include "dmsnav/nav/costmap_2d.hpp"

#include <algorithm>
#include <cmath>

namespace dmsnav::nav {

Costmap2D::Costmap2D(int size_x, int size_y, double resolution, Vec2 origin, uint8_t default_value)
    : default_value_(default_value) {
  resize(size_x, size_y, resolution, origin);
}

void Costmap2D::resize(int size_x, int size_y, double resolution, Vec2 origin) {
  size_x_ = std::max(size_x, 0);
  size_y_ = std::max(size_y, 0);
  resolution_ = resolution;
  inv_resolution_ = 1.0 / resolution;
  origin_ = origin;
  data_.assign(static_cast<std::size_t>(size_x_) * static_cast<std::size_t>(size_y_),
               default_value_);
}

Cell Costmap2D::worldToMapNoBounds(Vec2 world) const {
  return {static_cast<int>(std::floor((world.x - origin_.x) / resolution_)),
          static_cast<int>(std::floor((world.y - origin_.y) / resolution_))};
}

Cell Costmap2D::worldToMapEnforceBounds(Vec2 world) const {
  Cell c = worldToMapNoBounds(world);
  c.x = std::clamp(c.x, 0, std::max(size_x_ - 1, 0));
  c.y = std::clamp(c.y, 0, std::max(size_y_ - 1, 0));
  return c;
}

Vec2 Costmap2D::mapToWorld(Cell cell) const {
  return {origin_.x + (cell.x + 0.5) * resolution_, origin_.y + (cell.y + 0.5) * resolution_};
}

int Costmap2D::cellDistance(double distance) const {
  return static_cast<int>(std::max(0.0, std::ceil(distance / resolution_)));
}

void Costmap2D::resetMap(int x0, int y0, int xn, int yn) {
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  xn = std::min(xn, size_x_);
  yn = std::min(yn, size_y_);
  for (int y = y0; y < yn; ++y) {
    std::fill(data_.begin() + static_cast<long>(index(x0, y)),
              data_.begin() + static_cast<long>(index(x0, y)) + std::max(xn - x0, 0),
              default_value_);
  }
}

void Costmap2D::updateOrigin(Vec2 new_origin) {
  // Whole-cell shift, as Nav2 does, so cell boundaries stay on the same world lattice.
  const int cell_ox = static_cast<int>((new_origin.x - origin_.x) / resolution_);
  const int cell_oy = static_cast<int>((new_origin.y - origin_.y) / resolution_);
  if (cell_ox == 0 && cell_oy == 0) return;
  std::vector<uint8_t> fresh(data_.size(), default_value_);
  for (int y = 0; y < size_y_; ++y) {
    const int old_y = y + cell_oy;
    if (old_y < 0 || old_y >= size_y_) continue;
    for (int x = 0; x < size_x_; ++x) {
      const int old_x = x + cell_ox;
      if (old_x < 0 || old_x >= size_x_) continue;
      fresh[index(x, y)] = data_[index(old_x, old_y)];
    }
  }
  data_.swap(fresh);
  origin_ = {origin_.x + cell_ox * resolution_, origin_.y + cell_oy * resolution_};
}

msg::Costmap Costmap2D::toMsg(Time stamp, const std::string& frame_id) const {
  msg::Costmap m;
  m.header.stamp = stamp;
  m.header.frame_id = frame_id;
  m.metadata.map_load_time = stamp;
  m.metadata.resolution = static_cast<float>(resolution_);
  m.metadata.width = static_cast<uint32_t>(size_x_);
  m.metadata.height = static_cast<uint32_t>(size_y_);
  m.metadata.origin = msg::toPose(Pose2D{origin_.x, origin_.y, 0.0});
  m.data = data_;
  return m;
}

}  // namespace dmsnav::nav
