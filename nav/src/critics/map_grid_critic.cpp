#include "dmsnav/nav/critics/map_grid_critic.hpp"

#include <algorithm>
#include <cmath>

namespace dmsnav::nav {

namespace {

Pose2D forwardPose(const Pose2D& p, double d) {
  return {p.x + d * std::cos(p.theta), p.y + d * std::sin(p.theta), p.theta};
}

bool isObstacleCost(uint8_t c) {
  return c == msg::kLethalObstacle || c == msg::kInscribedInflatedObstacle ||
         c == msg::kNoInformation;
}

}  // namespace

std::vector<Pose2D> adjustPlanResolution(const std::vector<Pose2D>& plan, double resolution) {
  std::vector<Pose2D> out;
  if (plan.empty()) return out;
  out.push_back(plan.front());
  const double min_sq = resolution * resolution;
  for (std::size_t i = 1; i < plan.size(); ++i) {
    const Pose2D& a = out.back();
    const Pose2D& b = plan[i];
    const double sq = (b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y);
    if (sq > min_sq) {
      const int steps = static_cast<int>(std::ceil(std::sqrt(sq) / resolution));
      const Pose2D start = a;
      for (int k = 1; k < steps; ++k) {
        const double t = static_cast<double>(k) / steps;
        out.push_back({start.x + (b.x - start.x) * t, start.y + (b.y - start.y) * t, start.theta});
      }
    }
    out.push_back(b);
  }
  return out;
}

MapGridCritic::MapGridCritic(const CriticParams& params, Kind kind)
    : TrajectoryCritic(params), kind_(kind) {
  if (params.aggregation_type == "sum") aggregation_ = Aggregation::kSum;
  if (params.aggregation_type == "product") aggregation_ = Aggregation::kProduct;
  if (auto it = params.values.find("forward_point_distance"); it != params.values.end()) {
    forward_point_distance_ = it->second;
  }
}

void MapGridCritic::resetGrid() {
  const std::size_t n = static_cast<std::size_t>(costmap_->sizeX()) * costmap_->sizeY();
  obstacle_score_ = static_cast<double>(n);
  unreachable_score_ = obstacle_score_ + 1.0;
  values_.assign(n, unreachable_score_);
}

void MapGridCritic::propagate(std::vector<Cell> seeds) {
  // costmap_queue order: cells by their Euclidean distance to the seed they came from, kept in
  // buckets by squared cell distance (exact, and linear time).
  const int sx = costmap_->sizeX();
  const int sy = costmap_->sizeY();
  const std::size_t max_sq = static_cast<std::size_t>(sx) * sx + static_cast<std::size_t>(sy) * sy;
  if (bins_.size() < max_sq + 1) bins_.resize(max_sq + 1);
  seen_.assign(values_.size(), 0);
  for (const auto& s : seeds) bins_[0].push_back({s.x, s.y, s.x, s.y});
  std::size_t pending = seeds.size();
  for (std::size_t level = 0; level <= max_sq && pending > 0; ++level) {
    auto& bin = bins_[level];
    pending -= bin.size();
    for (std::size_t k = 0; k < bin.size(); ++k) {
      const QueuedCell it = bin[k];
      const std::size_t idx = costmap_->index(it.x, it.y);
      if (seen_[idx]) continue;
      seen_[idx] = 1;
      if (isObstacleCost(costmap_->cost(it.x, it.y))) {
        values_[idx] = obstacle_score_;  // MapGridQueue::validCellToQueue marks obstacles
        continue;
      }
      // propagateManhattanDistances: queued by Euclidean distance, valued by Manhattan distance.
      values_[idx] = std::abs(it.x - it.sx) + std::abs(it.y - it.sy);
      const int nbs[4][2] = {
          {it.x - 1, it.y}, {it.x + 1, it.y}, {it.x, it.y - 1}, {it.x, it.y + 1}};
      for (const auto& nb : nbs) {
        if (nb[0] < 0 || nb[1] < 0 || nb[0] >= sx || nb[1] >= sy) continue;
        if (seen_[costmap_->index(nb[0], nb[1])]) continue;
        const int dx = nb[0] - it.sx;
        const int dy = nb[1] - it.sy;
        // Never into a bucket already passed (a cell behind an obstacle can be nearer).
        const std::size_t target = std::max(level, static_cast<std::size_t>(dx * dx + dy * dy));
        bins_[target].push_back({nb[0], nb[1], it.sx, it.sy});
        ++pending;
      }
    }
    bin.clear();
  }
}

double MapGridCritic::scale() const {
  if (zero_scale_) return 0.0;
  const double resolution = costmap_ != nullptr ? costmap_->resolution() : 0.05;
  return resolution * 0.5 * TrajectoryCritic::scale();
}

bool MapGridCritic::prepare(const CriticData& data) {
  costmap_ = data.costmap;
  zero_scale_ = false;
  grid_ = &values_;
  grid_ready_ = false;
  if (kind_ == Kind::kPathAlign || kind_ == Kind::kGoalAlign) {
    const double dx = data.pose.x - data.goal.x;
    const double dy = data.pose.y - data.goal.y;
    if (dx * dx + dy * dy <= forward_point_distance_ * forward_point_distance_) {
      // "once we are close to goal, trying to keep the nose close to anything destabilizes"
      zero_scale_ = true;
      return true;
    }
  }
  prepared_cycle_ = data.cycle;
  if (share_from_ != nullptr && share_from_->grid_ready_ &&
      share_from_->prepared_cycle_ == data.cycle) {
    grid_ = share_from_->grid_;
    obstacle_score_ = share_from_->obstacle_score_;
    unreachable_score_ = share_from_->unreachable_score_;
    grid_ready_ = true;
    return true;
  }
  resetGrid();
  std::vector<Pose2D> plan = *data.plan;
  if (kind_ == Kind::kGoalAlign) {
    for (auto& p : plan) p = forwardPose(p, forward_point_distance_);
  }
  const std::vector<Pose2D> adjusted = adjustPlanResolution(plan, costmap_->resolution());
  std::vector<Cell> seeds;
  bool started = false;
  if (kind_ == Kind::kPathDist || kind_ == Kind::kPathAlign) {
    for (const auto& p : adjusted) {
      const auto c = costmap_->worldToMap(p.position());
      if (c && costmap_->cost(c->x, c->y) != msg::kNoInformation) {
        seeds.push_back(*c);
        started = true;
      } else if (started) {
        break;
      }
    }
  } else {
    std::optional<Cell> last;
    for (const auto& p : adjusted) {
      const auto c = costmap_->worldToMap(p.position());
      if (c) {
        last = c;
        started = true;
      } else if (started) {
        break;
      }
    }
    if (last) seeds.push_back(*last);
  }
  if (!started) return false;
  propagate(std::move(seeds));
  grid_ready_ = true;
  return true;
}

double MapGridCritic::valueAt(Cell cell) const { return (*grid_)[costmap_->index(cell.x, cell.y)]; }

std::optional<double> MapGridCritic::scorePose(const Pose2D& pose) const {
  const Pose2D p = (kind_ == Kind::kPathAlign || kind_ == Kind::kGoalAlign)
                       ? forwardPose(pose, forward_point_distance_)
                       : pose;
  const auto c = costmap_->worldToMap(p.position());
  if (!c) return std::nullopt;  // "Trajectory Goes Off Grid."
  return (*grid_)[costmap_->index(c->x, c->y)];
}

std::optional<double> MapGridCritic::score(const Trajectory2D& trajectory) {
  double total = aggregation_ == Aggregation::kProduct ? 1.0 : 0.0;
  for (const auto& pose : trajectory.poses) {
    const auto v = scorePose(pose);
    if (!v) return std::nullopt;
    // stop_on_failure (default true): obstacles and unreachable cells are illegal.
    if (*v == obstacle_score_ || *v == unreachable_score_) return std::nullopt;
    if (aggregation_ == Aggregation::kLast) {
      total = *v;
    } else if (aggregation_ == Aggregation::kSum) {
      total += *v;
    } else if (*v > 0) {
      total *= *v;
    }
  }
  return total;
}

}  // namespace dmsnav::nav
