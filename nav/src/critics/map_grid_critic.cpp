#include "dmsnav/nav/critics/map_grid_critic.hpp"

#include <algorithm>
#include <cmath>

namespace dmsnav::nav {

namespace {

Pose2D forwardPose(const Pose2D& p, double d) {
  return {p.x + d * std::cos(p.theta), p.y + d * std::sin(p.theta), p.theta};
}

}  // namespace

std::vector<Pose2D> adjustPlanResolution(const std::vector<Pose2D>& plan, double resolution) {
  std::vector<Pose2D> out;
  if (plan.empty()) return out;
  Pose2D last = plan.front();
  out.push_back(last);
  // "we can take holes in the plan smaller than 2 grid cells"
  const double min_sq = resolution * resolution * 4.0;
  for (std::size_t i = 1; i < plan.size(); ++i) {
    const Pose2D& loop = plan[i];
    const double sq = (loop.x - last.x) * (loop.x - last.x) + (loop.y - last.y) * (loop.y - last.y);
    if (sq > min_sq) {
      const double diff = std::sqrt(sq) - std::sqrt(min_sq);
      const int steps = static_cast<int>(diff / resolution) - 1;
      if (steps > 1) {
        const double n = static_cast<double>(steps);
        const double dx = (loop.x - last.x) / n;
        const double dy = (loop.y - last.y) / n;
        const double dt = (loop.theta - last.theta) / n;
        for (int j = 1; j < steps; ++j) {
          out.push_back({last.x + j * dx, last.y + j * dy, last.theta + j * dt});
        }
      }
    }
    out.push_back(loop);
    // Nav2 carries only x and y forward; `last.theta` stays the first pose's.
    last.x = loop.x;
    last.y = loop.y;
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
  // PathDist and GoalDist keep MapGridCritic's stop_on_failure; the align critics clear it.
  stop_on_failure_ = kind == Kind::kPathDist || kind == Kind::kGoalDist;
}

void MapGridCritic::resetGrid() {
  const std::size_t n = static_cast<std::size_t>(costmap_->sizeX()) * costmap_->sizeY();
  unreachable_score_ = static_cast<double>(n) + 1.0;  // obstacle_score_ = n is never assigned
  values_.assign(n, unreachable_score_);
}

void MapGridCritic::propagate() {
  // costmap_queue::CostmapQueue (manhattan = true) with Humble's MapGridQueue, which accepts
  // every cell, is a multi-source breadth-first spread in Manhattan order: a cell is claimed from
  // a neighbour popped at distance k, so it gets k + 1, and every cell nearer to some target is
  // claimed before it. Its value is therefore the Manhattan distance to the nearest target (ties
  // only change which target claims it). That is the L1 distance transform, computed here in
  // one forward and one backward raster pass (exact for the 4-neighbour metric);
  // MapGridCritic.PathGridEqualsCostmapQueueSpread checks it against the queue itself.
  const int sx = costmap_->sizeX();
  const int sy = costmap_->sizeY();
  double* v = values_.data();
  for (int y = 0; y < sy; ++y) {
    double* row = v + static_cast<std::size_t>(y) * sx;
    const double* below = y > 0 ? row - sx : nullptr;
    for (int x = 0; x < sx; ++x) {
      double best = row[x];
      if (x > 0) best = std::min(best, row[x - 1] + 1.0);
      if (below != nullptr) best = std::min(best, below[x] + 1.0);
      row[x] = best;
    }
  }
  for (int y = sy - 1; y >= 0; --y) {
    double* row = v + static_cast<std::size_t>(y) * sx;
    const double* above = y < sy - 1 ? row + sx : nullptr;
    for (int x = sx - 1; x >= 0; --x) {
      double best = row[x];
      if (x < sx - 1) best = std::min(best, row[x + 1] + 1.0);
      if (above != nullptr) best = std::min(best, above[x] + 1.0);
      row[x] = best;
    }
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
  if (kind_ == Kind::kPathAlign) {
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
    unreachable_score_ = share_from_->unreachable_score_;
    grid_ready_ = true;
    return true;
  }
  resetGrid();
  std::vector<Pose2D> plan = *data.plan;
  if (kind_ == Kind::kGoalAlign && !plan.empty()) {
    // GoalAlignCritic::prepare: only the last pose moves, towards the goal as seen from the robot.
    const double angle_to_goal = std::atan2(data.goal.y - data.pose.y, data.goal.x - data.pose.x);
    plan.back().x += forward_point_distance_ * std::cos(angle_to_goal);
    plan.back().y += forward_point_distance_ * std::sin(angle_to_goal);
  }
  const std::vector<Pose2D> adjusted = adjustPlanResolution(plan, costmap_->resolution());
  const bool whole_path = kind_ == Kind::kPathDist || kind_ == Kind::kPathAlign;
  std::optional<Cell> last;
  for (const auto& p : adjusted) {
    const auto c = costmap_->worldToMap(p.position());
    if (c && costmap_->cost(c->x, c->y) != msg::kNoInformation) {
      if (whole_path) values_[costmap_->index(c->x, c->y)] = 0.0;
      last = c;
    } else if (last) {
      break;
    }
  }
  if (!last) return false;  // "None of the points of the global plan were in the local costmap"
  if (whole_path) {
    propagate();
  } else {
    // One source and no obstacles in the queue: the spread gives every cell its Manhattan
    // distance to the local goal, so it is written directly.
    const int sx = costmap_->sizeX();
    const int sy = costmap_->sizeY();
    std::size_t i = 0;
    for (int y = 0; y < sy; ++y) {
      const int dy = std::abs(y - last->y);
      for (int x = 0; x < sx; ++x) values_[i++] = std::abs(x - last->x) + dy;
    }
  }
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
  if (trajectory.poses.empty()) return aggregation_ == Aggregation::kProduct ? 1.0 : 0.0;
  double total = aggregation_ == Aggregation::kProduct ? 1.0 : 0.0;
  std::size_t start = 0;
  if (aggregation_ == Aggregation::kLast && !stop_on_failure_) start = trajectory.poses.size() - 1;
  const bool forward = kind_ == Kind::kPathAlign || kind_ == Kind::kGoalAlign;
  if (!forward && aggregation_ == Aggregation::kLast && grid_ready_ &&
      trajectory.cells.size() == trajectory.poses.size() && trajectory.all_on_grid) {
    // A prepared grid has no unreachable cell (the spread covers the whole costmap) and every
    // pose is on the grid, so stop_on_failure finds nothing: the score is the last pose's.
    return (*grid_)[static_cast<std::size_t>(trajectory.cells.back())];
  }
  for (std::size_t i = start; i < trajectory.poses.size(); ++i) {
    std::optional<double> v;
    if (forward && i + 1 == trajectory.poses.size() &&
        trajectory.cells.size() == trajectory.poses.size()) {
      const Pose2D& p = trajectory.poses[i];
      const Vec2 ahead{p.x + forward_point_distance_ * trajectory.end_cos,
                       p.y + forward_point_distance_ * trajectory.end_sin};
      if (const long cell = costmap_->worldToIndex(ahead); cell >= 0) {
        v = (*grid_)[static_cast<std::size_t>(cell)];
      }
    } else if (forward) {
      v = scorePose(trajectory.poses[i]);
    } else if (const long cell = trajectoryCell(trajectory, i, *costmap_); cell >= 0) {
      v = (*grid_)[static_cast<std::size_t>(cell)];
    }
    if (!v) return std::nullopt;
    // "Trajectory Hits Unreachable Area." (no obstacle cell exists: nothing marks one)
    if (stop_on_failure_ && *v == unreachable_score_) return std::nullopt;
    if (aggregation_ == Aggregation::kLast) {
      total = *v;
    } else if (aggregation_ == Aggregation::kSum) {
      total += *v;
    } else if (total > 0) {
      total *= *v;
    }
  }
  return total;
}

}  // namespace dmsnav::nav
