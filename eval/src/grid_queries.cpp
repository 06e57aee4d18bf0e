#include "grid_queries.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace dmsnav::eval {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// "No obstacle" as a large finite value: the lower-envelope arithmetic below stays finite.
constexpr double kFar = 1e18;

// One dimension of the squared Euclidean distance transform (Felzenszwalb & Huttenlocher,
// "Distance Transforms of Sampled Functions", 2012): the lower envelope of parabolas rooted at
// each sample.
void distanceTransform1d(const std::vector<double>& f, std::vector<double>& d) {
  const std::size_t n = f.size();
  std::vector<std::size_t> v(n, 0);
  std::vector<double> z(n + 1, 0.0);
  auto intersection = [&](std::size_t q, std::size_t p) {
    const double qd = static_cast<double>(q), pd = static_cast<double>(p);
    return ((f[q] + qd * qd) - (f[p] + pd * pd)) / (2.0 * qd - 2.0 * pd);
  };
  std::size_t k = 0;
  z[0] = -kInf;
  z[1] = kInf;
  for (std::size_t q = 1; q < n; ++q) {
    double s = intersection(q, v[k]);
    while (s <= z[k]) {  // z[0] = -inf ends this loop at k = 0
      --k;
      s = intersection(q, v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInf;
  }
  k = 0;
  for (std::size_t q = 0; q < n; ++q) {
    while (z[k + 1] < static_cast<double>(q)) ++k;
    const double delta = static_cast<double>(q) - static_cast<double>(v[k]);
    d[q] = f[v[k]] + delta * delta;
  }
}

bool segmentPassable(const GridView& grid, const std::vector<uint8_t>& passable, Vec2 a, Vec2 b) {
  const double length = distance(a, b);
  const int steps = std::max(1, static_cast<int>(std::ceil(length / (grid.resolution() * 0.25))));
  for (int i = 0; i <= steps; ++i) {
    const Vec2 p = a + (b - a) * (static_cast<double>(i) / steps);
    const auto cell = grid.worldToCell(p);
    if (!cell || passable[grid.index(*cell)] == 0) return false;
  }
  return true;
}

}  // namespace

GridView::GridView(const msg::OccupancyGrid& grid, const std::vector<Polygon>& objects)
    : width_(static_cast<int>(grid.info.width)),
      height_(static_cast<int>(grid.info.height)),
      resolution_(static_cast<double>(grid.info.resolution)),
      origin_{grid.info.origin.position.x, grid.info.origin.position.y},
      blocked_(grid.data.size(), 0) {
  for (std::size_t i = 0; i < grid.data.size(); ++i) {
    const int value = grid.data[i];
    blocked_[i] = (value < 0 || value >= kOccupiedValue) ? 1 : 0;
  }
  for (const Polygon& object : objects) {
    if (object.empty()) continue;
    Vec2 lo = object.front(), hi = object.front();
    for (const Vec2& v : object) {
      lo = {std::min(lo.x, v.x), std::min(lo.y, v.y)};
      hi = {std::max(hi.x, v.x), std::max(hi.y, v.y)};
    }
    const int x0 = static_cast<int>(std::floor((lo.x - origin_.x) / resolution_)) - 1;
    const int x1 = static_cast<int>(std::floor((hi.x - origin_.x) / resolution_)) + 1;
    const int y0 = static_cast<int>(std::floor((lo.y - origin_.y) / resolution_)) - 1;
    const int y1 = static_cast<int>(std::floor((hi.y - origin_.y) / resolution_)) + 1;
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const Cell c{x, y};
        if (!inside(c)) continue;
        if (pointPolygonDistance(cellCenter(c), object) <= 0.5 * resolution_)
          blocked_[index(c)] = 1;
      }
    }
  }
}

std::optional<Cell> GridView::worldToCell(Vec2 p) const {
  const double fx = (p.x - origin_.x) / resolution_;
  const double fy = (p.y - origin_.y) / resolution_;
  if (!(fx >= 0.0) || !(fy >= 0.0)) return std::nullopt;
  const Cell c{static_cast<int>(fx), static_cast<int>(fy)};
  if (!inside(c)) return std::nullopt;
  return c;
}

Vec2 GridView::cellCenter(Cell c) const {
  return {origin_.x + (c.x + 0.5) * resolution_, origin_.y + (c.y + 0.5) * resolution_};
}

bool GridView::footprintFree(const Polygon& footprint, const Pose2D& pose) const {
  const Polygon placed = transformPolygon(footprint, pose);
  if (placed.empty()) return true;
  const double step = 0.5 * resolution_;
  auto pointFree = [&](Vec2 p) {
    const auto cell = worldToCell(p);
    return cell && !blocked(*cell);
  };
  for (std::size_t i = 0; i < placed.size(); ++i) {
    const Vec2 a = placed[i];
    const Vec2 b = placed[(i + 1) % placed.size()];
    const int steps = std::max(1, static_cast<int>(std::ceil(distance(a, b) / step)));
    for (int s = 0; s <= steps; ++s) {
      if (!pointFree(a + (b - a) * (static_cast<double>(s) / steps))) return false;
    }
  }
  Vec2 lo = placed.front(), hi = placed.front();
  for (const Vec2& v : placed) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y)};
  }
  for (double y = lo.y; y <= hi.y; y += step) {
    for (double x = lo.x; x <= hi.x; x += step) {
      if (pointInPolygon({x, y}, placed) && !pointFree({x, y})) return false;
    }
  }
  return true;
}

std::vector<double> GridView::clearance() const {
  // A blocked one-cell border stands for "outside the map".
  const int w = width_ + 2;
  const int h = height_ + 2;
  std::vector<double> grid(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), kFar);
  auto at = [w](int x, int y) { return static_cast<std::size_t>(y) * w + x; };
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (blocked({x - 1, y - 1})) grid[at(x, y)] = 0.0;
    }
  }
  std::vector<double> f, d;
  for (int x = 0; x < w; ++x) {  // columns
    f.assign(static_cast<std::size_t>(h), 0.0);
    d.assign(static_cast<std::size_t>(h), 0.0);
    for (int y = 0; y < h; ++y) f[static_cast<std::size_t>(y)] = grid[at(x, y)];
    distanceTransform1d(f, d);
    for (int y = 0; y < h; ++y) grid[at(x, y)] = d[static_cast<std::size_t>(y)];
  }
  for (int y = 0; y < h; ++y) {  // rows
    f.assign(static_cast<std::size_t>(w), 0.0);
    d.assign(static_cast<std::size_t>(w), 0.0);
    for (int x = 0; x < w; ++x) f[static_cast<std::size_t>(x)] = grid[at(x, y)];
    distanceTransform1d(f, d);
    for (int x = 0; x < w; ++x) grid[at(x, y)] = d[static_cast<std::size_t>(x)];
  }
  std::vector<double> out(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_));
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      out[index({x, y})] = std::sqrt(grid[at(x + 1, y + 1)]) * resolution_;
    }
  }
  return out;
}

std::vector<uint8_t> reachableCells(const GridView& grid, const std::vector<uint8_t>& passable,
                                    Cell from) {
  std::vector<uint8_t> seen(passable.size(), 0);
  if (!grid.inside(from) || passable[grid.index(from)] == 0) return seen;
  std::deque<Cell> queue{from};
  seen[grid.index(from)] = 1;
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const Cell n{c.x + dx, c.y + dy};
        if ((dx == 0 && dy == 0) || !grid.inside(n)) continue;
        const std::size_t i = grid.index(n);
        if (seen[i] != 0 || passable[i] == 0) continue;
        seen[i] = 1;
        queue.push_back(n);
      }
    }
  }
  return seen;
}

std::optional<double> shortestPathLength(const GridView& grid, Vec2 start, Vec2 goal,
                                         double min_clearance) {
  const auto start_cell = grid.worldToCell(start);
  const auto goal_cell = grid.worldToCell(goal);
  if (!start_cell || !goal_cell) return std::nullopt;
  const std::vector<double> clearance = grid.clearance();
  std::vector<uint8_t> passable(clearance.size(), 0);
  for (std::size_t i = 0; i < clearance.size(); ++i) {
    passable[i] = clearance[i] >= min_clearance ? 1 : 0;
  }
  passable[grid.index(*start_cell)] = 1;
  passable[grid.index(*goal_cell)] = 1;

  std::vector<double> dist(clearance.size(), kInf);
  std::vector<int64_t> parent(clearance.size(), -1);
  using Item = std::pair<double, std::size_t>;  // (distance, index): ties break by index
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  const std::size_t source = grid.index(*start_cell);
  const std::size_t target = grid.index(*goal_cell);
  dist[source] = 0.0;
  open.push({0.0, source});
  const double diagonal = grid.resolution() * std::sqrt(2.0);
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist[i]) continue;
    if (i == target) break;
    const Cell c = grid.cellAt(i);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const Cell n{c.x + dx, c.y + dy};
        if ((dx == 0 && dy == 0) || !grid.inside(n)) continue;
        const std::size_t j = grid.index(n);
        if (passable[j] == 0) continue;
        const double nd = d + ((dx != 0 && dy != 0) ? diagonal : grid.resolution());
        if (nd < dist[j]) {
          dist[j] = nd;
          parent[j] = static_cast<int64_t>(i);
          open.push({nd, j});
        }
      }
    }
  }
  if (std::isinf(dist[target])) return std::nullopt;

  std::vector<Vec2> points;
  for (int64_t i = static_cast<int64_t>(target); i >= 0; i = parent[static_cast<std::size_t>(i)]) {
    points.push_back(grid.cellCenter(grid.cellAt(static_cast<std::size_t>(i))));
  }
  std::reverse(points.begin(), points.end());
  points.front() = start;
  points.back() = goal;
  // Greedy line-of-sight shortcuts (string pulling) over the passable cells.
  double length = 0.0;
  std::size_t anchor = 0;
  while (anchor + 1 < points.size()) {
    std::size_t next = anchor + 1;
    while (next + 1 < points.size() &&
           segmentPassable(grid, passable, points[anchor], points[next + 1])) {
      ++next;
    }
    length += distance(points[anchor], points[next]);
    anchor = next;
  }
  return length;
}

}  // namespace dmsnav::eval
