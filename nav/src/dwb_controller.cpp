#include "dmsnav/nav/dwb_controller.hpp"

#include <algorithm>
#include <cmath>

#include "dmsnav/nav/critics/base_obstacle_critic.hpp"
#include "dmsnav/nav/critics/map_grid_critic.hpp"
#include "dmsnav/nav/critics/oscillation_critic.hpp"
#include "dmsnav/nav/critics/rotate_to_goal_critic.hpp"

namespace dmsnav::nav {

namespace {

constexpr double kEpsilon = 1e-5;

/// cos and sin of a small angle (|x| <= 0.25 rad) by their Taylor series to x^12 / x^13: the
/// truncation error is below 1e-16, and it is much cheaper than the library call made for every
/// step of every sampled trajectory while the velocity ramps.
void smallSinCos(double x, double& c, double& s) {
  const double x2 = x * x;
  c = 1.0 + x2 * (-1.0 / 2 +
                  x2 * (1.0 / 24 +
                        x2 * (-1.0 / 720 + x2 * (1.0 / 40320 +
                                                 x2 * (-1.0 / 3628800 + x2 * (1.0 / 479001600))))));
  s = x * (1.0 +
           x2 * (-1.0 / 6 +
                 x2 * (1.0 / 120 +
                       x2 * (-1.0 / 5040 + x2 * (1.0 / 362880 + x2 * (-1.0 / 39916800 +
                                                                      x2 * (1.0 / 6227020800)))))));
}

/// dwb_plugins projectVelocity: towards `target` at the acceleration / deceleration limit.
double projectVelocity(double v0, double accel, double decel, double dt, double target) {
  if (v0 < target) return std::min(target, v0 + accel * dt);
  return std::max(target, v0 + decel * dt);
}

/// dwb_plugins::OneDVelocityIterator, materialised.
std::vector<double> oneDSamples(double current, double min, double max, double accel, double decel,
                                double dt, int num_samples) {
  const double max_vel = projectVelocity(current, accel, decel, dt, max);
  const double min_vel = projectVelocity(current, accel, decel, dt, min);
  std::vector<double> out;
  if (std::fabs(min_vel - max_vel) < kEpsilon) {
    out.push_back(min_vel);
    return out;
  }
  const int n = std::max(2, num_samples);
  const double increment = (max_vel - min_vel) / std::max(1, n - 1);
  double value = min_vel;
  bool return_zero = true;
  while (value <= max_vel + kEpsilon) {
    out.push_back(value);
    if (return_zero && value < 0.0 && value + increment > 0.0 &&
        value + increment <= max_vel + kEpsilon) {
      out.push_back(0.0);  // the iterator visits an exact zero where the window crosses it
      return_zero = false;
    }
    value += increment;
  }
  return out;
}

std::unique_ptr<TrajectoryCritic> makeCritic(const CriticParams& c, const DwbParams& p) {
  using Kind = MapGridCritic::Kind;
  if (c.name == "BaseObstacle") return std::make_unique<BaseObstacleCritic>(c);
  if (c.name == "PathDist") return std::make_unique<MapGridCritic>(c, Kind::kPathDist);
  if (c.name == "GoalDist") return std::make_unique<MapGridCritic>(c, Kind::kGoalDist);
  if (c.name == "PathAlign") return std::make_unique<MapGridCritic>(c, Kind::kPathAlign);
  if (c.name == "GoalAlign") return std::make_unique<MapGridCritic>(c, Kind::kGoalAlign);
  if (c.name == "RotateToGoal") {
    return std::make_unique<RotateToGoalCritic>(c, p.xy_goal_tolerance, p.trans_stopped_velocity);
  }
  if (c.name == "Oscillation") return std::make_unique<OscillationCritic>(c);
  return nullptr;  // nav_params rejects unknown critic names
}

}  // namespace

DwbController::DwbController(const DwbParams& params) : params_(params) {
  for (const auto& c : params.critics) {
    if (auto critic = makeCritic(c, params)) critics_.push_back(std::move(critic));
  }
  // PathDist and PathAlign build the same grid: the later one in the list reuses it.
  MapGridCritic* first_path = nullptr;
  for (auto& c : critics_) {
    if (c->name() != "PathDist" && c->name() != "PathAlign") continue;
    auto* grid = static_cast<MapGridCritic*>(c.get());
    if (first_path == nullptr) {
      first_path = grid;
    } else {
      grid->shareGridWith(first_path);
    }
  }
}

void DwbController::setPlan(const std::vector<Pose2D>& plan) {
  plan_ = plan;
  for (auto& c : critics_) c->reset();
}

bool DwbController::isValidSpeed(double x, double y, double theta) const {
  // dwb_plugins::KinematicParameters::isValidSpeed.
  const double vmag_sq = x * x + y * y;
  if (params_.max_speed_xy >= 0.0 &&
      vmag_sq > params_.max_speed_xy * params_.max_speed_xy + kEpsilon) {
    return false;
  }
  if (params_.min_speed_xy >= 0.0 &&
      vmag_sq + kEpsilon < params_.min_speed_xy * params_.min_speed_xy &&
      params_.min_speed_theta >= 0.0 && std::fabs(theta) + kEpsilon < params_.min_speed_theta) {
    return false;
  }
  return !(vmag_sq == 0.0 && theta == 0.0);
}

std::vector<Pose2D> DwbController::velocitySamples(const Pose2D& current) const {
  // StandardTrajectoryGenerator::startNewIteration hands the iterator sim_time, not the control
  // period, as the acceleration time: the window is what the robot can reach within the whole
  // simulated horizon (dwb_plugins, Humble and later). With TurtleBot3 limits that is the whole
  // velocity range.
  const double acc_time = params_.sim_time;
  const auto xs = oneDSamples(current.x, params_.min_vel_x, params_.max_vel_x, params_.acc_lim_x,
                              params_.decel_lim_x, acc_time, params_.vx_samples);
  const auto ys = oneDSamples(current.y, params_.min_vel_y, params_.max_vel_y, params_.acc_lim_y,
                              params_.decel_lim_y, acc_time, params_.vy_samples);
  const auto ts =
      oneDSamples(current.theta, -params_.max_vel_theta, params_.max_vel_theta,
                  params_.acc_lim_theta, params_.decel_lim_theta, acc_time, params_.vtheta_samples);
  std::vector<Pose2D> out;
  out.reserve(xs.size() * ys.size() * ts.size());
  for (double x : xs) {
    for (double y : ys) {
      for (double t : ts) {
        if (isValidSpeed(x, y, t)) out.push_back({x, y, t});
      }
    }
  }
  return out;
}

Trajectory2D DwbController::generateTrajectory(const Pose2D& start, const Pose2D& start_vel,
                                               const Pose2D& cmd) const {
  Trajectory2D traj;
  generateTrajectory(start, start_vel, cmd, traj, nullptr, false);
  return traj;
}

bool DwbController::generateTrajectory(const Pose2D& start, const Pose2D& start_vel,
                                       const Pose2D& cmd, Trajectory2D& traj,
                                       const Costmap2D* costmap, bool stop_at_obstacle) const {
  traj.velocity = cmd;
  traj.poses.clear();
  traj.cells.clear();
  int steps = 0;
  if (params_.discretize_by_time) {
    steps = static_cast<int>(std::ceil(params_.sim_time / params_.time_granularity));
  } else {
    const double linear = std::hypot(cmd.x, cmd.y) * params_.sim_time;
    const double angular = std::fabs(cmd.theta) * params_.sim_time;
    steps = static_cast<int>(std::ceil(
        std::max(linear / params_.linear_granularity, angular / params_.angular_granularity)));
  }
  steps = std::max(steps, 1);
  const double dt = params_.sim_time / steps;
  traj.poses.reserve(static_cast<std::size_t>(steps) + 2);
  if (costmap != nullptr) traj.cells.reserve(static_cast<std::size_t>(steps) + 2);
  traj.all_on_grid = costmap != nullptr;
  const uint8_t* costs = costmap != nullptr ? costmap->data().data() : nullptr;
  // A value copy of the lookup: the stores into `traj` could alias the costmap's members.
  const CellIndexer indexer = costmap != nullptr ? costmap->indexer() : CellIndexer{};
  // false: the pose is off the grid or on a lethal / inscribed / unknown cell, which
  // BaseObstacle would reject (only checked when asked to stop there).
  auto push = [&](const Pose2D& p) {
    traj.poses.push_back(p);
    if (costs == nullptr) return true;
    const long cell = indexer.index(p.position());
    traj.all_on_grid = traj.all_on_grid && cell >= 0;
    traj.cells.push_back(cell);
    return !stop_at_obstacle ||
           (cell >= 0 && costs[static_cast<std::size_t>(cell)] < msg::kInscribedInflatedObstacle);
  };
  if (!push(start)) return false;
  Pose2D pose = start;
  Pose2D vel = start_vel;
  // Every sample of a cycle starts at the same pose: its heading's cos and sin are kept.
  if (start.theta != start_theta_) {
    start_theta_ = start.theta;
    start_cos_ = std::cos(start.theta);
    start_sin_ = std::sin(start.theta);
  }
  double c = start_cos_;
  double s = start_sin_;
  const double acc_x = params_.acc_lim_x, decel_x = params_.decel_lim_x;
  const double acc_y = params_.acc_lim_y, decel_y = params_.decel_lim_y;
  const double acc_t = params_.acc_lim_theta, decel_t = params_.decel_lim_theta;
  // Once the velocity has reached the command, every step turns by the same angle: the heading's
  // cosine and sine then advance by one fixed rotation instead of two library calls per step.
  // (projectVelocity leaves a velocity already at its target unchanged, so it is skipped then.)
  double step_turn = 0.0;
  double turn_c = 1.0;
  double turn_s = 0.0;
  for (int i = 0; i < steps; ++i) {
    if (vel.x != cmd.x) vel.x = projectVelocity(vel.x, acc_x, decel_x, dt, cmd.x);
    if (vel.y != cmd.y) vel.y = projectVelocity(vel.y, acc_y, decel_y, dt, cmd.y);
    if (vel.theta != cmd.theta)
      vel.theta = projectVelocity(vel.theta, acc_t, decel_t, dt, cmd.theta);
    pose.x += (vel.x * c - vel.y * s) * dt;
    pose.y += (vel.x * s + vel.y * c) * dt;
    const double turn = vel.theta * dt;
    pose.theta += turn;
    if (turn != step_turn) {
      step_turn = turn;
      if (std::fabs(turn) <= 0.25) {
        smallSinCos(turn, turn_c, turn_s);
      } else {
        turn_c = std::cos(turn);
        turn_s = std::sin(turn);
      }
    }
    const double next_c = c * turn_c - s * turn_s;
    s = s * turn_c + c * turn_s;
    c = next_c;
    if (!push(pose)) return false;
  }
  // Nav2 appends the final pose a second time when include_last_point is set.
  if (params_.include_last_point) push(pose);
  traj.end_cos = c;
  traj.end_sin = s;
  return true;
}

bool DwbController::transformPlan(const Costmap2D& costmap, const Pose2D& pose,
                                  const Pose2D& plan_to_local) {
  // DWBLocalPlanner::transformGlobalPlan (Humble), distances in the plan frame.
  transformed_.clear();
  if (plan_.empty()) return false;
  const Pose2D robot = plan_to_local.inverse().compose(pose);
  const double dist_threshold =
      std::max(costmap.sizeX(), costmap.sizeY()) * costmap.resolution() / 2.0;
  const double start_threshold =
      params_.prune_plan ? std::min(dist_threshold, params_.prune_distance) : dist_threshold;
  const double end_threshold = std::min(dist_threshold, params_.forward_prune_distance);
  // first_after_integrated_distance(prune_distance)
  std::size_t prune_point = plan_.size();
  double integrated = 0.0;
  for (std::size_t i = 1; i < plan_.size(); ++i) {
    integrated += distance(plan_[i - 1].position(), plan_[i].position());
    if (integrated > params_.prune_distance) {
      prune_point = i;
      break;
    }
  }
  std::size_t begin = prune_point;
  for (std::size_t i = 0; i < prune_point; ++i) {
    if (distance(robot.position(), plan_[i].position()) < start_threshold) {
      begin = i;
      break;
    }
  }
  std::size_t end = plan_.size();
  for (std::size_t i = begin; i < plan_.size(); ++i) {
    if (distance(robot.position(), plan_[i].position()) > end_threshold) {
      end = i;
      break;
    }
  }
  for (std::size_t i = begin; i < end; ++i) transformed_.push_back(plan_to_local.compose(plan_[i]));
  if (params_.prune_plan) plan_.erase(plan_.begin(), plan_.begin() + static_cast<long>(begin));
  return !transformed_.empty();
}

ControlResult DwbController::computeVelocityCommands(const Costmap2D& costmap, const Pose2D& pose,
                                                     const Pose2D& velocity,
                                                     const Pose2D& plan_to_local, Time now) {
  ControlResult result;
  const Pose2D goal = plan_.empty() ? pose : plan_to_local.compose(plan_.back());
  if (!transformPlan(costmap, pose, plan_to_local)) {
    result.error = ControlError::kEmptyPlan;  // "Resulting plan has 0 poses in it."
    return result;
  }
  const CriticData data{&costmap, pose, velocity, goal, &transformed_, now, ++cycle_};
  for (auto& c : critics_) c->prepare(data);
  double best_score = -1.0;
  // A trajectory BaseObstacle rejects can never be the best, whichever critic would have
  // stopped scoring it first (an earlier one rejecting it too, or short-circuiting it once worse
  // than the best): its generation stops at the first such pose. Only the legal / illegal
  // counts can differ from DWB's, by the short-circuited ones.
  bool stop_at_obstacle = false;
  for (const auto& c : critics_) {
    stop_at_obstacle = stop_at_obstacle || (c->name() == "BaseObstacle" && c->scale() != 0.0);
  }
  Trajectory2D traj;
  for (const Pose2D& twist : velocitySamples(velocity)) {
    if (!generateTrajectory(pose, velocity, twist, traj, &costmap, stop_at_obstacle)) {
      ++result.illegal;  // "Trajectory Hits Obstacle." / "Trajectory Goes Off Grid."
      continue;
    }
    double total = 0.0;
    bool legal = true;
    for (auto& c : critics_) {
      const double scale = c->scale();
      if (scale == 0.0) continue;
      const auto s = c->score(traj);
      if (!s) {
        legal = false;
        break;
      }
      total += *s * scale;
      if (params_.short_circuit_trajectory_evaluation && best_score > 0 && total > best_score) {
        break;
      }
    }
    if (!legal) {
      ++result.illegal;
      continue;
    }
    ++result.legal;
    if (best_score < 0 || total < best_score) {
      best_score = total;
      std::swap(result.best, traj);  // the old best's storage is reused for the next sample
    }
  }
  if (best_score < 0) {
    result.error = ControlError::kNoLegalTrajectory;
    return result;
  }
  result.cmd_vel = result.best.velocity;
  for (auto& c : critics_) c->debrief(*result.cmd_vel, now);
  return result;
}

}  // namespace dmsnav::nav
