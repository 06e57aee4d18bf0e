#include "dmsnav/nav/navfn_planner.hpp"

#include <algorithm>
#include <cmath>

namespace dmsnav::nav {

namespace {

// NavFn's constants (navfn.hpp).
constexpr float kCostObs = 254.0F;
constexpr float kCostNeutral = 50.0F;
constexpr float kCostFactor = 0.8F;
constexpr float kPathStep = 0.5F;
constexpr std::size_t kPriorityBufSize = 10000;         // PRIORITYBUFSIZE
constexpr float kPriorityIncrement = 2 * kCostNeutral;  // priInc

}  // namespace

const char* toString(PlanError error) {
  switch (error) {
    case PlanError::kNone:
      return "none";
    case PlanError::kStartOutsideMap:
      return "start outside the costmap";
    case PlanError::kGoalOutsideMap:
      return "goal outside the costmap";
    case PlanError::kNoValidPath:
      return "no valid path to the goal within tolerance";
    case PlanError::kInactive:
      return "planner server is not active";
    case PlanError::kUnknownPlanner:
      return "unknown planner id";
  }
  return "?";
}

void NavfnPlanner::setCosts(const Costmap2D& costmap, Cell robot) {
  nx_ = costmap.sizeX();
  ny_ = costmap.sizeY();
  const std::size_t n = static_cast<std::size_t>(nx_) * ny_;
  cost_.assign(n, kCostObs);
  for (int y = 0; y < ny_; ++y) {
    for (int x = 0; x < nx_; ++x) {
      // NavFn::setupNavFn: the outer border is an obstacle so the wavefront stays inside.
      if (x == 0 || y == 0 || x == nx_ - 1 || y == ny_ - 1) continue;
      // NavFn::setCostmap (ROS costs): into NavFn's unsigned char costs, truncated.
      const int c = costmap.cost(x, y);
      int v = static_cast<int>(kCostObs);
      if (c < msg::kInscribedInflatedObstacle) {
        v = static_cast<int>(kCostNeutral + kCostFactor * c);
        if (v >= static_cast<int>(kCostObs)) v = static_cast<int>(kCostObs) - 1;
      } else if (c == msg::kNoInformation && params_.allow_unknown) {
        v = static_cast<int>(kCostObs) - 1;
      }
      cost_[costmap.index(x, y)] = static_cast<float>(v);
    }
  }
  // navfn_planner clears the robot's own cell: it cannot be an obstacle.
  cost_[costmap.index(robot.x, robot.y)] = kCostNeutral;
}

bool NavfnPlanner::push(std::vector<int>& buffer, int n) {
  // NavFn's push_cur / push_next / push_over: not pending, not an obstacle, room in the
  // PRIORITYBUFSIZE buffer. Border cells are obstacles except perhaps the robot's own cell; they
  // are never queued, so updateCell's four neighbours always exist.
  const int x = n % nx_;
  const int y = n / nx_;
  if (x < 1 || y < 1 || x >= nx_ - 1 || y >= ny_ - 1) return false;
  if (pending_[n] || cost_[n] >= kCostObs || buffer.size() >= kPriorityBufSize) return false;
  buffer.push_back(n);
  pending_[n] = 1;
  return true;
}

void NavfnPlanner::updateCell(int n) {
  // NavFn::updateCell: the planar-wave approximation from the two best neighbours, then the
  // neighbours it can improve go to the current-threshold block or the overflow block. The
  // constants are NavFn's double literals (its arithmetic is mixed float / double).
  const float l = potential_[n - 1];
  const float r = potential_[n + 1];
  const float u = potential_[n - nx_];
  const float d = potential_[n + nx_];
  float tc = l < r ? l : r;
  float ta = u < d ? u : d;
  if (!(cost_[n] < kCostObs)) return;
  const float hf = cost_[n];
  float dc = tc - ta;
  if (dc < 0) {
    dc = -dc;
    ta = tc;
  }
  float pot = 0.0F;
  if (dc >= hf) {
    pot = ta + hf;
  } else {
    const float dd = dc / hf;
    const float v = static_cast<float>(-0.2301 * dd * dd + 0.5307 * dd + 0.7040);
    pot = ta + hf * v;
  }
  if (!(pot < potential_[n])) return;
  constexpr double kInvSqrt2 = 0.707106781;
  const float le = static_cast<float>(kInvSqrt2 * cost_[n - 1]);
  const float re = static_cast<float>(kInvSqrt2 * cost_[n + 1]);
  const float ue = static_cast<float>(kInvSqrt2 * cost_[n - nx_]);
  const float de = static_cast<float>(kInvSqrt2 * cost_[n + nx_]);
  potential_[n] = pot;
  std::vector<int>& block = pot < threshold_ ? next_ : over_;
  if (l > pot + le) push(block, n - 1);
  if (r > pot + re) push(block, n + 1);
  if (u > pot + ue) push(block, n - nx_);
  if (d > pot + de) push(block, n + nx_);
}

void NavfnPlanner::propagate(Cell robot, Cell goal) {
  // NavFn::calcNavFnDijkstra(atStart = true) as navfn_planner calls it: NavFn's goal is the
  // robot (the wave spreads from it) and its start is the goal; the propagation stops after the
  // first cycle that gives the goal cell a potential, or after max(nx ny / 20, nx + ny) cycles.
  const std::size_t n = static_cast<std::size_t>(nx_) * ny_;
  potential_.assign(n, kPotHigh);
  pending_.assign(n, 0);
  cur_.clear();
  next_.clear();
  over_.clear();
  threshold_ = kCostObs;
  const int origin = robot.y * nx_ + robot.x;
  const int target = goal.y * nx_ + goal.x;
  // initCost(k, 0)
  potential_[origin] = 0.0F;
  push(cur_, origin + 1);
  push(cur_, origin - 1);
  push(cur_, origin - nx_);
  push(cur_, origin + nx_);
  const int cycles = std::max(nx_ * ny_ / 20, nx_ + ny_);
  for (int cycle = 0; cycle < cycles; ++cycle) {
    if (cur_.empty() && next_.empty()) break;
    for (int c : cur_) pending_[c] = 0;
    for (int c : cur_) updateCell(c);
    std::swap(cur_, next_);
    next_.clear();
    if (cur_.empty()) {
      threshold_ += kPriorityIncrement;
      std::swap(cur_, over_);
      over_.clear();
    }
    if (potential_[target] < kPotHigh) break;
  }
}

float NavfnPlanner::potentialAt(Cell cell) const {
  if (cell.x < 0 || cell.y < 0 || cell.x >= nx_ || cell.y >= ny_) return kPotHigh;
  return potential_[static_cast<std::size_t>(cell.y) * nx_ + cell.x];
}

Vec2 NavfnPlanner::gradientAt(int n) const {
  // NavFn::gradCell: the descent direction, normalised.
  const float cv = potential_[n];
  float dx = 0.0F;
  float dy = 0.0F;
  const int x = n % nx_;
  const float l = x > 0 ? potential_[n - 1] : kPotHigh;
  const float r = x < nx_ - 1 ? potential_[n + 1] : kPotHigh;
  const float u = n >= nx_ ? potential_[n - nx_] : kPotHigh;
  const float d = n + nx_ < nx_ * ny_ ? potential_[n + nx_] : kPotHigh;
  if (cv >= kPotHigh) {
    if (l < kPotHigh)
      dx = -kCostObs;
    else if (r < kPotHigh)
      dx = kCostObs;
    if (u < kPotHigh)
      dy = -kCostObs;
    else if (d < kPotHigh)
      dy = kCostObs;
  } else {
    if (l < kPotHigh) dx += l - cv;
    if (r < kPotHigh) dx += cv - r;
    if (u < kPotHigh) dy += u - cv;
    if (d < kPotHigh) dy += cv - d;
  }
  const float norm = std::hypot(dx, dy);
  if (norm <= 0.0F) return {};
  return {dx / norm, dy / norm};
}

std::optional<std::vector<Vec2>> NavfnPlanner::tracePath(Cell from, Cell robot) const {
  // NavFn::calcPath: gradient descent in steps of half a cell, falling back to the lowest
  // 8-neighbour next to unreached cells or when the descent stalls.
  std::vector<Vec2> out;
  float px = static_cast<float>(from.x);
  float py = static_cast<float>(from.y);
  const int max_cycles = 4 * std::max(nx_, ny_);
  for (int cycle = 0; cycle < max_cycles * 4; ++cycle) {
    const int cx = static_cast<int>(px);
    const int cy = static_cast<int>(py);
    out.push_back({px, py});
    if (std::abs(cx - robot.x) <= 1 && std::abs(cy - robot.y) <= 1) {
      out.push_back({static_cast<float>(robot.x), static_cast<float>(robot.y)});
      return out;
    }
    if (cx < 1 || cy < 1 || cx >= nx_ - 1 || cy >= ny_ - 1) return std::nullopt;
    const int n = cy * nx_ + cx;
    bool near_unreached = false;
    for (int oy = -1; oy <= 1; ++oy) {
      for (int ox = -1; ox <= 1; ++ox) {
        near_unreached = near_unreached || potential_[n + oy * nx_ + ox] >= kPotHigh;
      }
    }
    const bool oscillating = out.size() > 2 && std::abs(out[out.size() - 3].x - px) < 0.01F &&
                             std::abs(out[out.size() - 3].y - py) < 0.01F;
    if (near_unreached || oscillating) {
      int best = n;
      for (int oy = -1; oy <= 1; ++oy) {
        for (int ox = -1; ox <= 1; ++ox) {
          const int m = n + oy * nx_ + ox;
          if (potential_[m] < potential_[best]) best = m;
        }
      }
      if (best == n || potential_[best] >= kPotHigh) return std::nullopt;
      px = static_cast<float>(best % nx_);
      py = static_cast<float>(best / nx_);
      continue;
    }
    // Bilinear interpolation of the four cell gradients around (px, py).
    const float fx = px - static_cast<float>(cx);
    const float fy = py - static_cast<float>(cy);
    const Vec2 g00 = gradientAt(n);
    const Vec2 g10 = gradientAt(n + 1);
    const Vec2 g01 = gradientAt(n + nx_);
    const Vec2 g11 = gradientAt(n + nx_ + 1);
    const double gx =
        (1 - fy) * ((1 - fx) * g00.x + fx * g10.x) + fy * ((1 - fx) * g01.x + fx * g11.x);
    const double gy =
        (1 - fy) * ((1 - fx) * g00.y + fx * g10.y) + fy * ((1 - fx) * g01.y + fx * g11.y);
    const double norm = std::hypot(gx, gy);
    if (norm <= 0.0) return std::nullopt;
    px += static_cast<float>(kPathStep * gx / norm);
    py += static_cast<float>(kPathStep * gy / norm);
  }
  return std::nullopt;
}

PlanResult NavfnPlanner::makePlan(const Costmap2D& costmap, const Pose2D& start,
                                  const Pose2D& goal) {
  PlanResult result;
  const auto robot = costmap.worldToMap(start.position());
  if (!robot) {
    result.error = PlanError::kStartOutsideMap;
    return result;
  }
  const auto goal_cell = costmap.worldToMap(goal.position());
  if (!goal_cell) {
    result.error = PlanError::kGoalOutsideMap;
    return result;
  }
  if (*robot == *goal_cell) {
    result.path.push_back(goal);  // Humble: a one-pose plan when start and goal share a cell
    return result;
  }
  setCosts(costmap, *robot);
  propagate(*robot, *goal_cell);
  // Tolerance search (NavfnPlanner::makePlan): the reachable point nearest to the goal.
  Vec2 best = goal.position();
  bool found = potentialAt(*goal_cell) < kPotHigh;
  if (!found && params_.tolerance > 0.0) {
    // The goal cell was never reached: search the cells the propagation did reach before its
    // cycle cap (and within its priority blocks' capacity), as navfn's tolerance search does.
    double best_sq = std::numeric_limits<double>::max();
    const double res = costmap.resolution();
    for (double y = goal.y - params_.tolerance; y <= goal.y + params_.tolerance; y += res) {
      for (double x = goal.x - params_.tolerance; x <= goal.x + params_.tolerance; x += res) {
        const auto c = costmap.worldToMap({x, y});
        if (!c || potentialAt(*c) >= kPotHigh) continue;
        const double sq = (x - goal.x) * (x - goal.x) + (y - goal.y) * (y - goal.y);
        if (sq < best_sq) {
          best_sq = sq;
          best = {x, y};
          found = true;
        }
      }
    }
  }
  if (!found) {
    result.error = PlanError::kNoValidPath;
    return result;
  }
  const Cell from = *costmap.worldToMap(best);
  const auto cells = tracePath(from, *robot);
  if (!cells) {
    result.error = PlanError::kNoValidPath;
    return result;
  }
  for (auto it = cells->rbegin(); it != cells->rend(); ++it) {
    const Vec2 w{costmap.origin().x + (it->x + 0.5) * costmap.resolution(),
                 costmap.origin().y + (it->y + 0.5) * costmap.resolution()};
    result.path.push_back({w.x, w.y, 0.0});
  }
  // smoothApproachToGoal: end exactly at the (tolerance-adjusted) goal with the goal heading.
  const Pose2D end{best.x, best.y, goal.theta};
  if (result.path.size() >= 2) {
    const Pose2D& second_last = result.path[result.path.size() - 2];
    const double d_last = distance(second_last.position(), result.path.back().position());
    const double d_goal = distance(second_last.position(), end.position());
    if (d_goal < d_last) {
      result.path.back() = end;
    } else {
      result.path.push_back(end);
    }
  } else {
    result.path.push_back(end);
  }
  if (params_.use_final_approach_orientation && result.path.size() >= 2) {
    const Pose2D& a = result.path[result.path.size() - 2];
    result.path.back().theta = std::atan2(end.y - a.y, end.x - a.x);
  }
  return result;
}

}  // namespace dmsnav::nav
