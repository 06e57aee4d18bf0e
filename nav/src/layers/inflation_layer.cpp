#include "dmsnav/nav/layers/inflation_layer.hpp"

#include <algorithm>
#include <cmath>

#include "dmsnav/nav/layered_costmap.hpp"

namespace dmsnav::nav {

InflationLayer::InflationLayer(const LayerConfig& config, const LayerContext& context,
                               ParamReport& report)
    : Layer(config.name), costmap_(context.costmap) {
  ParamSection p(config.params, config.path, report);
  p.text("plugin", config.plugin);
  params_.enabled = p.flag("enabled", true);
  params_.inflation_radius = p.number("inflation_radius", 0.55, 0.0, 100.0, "m");
  params_.cost_scaling_factor = p.number("cost_scaling_factor", 10.0, 0.0, 1e6, "1/m");
  params_.inflate_unknown = p.flag("inflate_unknown", false);
  params_.inflate_around_unknown = p.flag("inflate_around_unknown", false);
  p.finish();
  setEnabled(params_.enabled);
}

InflationLayer::InflationLayer(const InflationLayerParams& params, LayeredCostmap& costmap)
    : Layer("inflation_layer"), params_(params), costmap_(&costmap) {}

void InflationLayer::matchSize(const Costmap2D& master) {
  seen_.assign(static_cast<std::size_t>(master.sizeX()) * master.sizeY(), 0);
  need_reinflation_ = true;
  computeCaches();
}

void InflationLayer::onFootprintChanged() {
  computeCaches();
  need_reinflation_ = true;
}

uint8_t InflationLayer::computeCost(double distance_cells) const {
  if (distance_cells == 0.0) return msg::kLethalObstacle;
  const double d = distance_cells * resolution_;
  if (d <= inscribed_radius_) return msg::kInscribedInflatedObstacle;
  const double factor = std::exp(-1.0 * params_.cost_scaling_factor * (d - inscribed_radius_));
  return static_cast<uint8_t>((msg::kInscribedInflatedObstacle - 1) * factor);
}

void InflationLayer::computeCaches() {
  const Costmap2D& master = costmap_->costmap();
  if (master.resolution() <= 0.0) return;
  const int radius = master.cellDistance(params_.inflation_radius);
  if (resolution_ == master.resolution() && inscribed_radius_ == costmap_->inscribedRadius() &&
      radius == cell_inflation_radius_ && !cached_costs_.empty()) {
    return;  // the kernel is unchanged
  }
  resolution_ = master.resolution();
  inscribed_radius_ = costmap_->inscribedRadius();
  cell_inflation_radius_ = radius;
  const int n = cell_inflation_radius_ + 2;
  cached_costs_.assign(static_cast<std::size_t>(n) * n, 0);
  cached_distances_.assign(static_cast<std::size_t>(n) * n, 0.0);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double dist = std::hypot(i, j);
      cached_distances_[static_cast<std::size_t>(i) * n + j] = dist;
      cached_costs_[static_cast<std::size_t>(i) * n + j] = computeCost(dist);
    }
  }
  bins_.assign(static_cast<std::size_t>(n * n * 2 + 1), {});
}

Bounds InflationLayer::updateBounds(const Pose2D& /*robot*/, Bounds so_far) {
  if (need_reinflation_) {
    // Nav2 inflates the whole map after a reset or resize.
    const Costmap2D& m = costmap_->costmap();
    last_ = so_far;
    so_far.touch(m.origin().x, m.origin().y);
    so_far.touch(m.origin().x + m.sizeMetersX(), m.origin().y + m.sizeMetersY());
    need_reinflation_ = false;
    return so_far;
  }
  const Bounds current = so_far;
  if (!so_far.empty()) {
    so_far.min_x -= params_.inflation_radius;
    so_far.min_y -= params_.inflation_radius;
    so_far.max_x += params_.inflation_radius;
    so_far.max_y += params_.inflation_radius;
  }
  // Also re-inflate where last cycle's obstacles were, so their inflation is redrawn.
  if (!last_.empty()) {
    Bounds previous = last_;
    previous.min_x -= params_.inflation_radius;
    previous.min_y -= params_.inflation_radius;
    previous.max_x += params_.inflation_radius;
    previous.max_y += params_.inflation_radius;
    so_far.expand(previous);
  }
  last_ = current;
  return so_far;
}

void InflationLayer::updateCosts(Costmap2D& master, const CellWindow& window) {
  if (cell_inflation_radius_ == 0 || window.empty()) return;
  computeCaches();
  const int sx = master.sizeX();
  const int sy = master.sizeY();
  if (seen_.size() != static_cast<std::size_t>(sx) * sy) {
    seen_.assign(static_cast<std::size_t>(sx) * sy, 0);
  }
  std::fill(seen_.begin(), seen_.end(), 0);
  const int r = cell_inflation_radius_;
  // Cells up to the inflation radius outside the window still influence costs inside it.
  const int min_i = std::max(0, window.min_x - r);
  const int min_j = std::max(0, window.min_y - r);
  const int max_i = std::min(sx, window.max_x + r);
  const int max_j = std::min(sy, window.max_y + r);
  auto& data = master.data();
  for (int j = min_j; j < max_j; ++j) {
    for (int i = min_i; i < max_i; ++i) {
      const uint8_t c = data[master.index(i, j)];
      if (c == msg::kLethalObstacle ||
          (params_.inflate_around_unknown && c == msg::kNoInformation)) {
        bins_[0].push_back({i, j, i, j});
      }
    }
  }
  const int n = r + 2;
  for (std::size_t level = 0; level < bins_.size(); ++level) {
    // Index-based: enqueue may append to later bins, never to this one.
    for (std::size_t k = 0; k < bins_[level].size(); ++k) {
      const QueuedCell cell = bins_[level][k];
      const std::size_t idx = master.index(cell.x, cell.y);
      if (seen_[idx]) continue;
      seen_[idx] = 1;
      const int dx = std::abs(cell.x - cell.src_x);
      const int dy = std::abs(cell.y - cell.src_y);
      const uint8_t cost = cached_costs_[static_cast<std::size_t>(dx) * n + dy];
      const uint8_t old = data[idx];
      // Humble writes only inside the update window, so layers after this one see no artifacts.
      const bool inside = cell.x >= window.min_x && cell.x < window.max_x &&
                          cell.y >= window.min_y && cell.y < window.max_y;
      if (inside) {
        if (old == msg::kNoInformation &&
            (params_.inflate_unknown ? cost > msg::kFreeSpace
                                     : cost >= msg::kInscribedInflatedObstacle)) {
          data[idx] = cost;
        } else {
          data[idx] = std::max(old, cost);
        }
      }
      auto enqueue = [&](int x, int y) {
        if (x < min_i || y < min_j || x >= max_i || y >= max_j) return;
        if (seen_[master.index(x, y)]) return;
        const int ex = std::abs(x - cell.src_x);
        const int ey = std::abs(y - cell.src_y);
        if (ex > r || ey > r) return;
        if (cached_distances_[static_cast<std::size_t>(ex) * n + ey] > r) return;
        // Never into a bucket already passed.
        const std::size_t target = std::max(level, static_cast<std::size_t>(ex * ex + ey * ey));
        bins_[target].push_back({x, y, cell.src_x, cell.src_y});
      };
      enqueue(cell.x - 1, cell.y);
      enqueue(cell.x + 1, cell.y);
      enqueue(cell.x, cell.y - 1);
      enqueue(cell.x, cell.y + 1);
    }
    bins_[level].clear();
  }
}

}  // namespace dmsnav::nav
