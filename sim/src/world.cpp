#include "world.hpp"

#include <cmath>
#include <limits>

#include "dmsnav/core/error.hpp"
#include "dmsnav/sim/ray_caster.hpp"

namespace dmsnav::sim {
namespace {

constexpr double kFar = 1e20;

// Felzenszwalb & Huttenlocher's exact 1D squared distance transform (lower envelope of
// parabolas), applied along rows then columns.
void distanceTransform1d(const std::vector<double>& f, std::vector<double>& d, std::vector<int>& v,
                         std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  int k = 0;
  v[0] = 0;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  const auto intersect = [&](int q, int p) {
    return ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * q - 2.0 * p);
  };
  for (int q = 1; q < n; ++q) {
    double s = intersect(q, v[k]);
    while (s <= z[k]) {
      --k;
      s = intersect(q, v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    d[q] = double(q - v[k]) * (q - v[k]) + f[v[k]];
  }
}

}  // namespace

World::World(const msg::OccupancyGrid& map, const std::vector<ObjectConfig>& objects)
    : map_(map), objects_(objects) {
  const double yaw = yawFromQuaternion(map.info.origin.orientation);
  if (std::abs(yaw) > 1e-9) {
    throw InputError("", 0, "map.origin", "a map origin with yaw 0", std::to_string(yaw));
  }
  if (map.info.width == 0 || map.info.height == 0 || !(map.info.resolution > 0.0F) ||
      map.data.size() != std::size_t{map.info.width} * map.info.height) {
    throw InputError("", 0, "map", "a non-empty occupancy grid with a positive resolution");
  }
  width_ = static_cast<int>(map.info.width);
  height_ = static_cast<int>(map.info.height);
  resolution_ = map.info.resolution;
  origin_ = {map.info.origin.position.x, map.info.origin.position.y};
  solid_.resize(map.data.size());
  for (std::size_t i = 0; i < map.data.size(); ++i) solid_[i] = isSolidCell(map.data[i]) ? 1 : 0;
  buildDistanceField();
  for (const ObjectConfig& o : objects_) {
    if (o.shape == ObjectShape::kBox) {
      object_boxes_.push_back(Box::make(o.center, o.yaw, o.size.x / 2.0, o.size.y / 2.0));
    } else {
      object_boxes_.push_back(Box::make(o.center, 0.0, o.radius, o.radius));
    }
  }
}

void World::buildDistanceField() {
  const std::size_t w = static_cast<std::size_t>(width_), h = static_cast<std::size_t>(height_);
  std::vector<double> grid(w * h);
  for (std::size_t i = 0; i < grid.size(); ++i) grid[i] = solid_[i] != 0 ? 0.0 : kFar;
  const std::size_t n = std::max(w, h);
  std::vector<double> f, d;
  std::vector<int> v(n + 1);
  std::vector<double> z(n + 2);
  for (std::size_t x = 0; x < w; ++x) {  // columns
    f.assign(h, 0.0);
    d.assign(h, 0.0);
    for (std::size_t y = 0; y < h; ++y) f[y] = grid[y * w + x];
    distanceTransform1d(f, d, v, z);
    for (std::size_t y = 0; y < h; ++y) grid[y * w + x] = d[y];
  }
  for (std::size_t y = 0; y < h; ++y) {  // rows
    f.assign(grid.begin() + static_cast<long>(y * w),
             grid.begin() + static_cast<long>((y + 1) * w));
    d.assign(w, 0.0);
    distanceTransform1d(f, d, v, z);
    for (std::size_t x = 0; x < w; ++x) grid[y * w + x] = d[x];
  }
  field_.resize(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) {
    field_[i] = static_cast<float>(grid[i] >= kFar / 2 ? kFar : std::sqrt(grid[i]) * resolution_);
  }
}

bool World::cellOf(Vec2 p, int& x, int& y) const {
  const double fx = std::floor((p.x - origin_.x) / resolution_);
  const double fy = std::floor((p.y - origin_.y) / resolution_);
  if (fx < 0 || fy < 0 || fx >= width_ || fy >= height_) return false;
  x = static_cast<int>(fx);
  y = static_cast<int>(fy);
  return true;
}

double World::wallProximity(const Box& box, double care) const {
  int cx = 0, cy = 0;
  // Any point of the box is within radius() of its centre, and any point of the centre's cell
  // within res/sqrt(2) of the cell centre, as is any point of a solid cell of its centre: so
  // field - res*sqrt(2) - radius bounds the distance from below. (float: subtract a margin.)
  const double slack = resolution_ * std::sqrt(2.0) + box.radius() + 1e-4;
  if (cellOf(box.center, cx, cy)) {
    const double bound = fieldAt(cx, cy) - slack;
    if (bound >= care) return bound;
  }
  const Vec2 half = box.aabbHalf();
  const double reach_x = half.x + care + resolution_, reach_y = half.y + care + resolution_;
  const int x0 =
      std::max(0, static_cast<int>(std::floor((box.center.x - reach_x - origin_.x) / resolution_)));
  const int x1 = std::min(
      width_ - 1, static_cast<int>(std::floor((box.center.x + reach_x - origin_.x) / resolution_)));
  const int y0 =
      std::max(0, static_cast<int>(std::floor((box.center.y - reach_y - origin_.y) / resolution_)));
  const int y1 =
      std::min(height_ - 1,
               static_cast<int>(std::floor((box.center.y + reach_y - origin_.y) / resolution_)));
  double best = std::max(care, 0.0) + resolution_;  // nothing nearer than this in the window
  const double half_cell = resolution_ / 2.0;
  const double cell_radius = resolution_ * 0.7072;
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      if (!solid(x, y)) continue;
      const Vec2 c{origin_.x + (x + 0.5) * resolution_, origin_.y + (y + 0.5) * resolution_};
      if (pointBoxDistance(c, box) - cell_radius >= best) continue;
      best = std::min(best, boxDistance(box, Box{c, 1.0, 0.0, half_cell, half_cell}));
      if (best <= 0.0) return 0.0;
    }
  }
  return best;
}

double World::objectDistance(std::size_t i, const Box& box) const {
  const ObjectConfig& o = objects_[i];
  if (o.shape == ObjectShape::kDisc)
    return std::max(pointBoxDistance(o.center, box) - o.radius, 0.0);
  return boxDistance(box, object_boxes_[i]);
}

Proximity World::staticProximity(const Box& box, double care) const {
  Proximity out{wallProximity(box, care), ContactKind::kWall};
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    const double bound =
        distance(box.center, object_boxes_[i].center) - box.radius() - object_boxes_[i].radius();
    // Far objects contribute their bound, so the result stays a lower bound beyond `care`.
    const double d = bound >= care ? bound : objectDistance(i, box);
    if (d < out.distance) out = {d, ContactKind::kObject};
  }
  return out;
}

double World::wallDistance(Vec2 p, Vec2& away) const {
  int x = 0, y = 0;
  away = {};
  if (!cellOf(p, x, y)) return kFar;
  const double here = fieldAt(x, y);
  if (here >= kFar / 2) return kFar;
  const auto at = [&](int i, int j) {
    i = std::clamp(i, 0, width_ - 1);
    j = std::clamp(j, 0, height_ - 1);
    return fieldAt(i, j);
  };
  away = Vec2{at(x + 1, y) - at(x - 1, y), at(x, y + 1) - at(x, y - 1)}.normalized();
  return std::max(here - resolution_ / 2.0, 0.0);
}

bool World::nearestObjectPoint(Vec2 p, Vec2& nearest) const {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    const ObjectConfig& o = objects_[i];
    Vec2 q{};
    if (o.shape == ObjectShape::kDisc) {
      const Vec2 d = p - o.center;
      q = d.norm() <= o.radius ? p : o.center + d.normalized() * o.radius;
    } else {
      q = nearestPointOnBox(p, object_boxes_[i]);
    }
    if (distance(p, q) < best) {
      best = distance(p, q);
      nearest = q;
    }
  }
  return !objects_.empty();
}

bool World::isBlocked(Vec2 p) const {
  int x = 0, y = 0;
  if (cellOf(p, x, y) && solid(x, y)) return true;
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    const ObjectConfig& o = objects_[i];
    if (o.shape == ObjectShape::kDisc ? distance(p, o.center) <= o.radius
                                      : pointBoxDistance(p, object_boxes_[i]) <= 0.0) {
      return true;
    }
  }
  return false;
}

}  // namespace dmsnav::sim
