#include "amcl/likelihood_field.hpp"

#include <cmath>
#include <limits>

#include "dmsnav/core/error.hpp"

namespace dmsnav::nav::amcl {
namespace {

constexpr double kFar = 1e20;

/// One pass of the 1D squared distance transform (lower envelope of parabolas) over `f`, n long.
void transform1d(const std::vector<double>& f, std::size_t n, std::vector<double>& out,
                 std::vector<std::size_t>& v, std::vector<double>& z) {
  std::size_t k = 0;
  v[0] = 0;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  const auto intersection = [&](std::size_t q, std::size_t p) {
    const auto fq = static_cast<double>(q);
    const auto fp = static_cast<double>(p);
    return ((f[q] + fq * fq) - (f[p] + fp * fp)) / (2.0 * fq - 2.0 * fp);
  };
  for (std::size_t q = 1; q < n; ++q) {
    double s = intersection(q, v[k]);
    // z[0] is -inf, so this stops at k = 0 (kFar keeps every s finite).
    while (s <= z[k]) {
      --k;
      s = intersection(q, v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (std::size_t q = 0; q < n; ++q) {
    const auto fq = static_cast<double>(q);
    while (z[k + 1] < fq) ++k;
    const auto d = fq - static_cast<double>(v[k]);
    out[q] = d * d + f[v[k]];
  }
}

}  // namespace

std::vector<double> squaredDistanceTransform(const std::vector<bool>& occupied, uint32_t width,
                                             uint32_t height) {
  const std::size_t w = width;
  const std::size_t h = height;
  std::vector<double> grid(w * h);
  for (std::size_t i = 0; i < w * h; ++i) grid[i] = occupied[i] ? 0.0 : kFar;
  const std::size_t n = std::max(w, h);
  std::vector<double> f(n), out(n), z(n + 1);
  std::vector<std::size_t> v(n);
  for (std::size_t x = 0; x < w; ++x) {  // columns
    for (std::size_t y = 0; y < h; ++y) f[y] = grid[y * w + x];
    transform1d(f, h, out, v, z);
    for (std::size_t y = 0; y < h; ++y) grid[y * w + x] = out[y];
  }
  for (std::size_t y = 0; y < h; ++y) {  // rows
    for (std::size_t x = 0; x < w; ++x) f[x] = grid[y * w + x];
    transform1d(f, w, out, v, z);
    for (std::size_t x = 0; x < w; ++x) grid[y * w + x] = out[x];
  }
  return grid;
}

LikelihoodField::LikelihoodField(const msg::OccupancyGrid& map, double max_dist, double sigma_hit)
    : width_(map.info.width),
      height_(map.info.height),
      resolution_(map.info.resolution),
      inv_resolution_(1.0 / map.info.resolution),
      origin_x_(map.info.origin.position.x),
      origin_y_(map.info.origin.position.y) {
  DMSNAV_ASSERT(resolution_ > 0.0 && sigma_hit > 0.0 && max_dist >= 0.0);
  const std::size_t cells = static_cast<std::size_t>(width_) * height_;
  DMSNAV_ASSERT(map.data.size() == cells);
  std::vector<bool> occupied(cells);
  for (std::size_t i = 0; i < cells; ++i) {
    occupied[i] = map.data[i] == 100;
    if (map.data[i] == 0) free_cells_.push_back(static_cast<uint32_t>(i));
  }
  const std::vector<double> squared = squaredDistanceTransform(occupied, width_, height_);
  const double denom = 2.0 * sigma_hit * sigma_hit;
  distance_.resize(cells);
  gaussian_.resize(cells);
  for (std::size_t i = 0; i < cells; ++i) {
    const double d = std::min(std::sqrt(squared[i]) * resolution_, max_dist);
    distance_[i] = d;
    gaussian_[i] = std::exp(-(d * d) / denom);
  }
  off_map_ = std::exp(-(max_dist * max_dist) / denom);
}

Vec2 LikelihoodField::freeCellCentre(uint64_t index) const {
  const uint32_t cell = free_cells_[index];
  const uint32_t i = cell % width_;
  const uint32_t j = cell / width_;
  return {origin_x_ + (i + 0.5) * resolution_, origin_y_ + (j + 0.5) * resolution_};
}

}  // namespace dmsnav::nav::amcl
