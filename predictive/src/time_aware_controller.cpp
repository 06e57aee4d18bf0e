#include "dmsnav/predictive/time_aware_controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dmsnav/core/names.hpp"
#include "dmsnav/nav/costmap_node.hpp"

namespace dmsnav::predictive {

TimeAwareParams readTimeAwareParams(const nav::ControllerConfig& config, nav::ParamReport& report) {
  nav::ParamSection p(config.params, config.path, report);
  TimeAwareParams o;
  p.text("plugin", kTimeAwareControllerPlugin);
  o.tracks_topic = p.text("tracks_topic", o.tracks_topic);
  o.scan_topic = p.text("scan_topic", o.scan_topic);
  o.max_vel_x = p.number("max_vel_x", o.max_vel_x, 0.01, 100.0, "m/s");
  o.max_vel_theta = p.number("max_vel_theta", o.max_vel_theta, 0.01, 100.0, "rad/s");
  o.acc_lim_x = p.number("acc_lim_x", o.acc_lim_x, 0.01, 1e3, "m/s^2");
  o.decel_lim_x = p.number("decel_lim_x", o.decel_lim_x, -1e3, -0.01, "m/s^2");
  o.acc_lim_theta = p.number("acc_lim_theta", o.acc_lim_theta, 0.01, 1e3, "rad/s^2");
  o.horizon = p.number("horizon", o.horizon, 0.5, 60.0, "s");
  o.time_step = p.number("time_step", o.time_step, 0.02, 2.0, "s");
  o.speed_levels = static_cast<int>(p.integer("speed_levels", o.speed_levels, 1, 50));
  o.reverse_levels = static_cast<int>(p.integer("reverse_levels", o.reverse_levels, 0, 5));
  {
    // The search's table is (steps + 1) x bins x (levels + reverse + 1), bins at most
    // (levels + reverse) x steps + 1: bound it, so that a long horizon on a fine step is an
    // error and not gigabytes.
    const double steps = std::round(o.horizon / o.time_step);
    const double all = o.speed_levels + o.reverse_levels;
    const double cells = (steps + 1) * (all * steps + 1) * (all + 1);
    if (cells > 4e6) {
      p.raw(p.has("horizon")     ? "horizon"
            : p.has("time_step") ? "time_step"
                                 : "speed_levels")
          ->fail(
              "horizon / time_step, speed_levels and reverse_levels whose search table (steps + "
              "1) x (levels x steps + 1) x (levels + 1), levels counting both directions, stays "
              "within 4e6 cells",
              std::to_string(static_cast<long long>(cells)) + " cells");
    }
  }
  if (p.has("lateral_offsets")) {
    const YamlNode node = *p.raw("lateral_offsets");
    if (!node.isSequence()) node.fail("a non-empty list of offsets in m");
    o.lateral_offsets = node.asDoubles();
    if (o.lateral_offsets.empty()) node.fail("a non-empty list of offsets in m");
    for (double d : o.lateral_offsets) {
      if (std::fabs(d) > 5.0) node.fail("offsets within [-5, 5] m");
    }
  }
  o.offset_blend_distance =
      p.number("offset_blend_distance", o.offset_blend_distance, 0.05, 100.0, "m");
  o.offset_weight = p.number("offset_weight", o.offset_weight, 0.0, 1e6);
  o.switch_cost = p.number("switch_cost", o.switch_cost, 0.0, 1e6);
  o.early_progress_weight = p.number("early_progress_weight", o.early_progress_weight, 0.0, 1e6);
  o.conflict_cost = p.number("conflict_cost", o.conflict_cost, 0.0, 1e9);
  o.soft_conflict_cost = p.number("soft_conflict_cost", o.soft_conflict_cost, 0.0, 1e9);
  o.max_reverse_distance = p.number("max_reverse_distance", o.max_reverse_distance, 0.0, 5.0, "m");
  o.reverse_weight = p.number("reverse_weight", o.reverse_weight, 0.0, 1e6);
  o.turn_back_ratio = p.number("turn_back_ratio", o.turn_back_ratio, 0.0, 1.0);
  o.turn_back_memory = p.number("turn_back_memory", o.turn_back_memory, 0.0, 60.0, "s");
  o.turn_back_min_speed = p.number("turn_back_min_speed", o.turn_back_min_speed, 0.0, 10.0, "m/s");
  o.wait_buffer = p.number("wait_buffer", o.wait_buffer, 0.0, 10.0, "m");
  o.lane_presence_weight = p.number("lane_presence_weight", o.lane_presence_weight, 0.0, 1e6);
  o.robot_radius = p.number("robot_radius", o.robot_radius, 0.0, 10.0, "m");
  o.safety_margin = p.number("safety_margin", o.safety_margin, 0.0, 10.0, "m");
  o.uncertainty_scale = p.number("uncertainty_scale", o.uncertainty_scale, 0.0, 10.0);
  o.max_uncertainty = p.number("max_uncertainty", o.max_uncertainty, 0.0, 10.0, "m");
  o.lethal_cost = p.number("lethal_cost", o.lethal_cost, 1.0, 254.0, "cost");
  o.track_mask_padding = p.number("track_mask_padding", o.track_mask_padding, 0.0, 10.0, "m");
  o.track_mask_lag = p.number("track_mask_lag", o.track_mask_lag, 0.0, 10.0, "s");
  o.progress_weight = p.number("progress_weight", o.progress_weight, 0.0, 1e6);
  o.wait_weight = p.number("wait_weight", o.wait_weight, 0.0, 1e6);
  o.lane_wait_weight = p.number("lane_wait_weight", o.lane_wait_weight, 0.0, 1e6);
  o.end_in_lane_weight = p.number("end_in_lane_weight", o.end_in_lane_weight, 0.0, 1e6);
  o.lookahead_distance = p.number("lookahead_distance", o.lookahead_distance, 0.05, 10.0, "m");
  o.rotate_in_place_angle =
      p.number("rotate_in_place_angle", o.rotate_in_place_angle, 0.0, 3.2, "rad");
  o.rotate_gain = p.number("rotate_gain", o.rotate_gain, 0.01, 100.0);
  o.xy_goal_tolerance = p.number("xy_goal_tolerance", o.xy_goal_tolerance, 0.0, 10.0, "m");
  o.ttc_time = p.number("ttc_time", o.ttc_time, 0.0, 10.0, "s");
  o.ttc_debounce = static_cast<int>(p.integer("ttc_debounce", o.ttc_debounce, 1, 100));
  o.scan_timeout = p.number("scan_timeout", o.scan_timeout, 0.01, 100.0, "s");
  o.static_tolerance = p.number("static_tolerance", o.static_tolerance, 0.0, 10.0, "m");
  PredictorParams& pr = o.predictor;
  pr.horizon = o.horizon;
  pr.step = std::min(0.1, o.time_step);
  pr.acceleration_sigma =
      p.number("prediction_acceleration_sigma", pr.acceleration_sigma, 0.0, 100.0, "m/s^2");
  const std::string walls = p.text("prediction_wall_behavior", "turn");
  if (walls == "turn") {
    pr.wall_behavior = WallBehavior::kTurn;
  } else if (walls == "stop") {
    pr.wall_behavior = WallBehavior::kStop;
  } else if (walls == "ignore") {
    pr.wall_behavior = WallBehavior::kIgnore;
  } else {
    p.raw("prediction_wall_behavior")->fail("turn, stop or ignore", walls);
  }
  pr.wall_clearance = p.number("prediction_wall_clearance", pr.wall_clearance, 0.0, 10.0, "m");
  // A Nav2 file written for DWB sets these under the same id: the speed cap is honoured, the rest
  // is DWB's own and reported as not used by this controller.
  if (p.has("max_speed_xy")) {
    const double cap = p.number("max_speed_xy", o.max_vel_x, -1.0, 100.0, "m/s");
    if (cap > 0.0) o.max_vel_x = std::min(o.max_vel_x, cap);
  }
  p.unsupported({"min_vel_x",
                 "min_vel_y",
                 "max_vel_y",
                 "min_speed_xy",
                 "min_speed_theta",
                 "acc_lim_y",
                 "decel_lim_y",
                 "decel_lim_theta",
                 "vx_samples",
                 "vy_samples",
                 "vtheta_samples",
                 "sim_time",
                 "linear_granularity",
                 "angular_granularity",
                 "discretize_by_time",
                 "time_granularity",
                 "include_last_point",
                 "trans_stopped_velocity",
                 "short_circuit_trajectory_evaluation",
                 "prune_plan",
                 "prune_distance",
                 "forward_prune_distance",
                 "critics",
                 "debug_trajectory_details",
                 "transform_tolerance",
                 "stateful",
                 "publish_evaluation",
                 "publish_global_plan",
                 "publish_transformed_plan",
                 "publish_local_plan",
                 "publish_trajectories",
                 "publish_cost_grid_pc",
                 "marker_lifetime",
                 "trajectory_generator_name",
                 "goal_checker_name",
                 "default_critic_namespaces",
                 "shorten_transformed_plan"});
  for (const char* critic :
       {"BaseObstacle.", "ObstacleFootprint.", "GoalAlign.", "PathAlign.", "PathDist.", "GoalDist.",
        "RotateToGoal.", "Oscillation.", "PreferForward.", "Twirling."}) {
    p.unsupportedPrefix(critic);
  }
  p.finish();
  return o;
}

void registerTimeAwareController(nav::ControllerRegistry& registry) {
  registry.add(kTimeAwareControllerPlugin,
               [](const nav::ControllerConfig& c, const nav::ControllerContext& ctx,
                  nav::ParamReport& report) -> std::unique_ptr<nav::LocalController> {
                 return std::make_unique<TimeAwareController>(readTimeAwareParams(c, report),
                                                              ctx.bus, ctx.costmap);
               });
}

namespace {

/// A polyline with its cumulative arc length.
struct Polyline {
  std::vector<Vec2> points{};
  std::vector<double> s{};

  void push(Vec2 p) {
    s.push_back(points.empty() ? 0.0 : s.back() + distance(points.back(), p));
    points.push_back(p);
  }
  double length() const { return s.empty() ? 0.0 : s.back(); }
  std::size_t segment(double at) const {
    const auto it = std::upper_bound(s.begin(), s.end(), at);
    std::size_t i = it == s.begin() ? 0 : static_cast<std::size_t>(it - s.begin()) - 1;
    return std::min(i, points.size() >= 2 ? points.size() - 2 : 0);
  }
  Vec2 at(double at) const {
    if (points.size() < 2) return points.empty() ? Vec2{} : points.front();
    at = std::clamp(at, 0.0, length());
    const std::size_t i = segment(at);
    const double len = s[i + 1] - s[i];
    const double f = len > 1e-12 ? (at - s[i]) / len : 0.0;
    return points[i] + (points[i + 1] - points[i]) * f;
  }
  Vec2 tangent(double at) const {
    if (points.size() < 2) return {1.0, 0.0};
    const std::size_t i = segment(std::clamp(at, 0.0, length()));
    const Vec2 d = points[i + 1] - points[i];
    const double n = d.norm();
    return n > 1e-12 ? d * (1.0 / n) : Vec2{1.0, 0.0};
  }
};

constexpr char kSoft = 1;
constexpr char kHard = 2;
constexpr char kStatic = 3;

double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

bool insideConvex(const Polygon& poly, Vec2 p) {
  if (poly.size() < 3) return false;
  bool pos = false;
  bool neg = false;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 a = poly[i];
    const Vec2 b = poly[(i + 1) % poly.size()];
    const double c = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
    pos = pos || c > 0.0;
    neg = neg || c < 0.0;
  }
  return !(pos && neg);
}

}  // namespace

struct TimeAwareController::Candidate {
  double offset{0.0};
  Polyline path{};
  std::vector<double> ref_s{};  ///< the reference's arc length at each point: progress
  /// The progress (reference arc length) at candidate arc length `at`.
  double progressAt(double at) const {
    if (path.points.size() < 2) return 0.0;
    at = std::clamp(at, 0.0, path.length());
    const std::size_t i = path.segment(at);
    const double len = path.s[i + 1] - path.s[i];
    const double f = len > 1e-12 ? (at - path.s[i]) / len : 0.0;
    return ref_s[i] + (ref_s[i + 1] - ref_s[i]) * f;
  }
};

TimeAwareController::TimeAwareController(const TimeAwareParams& params, Bus* bus,
                                         const nav::CostmapNode* costmap)
    : params_(params),
      bus_(bus),
      costmap_node_(costmap),
      turn_back_(params.turn_back_ratio, params.turn_back_memory, params.turn_back_min_speed) {
  if (bus_ == nullptr) return;
  tf_ = std::make_unique<TransformBuffer>(*bus_);
  bus_->subscribe<msg::OccupancyGrid>(names::kMap, [this](const msg::OccupancyGrid& m) {
    field_ = std::make_shared<const ObstacleField>(m);
  });
  if (const msg::OccupancyGrid* map = bus_->latest<msg::OccupancyGrid>(names::kMap)) {
    field_ = std::make_shared<const ObstacleField>(*map);
  }
}

void TimeAwareController::setPlan(const std::vector<Pose2D>& plan) {
  plan_ = plan;
  plan_index_ = 0;
  goal_turning_ = false;
  previous_candidate_ = -1;
}

double RobotShape::distance(Vec2 centre, Vec2 heading, Vec2 p) const {
  const Vec2 rel = p - centre;
  const double x = rel.dot(heading);
  const double y = rel.x * -heading.y + rel.y * heading.x;
  if (radius > 0.0) return std::max(0.0, std::hypot(x, y) - radius);
  const double dx = std::max({min_x - x, x - max_x, 0.0});
  const double dy = std::max({min_y - y, y - max_y, 0.0});
  return std::hypot(dx, dy);
}

RobotShape TimeAwareController::robotShape() const {
  RobotShape shape;
  if (params_.robot_radius > 0.0 || costmap_node_ == nullptr ||
      costmap_node_->layered().footprint().size() < 3) {
    shape.radius = robotRadius();
    return shape;
  }
  shape.min_x = shape.min_y = std::numeric_limits<double>::max();
  shape.max_x = shape.max_y = -std::numeric_limits<double>::max();
  for (Vec2 q : costmap_node_->layered().footprint()) {
    shape.min_x = std::min(shape.min_x, q.x);
    shape.max_x = std::max(shape.max_x, q.x);
    shape.min_y = std::min(shape.min_y, q.y);
    shape.max_y = std::max(shape.max_y, q.y);
  }
  return shape;
}

double TimeAwareController::robotRadius() const {
  if (params_.robot_radius > 0.0) return params_.robot_radius;
  if (costmap_node_ != nullptr && costmap_node_->layered().circumscribedRadius() > 0.0) {
    return costmap_node_->layered().circumscribedRadius();
  }
  return 0.21;
}

std::vector<msg::Obstacle> TurnBackHypotheses::update(const msg::ObstacleArray& tracks) {
  std::vector<msg::Obstacle> out = tracks.obstacles;
  std::map<std::string, Peak> seen;
  for (const msg::Obstacle& o : tracks.obstacles) {
    const Vec2 v{o.velocity.x, o.velocity.y};
    const double speed = v.norm();
    Peak peak;
    if (auto it = peaks_.find(o.id); it != peaks_.end()) peak = it->second;
    // The peak is the fastest speed, held while the track walks near it (within 15 %) and for
    // `memory` s after.
    if (speed >= peak.speed || (tracks.header.stamp - peak.stamp).seconds() > memory_) {
      peak = {v, speed, tracks.header.stamp};
    } else if (speed >= 0.85 * peak.speed) {
      peak.velocity = v * (peak.speed / speed);
      peak.stamp = tracks.header.stamp;
    }
    seen[o.id] = peak;
    if (ratio_ > 0.0 && peak.speed >= min_speed_ && speed < ratio_ * peak.speed) {
      msg::Obstacle back = o;
      back.velocity.x = -peak.velocity.x;
      back.velocity.y = -peak.velocity.y;
      out.push_back(back);
    }
  }
  peaks_ = std::move(seen);
  return out;
}

std::vector<Prediction> TimeAwareController::predictPeople(const Pose2D& map_to_odom, Time now) {
  std::vector<Prediction> out;
  if (bus_ == nullptr) return out;
  const msg::ObstacleArray* tracks = bus_->latest<msg::ObstacleArray>(params_.tracks_topic);
  if (tracks == nullptr) return out;
  const MotionPredictor predictor(params_.predictor, field_);
  const double c = std::cos(map_to_odom.theta);
  const double s = std::sin(map_to_odom.theta);
  uint64_t serial = 0;
  const std::vector<msg::Obstacle> hypotheses = turn_back_.update(*tracks);
  for (const msg::Obstacle& o : hypotheses) {
    Prediction p = predictor.predict(agentFromObstacle(o, ++serial, 0.15));
    // Into the odom frame: means moved, covariances rotated.
    for (PredictedState& st : p.states) {
      st.mean = map_to_odom.transformPoint(st.mean);
      const Cov2 m = st.covariance;
      st.covariance.xx = c * c * m.xx - 2 * c * s * m.xy + s * s * m.yy;
      st.covariance.yy = s * s * m.xx + 2 * c * s * m.xy + c * c * m.yy;
      st.covariance.xy = c * s * (m.xx - m.yy) + (c * c - s * s) * m.xy;
    }
    p.agent.position = map_to_odom.transformPoint(p.agent.position);
    p.agent.velocity = {c * p.agent.velocity.x - s * p.agent.velocity.y,
                        s * p.agent.velocity.x + c * p.agent.velocity.y};
    // States are from the track's stamp: shift them so t counts from now.
    const double age = std::max(0.0, (now - tracks->header.stamp).seconds());
    for (PredictedState& st : p.states) st.t -= age;
    out.push_back(std::move(p));
  }
  return out;
}

PlanSnapshot TimeAwareController::plan(const nav::Costmap2D& costmap, const Pose2D& pose,
                                       double speed, const std::vector<Pose2D>& reference,
                                       const std::vector<Prediction>& people, Time now) {
  const TimeAwareParams& P = params_;
  PlanSnapshot snap;
  snap.stamp = now;
  snap.predictions = people;
  snap.time_step = P.time_step;
  snap.max_uncertainty = P.max_uncertainty;
  const int steps = std::max(1, static_cast<int>(std::lround(P.horizon / P.time_step)));
  const int levels = P.speed_levels;
  const double dv = P.max_vel_x / levels;
  const double ds = dv * P.time_step;
  // Path bins: `back` behind the robot (reverse, straight back along its heading, at most
  // max_reverse_distance), then levels x steps + 1 from the robot on.
  const int rev = P.reverse_levels;
  const int back =
      rev > 0 ? std::min(rev * steps, static_cast<int>(std::floor(P.max_reverse_distance / ds)))
              : 0;
  const int bins = back + levels * steps + 1;
  const int nj = levels + rev + 1;  // speed index jj: level jj - rev

  // The reference polyline from the robot's projection on.
  Polyline ref;
  for (const Pose2D& q : reference) ref.push(q.position());
  if (ref.points.empty()) return snap;
  if (ref.points.size() == 1) ref.push(ref.points.front() + Vec2{1e-3, 0.0});
  const Vec2 t0 = ref.tangent(0.0);
  const Vec2 n0{-t0.y, t0.x};
  const double e0 = (pose.position() - ref.points.front()).dot(n0);
  const double path_end = ref.length();

  // Masks of tracked people's current cells (and their recent past): prediction handles them.
  struct Mask {
    Vec2 a, b;
    double r;
  };
  std::vector<Mask> masks;
  for (const Prediction& p : people) {
    const Vec2 now_pos = p.at(0.0).mean;
    masks.push_back({now_pos, now_pos - p.agent.velocity * P.track_mask_lag,
                     p.agent.radius + P.track_mask_padding});
  }
  auto masked = [&](Vec2 q) {
    for (const Mask& m : masks) {
      const Vec2 ab = m.b - m.a;
      const double len2 = ab.squaredNorm();
      const double f = len2 > 1e-12 ? std::clamp((q - m.a).dot(ab) / len2, 0.0, 1.0) : 0.0;
      if (distance(q, m.a + ab * f) < m.r) return true;
    }
    return false;
  };

  // People's predicted states twice a planning step (at t_k and t_k + step / 2, so that a
  // person crossing between two steps is seen), with the clearance they need from the robot's
  // shape: the distance from their centre to the robot's footprint box (or disc).
  struct Disc {
    Vec2 c;
    double need;  ///< radius + safety margin + the prediction's uncertainty
    double hard;  ///< radius + safety margin
  };
  const RobotShape shape = robotShape();
  const Vec2 heading_now{std::cos(pose.theta), std::sin(pose.theta)};
  std::vector<std::vector<Disc>> discs(static_cast<std::size_t>(steps + 1));
  for (int k = 0; k <= steps; ++k) {
    for (const Prediction& p : people) {
      // t_k - step/2 .. t_k + step/2: the robot's timing is good to a fraction of a step.
      for (double half : {-0.5, 0.0, 0.5}) {
        if ((k == steps && half > 0.0) || (k == 0 && half < 0.0)) continue;
        const PredictedState st = p.at((k + half) * P.time_step);
        const double extra =
            std::min(P.max_uncertainty, P.uncertainty_scale * st.covariance.maxSigma());
        discs[static_cast<std::size_t>(k)].push_back(
            {st.mean, p.agent.radius + P.safety_margin + extra, p.agent.radius + P.safety_margin});
      }
    }
  }

  struct Result {
    double cost{std::numeric_limits<double>::infinity()};
    int depth{-1};
    std::vector<int> speeds{};
    double lane_wait{0.0};
    int conflicts{0};
  };
  const double geometric = std::max(ds, 0.05);
  struct Option {
    int index;
    double total;
    bool lane_now;
    bool cut_short;  ///< a static obstacle ends it before the horizon's reach
    Result result;
    Candidate candidate;
  };
  std::vector<Option> options;
  int best_c = -1;
  bool best_lane_now = false;
  double best_total = std::numeric_limits<double>::infinity();
  Result best_r;
  Candidate best_cand;
  const int j0 = std::clamp(static_cast<int>(std::lround(speed / dv)), back > 0 ? -rev : 0, levels);
  const int up = std::max(1, static_cast<int>(std::floor(P.acc_lim_x * P.time_step / dv + 1e-9)));
  const int down =
      std::max(1, static_cast<int>(std::floor(-P.decel_lim_x * P.time_step / dv + 1e-9)));
  std::vector<char> occ(static_cast<std::size_t>((steps + 1) * bins));
  std::vector<char> lane(static_cast<std::size_t>(bins));
  std::vector<char> wide_lane(static_cast<std::size_t>(bins));
  std::vector<double> progress(static_cast<std::size_t>(bins));
  const double max_progress = std::min(path_end, (bins - 1 - back) * ds);
  std::vector<float> cost(static_cast<std::size_t>((steps + 1) * bins * nj));
  std::vector<int32_t> parent(cost.size());
  for (int ci = 0; ci < static_cast<int>(P.lateral_offsets.size()); ++ci) {
    const double d = P.lateral_offsets[static_cast<std::size_t>(ci)];
    Candidate cand;
    cand.offset = d;
    for (double s = 0.0;; s += geometric) {
      const double sc = std::min(s, path_end);
      const Vec2 t = ref.tangent(sc);
      const double off = e0 + (d - e0) * smoothstep(sc / P.offset_blend_distance);
      cand.path.push(ref.at(sc) + Vec2{-t.y, t.x} * off);
      cand.ref_s.push_back(sc);
      if (s >= path_end) break;
      if (cand.path.length() > ds * (bins - 1 - back) + geometric) break;
    }
    // Static: the first blocked point along the candidate ends it.
    double s_block = std::min(cand.path.length(), path_end + std::fabs(d));
    for (std::size_t i = 0; i < cand.path.points.size(); ++i) {
      const Vec2 q = cand.path.points[i];
      const auto cell = costmap.worldToMap(q);
      bool blocked = false;
      if (cell) {
        blocked = costmap.cost(cell->x, cell->y) >= P.lethal_cost &&
                  costmap.cost(cell->x, cell->y) != msg::kNoInformation && !masked(q);
      } else {
        blocked = false;  // beyond the local window: the global plan vouches for it
      }
      if (blocked) {
        s_block = std::max(0.0, cand.path.s[i] - geometric);
        break;
      }
    }
    // Behind the robot: the first blocked point going back ends the reverse bins. The centre
    // must stay off inscribed cells (lethal_cost) and, for a box footprint, its rear corners
    // and rear edge off obstacle cells (a footprint off-centre, as the waffle's, reaches
    // further back than its inscribed radius).
    double s_back_block = -(back * ds) - 1.0;
    const Vec2 side{-heading_now.y, heading_now.x};
    auto obstacle_at = [&](Vec2 q, double threshold) {
      const auto cell = costmap.worldToMap(q);
      return cell && costmap.cost(cell->x, cell->y) >= threshold &&
             costmap.cost(cell->x, cell->y) != msg::kNoInformation && !masked(q);
    };
    for (int b = back - 1; b >= 0; --b) {
      const double sb = (b - back) * ds;
      const Vec2 q = pose.position() + heading_now * sb;
      bool blocked = obstacle_at(q, P.lethal_cost);
      if (!blocked && shape.radius <= 0.0) {
        const Vec2 rear = q + heading_now * shape.min_x;
        for (double y : {shape.min_y, 0.5 * (shape.min_y + shape.max_y), shape.max_y}) {
          blocked = blocked || obstacle_at(rear + side * y, msg::kLethalObstacle);
        }
      }
      if (blocked) {
        s_back_block = sb + geometric;
        break;
      }
    }
    // The occupancy table.
    std::fill(occ.begin(), occ.end(), 0);
    std::fill(lane.begin(), lane.end(), 0);
    std::fill(wide_lane.begin(), wide_lane.end(), 0);
    for (int b = 0; b < bins; ++b) {
      const double s = (b - back) * ds;
      Vec2 q;
      Vec2 t = heading_now;
      bool beyond = false;
      if (s < 0.0) {
        progress[static_cast<std::size_t>(b)] = s;
        q = pose.position() + heading_now * s;
        beyond = s < s_back_block - 1e-9;
      } else {
        progress[static_cast<std::size_t>(b)] = cand.progressAt(s);
        q = cand.path.at(s);
        // The box turns from the robot's heading now to the path's over the first half metre.
        const Vec2 tangent = cand.path.tangent(s);
        const double f = std::min(1.0, s / 0.5);
        const Vec2 mix = heading_now * (1.0 - f) + tangent * f;
        t = mix.squaredNorm() > 1e-12 ? mix * (1.0 / mix.norm()) : tangent;
        beyond = s > s_block + 1e-9;
      }
      for (int k = 0; k <= steps; ++k) {
        // 0 free, kSoft within a prediction's uncertainty only, kHard within the radius and the
        // safety margin of a predicted centre, kStatic beyond a static obstacle.
        char o = beyond ? kStatic : 0;
        if (!o) {
          for (const Disc& disc : discs[static_cast<std::size_t>(k)]) {
            const double dist = shape.distance(q, t, disc.c);
            if (dist < disc.hard) {
              o = kHard;
              break;
            }
            if (dist < disc.need) o = kSoft;
          }
        }
        occ[static_cast<std::size_t>(k * bins + b)] = o;
        if (o == kSoft || o == kHard) lane[static_cast<std::size_t>(b)] = 1;
        if (!wide_lane[static_cast<std::size_t>(b)]) {
          for (const Disc& disc : discs[static_cast<std::size_t>(k)]) {
            if (shape.distance(q, t, disc.c) < disc.need + P.wait_buffer) {
              wide_lane[static_cast<std::size_t>(b)] = 1;
              break;
            }
          }
        }
      }
    }
    // The dynamic program over (step, bin, speed level).
    const auto idx = [&](int k, int b, int j) {
      return static_cast<std::size_t>((k * bins + b) * nj + j);
    };
    std::fill(cost.begin(), cost.end(), std::numeric_limits<float>::infinity());
    // A heading error larger than rotate_in_place_angle is first turned on the spot (what the
    // command below does): the profile waits that long before it may move.
    const Vec2 aim =
        cand.path.at(std::min(P.lookahead_distance, cand.path.length())) - pose.position();
    const double heading_error = aim.squaredNorm() > 1e-12
                                     ? std::fabs(angleDiff(std::atan2(aim.y, aim.x), pose.theta))
                                     : 0.0;
    const int turn_steps =
        heading_error > P.rotate_in_place_angle
            ? static_cast<int>(std::ceil((heading_error - P.rotate_in_place_angle + 0.2) /
                                         (P.max_vel_theta * P.time_step)))
            : 0;
    cost[idx(0, back, (turn_steps > 0 ? 0 : j0) + rev)] = 0.0F;
    int depth = 0;
    for (int k = 0; k < steps; ++k) {
      bool any = false;
      for (int b = 0; b < bins; ++b) {
        for (int jj = 0; jj < nj; ++jj) {
          const float c0 = cost[idx(k, b, jj)];
          if (!std::isfinite(c0)) continue;
          const int j = jj - rev;
          // Turning on the spot first: neither forwards nor backwards.
          const int top = k < turn_steps ? 0 : std::min(levels, j + up);
          const int bottom = k < turn_steps ? 0 : std::max(back > 0 ? -rev : 0, j - down);
          for (int jn = bottom; jn <= top; ++jn) {
            const int bn = b + jn;
            if (bn >= bins || bn < 0) continue;
            const char here = occ[static_cast<std::size_t>((k + 1) * bins + bn)];
            if (here == kStatic) continue;  // the static world: never
            // A conflict with a predicted person is not forbidden but costs more than any
            // profile without one, the sooner the more: when every profile has one, the best
            // is the one whose first conflict is latest (a person walking into the robot
            // wherever it stands leaves it this much to do).
            // A conflict only within a prediction's uncertainty costs soft_conflict_cost: standing
            // at a lane's edge where a person may pass close is far better than a profile that
            // meets their predicted disc.
            const char before = jn != 0 ? occ[static_cast<std::size_t>(k * bins + bn)] : 0;
            const char worst =
                std::max(here == kStatic ? char{0} : here, before == kStatic ? char{0} : before);
            // Distance still to go at every step: of two profiles that end equally far, the one
            // that got ahead sooner (ready at a lane's edge when its gap comes).
            double c = c0 + 0.01 * std::abs(jn - j) +
                       P.early_progress_weight *
                           (max_progress - progress[static_cast<std::size_t>(bn)]) / steps;
            if (wide_lane[static_cast<std::size_t>(bn)]) c += P.lane_presence_weight;
            if (worst == kHard) c += P.conflict_cost * (2.0 - static_cast<double>(k + 1) / steps);
            if (worst == kSoft) {
              c += P.soft_conflict_cost * (2.0 - static_cast<double>(k + 1) / steps);
            }
            // Standing, or creeping forwards at the lowest speed (a wait in disguise), near a
            // lane costs lane_wait_weight: cross it briskly, or back out of it.
            if (jn == 0 || (jn == 1 && wide_lane[static_cast<std::size_t>(bn)])) {
              c += wide_lane[static_cast<std::size_t>(bn)] ? P.lane_wait_weight : P.wait_weight;
            }
            if (jn < 0) c += P.reverse_weight;
            const std::size_t n = idx(k + 1, bn, jn + rev);
            if (c < cost[n]) {
              cost[n] = static_cast<float>(c);
              parent[n] = static_cast<int32_t>(b * nj + jj);
              any = true;
            }
          }
        }
      }
      if (!any) break;
      depth = k + 1;
    }
    // The best end state at the deepest step reached.
    Result r;
    r.depth = depth;
    int end_b = -1;
    int end_jj = -1;
    for (int b = 0; b < bins; ++b) {
      for (int jj = 0; jj < nj; ++jj) {
        const float c0 = cost[idx(depth, b, jj)];
        if (!std::isfinite(c0)) continue;
        const double s = (b - back) * ds;
        const bool at_end = s >= std::min(s_block, path_end) - ds;
        // Progress lost against the most the horizon allows (the path's end when nearer): a
        // candidate that a static obstacle cuts short pays for it.
        double c = c0 + P.progress_weight *
                            std::max(0.0, max_progress - progress[static_cast<std::size_t>(b)]);
        if (wide_lane[static_cast<std::size_t>(b)] && !at_end) c += P.end_in_lane_weight;
        if (c < r.cost) {
          r.cost = c;
          end_b = b;
          end_jj = jj;
        }
      }
    }
    if (end_b < 0) continue;
    r.speeds.assign(static_cast<std::size_t>(depth), 0);
    for (int k = depth, b = end_b, jj = end_jj; k > 0; --k) {
      const int j = jj - rev;
      r.speeds[static_cast<std::size_t>(k - 1)] = j;
      if (j == 0 && lane[static_cast<std::size_t>(b)]) r.lane_wait += P.time_step;
      const char at = occ[static_cast<std::size_t>(k * bins + b)];
      const char before = j != 0 ? occ[static_cast<std::size_t>((k - 1) * bins + b)] : 0;
      if (at == kSoft || at == kHard || before == kSoft || before == kHard) ++r.conflicts;
      const int pr = parent[idx(k, b, jj)];
      b = pr / nj;
      jj = pr % nj;
    }
    double total = r.cost + P.offset_weight * std::fabs(d);
    if (depth < steps) total += 1e6 * (steps - depth);
    const bool cut_short = s_block < max_progress - geometric;
    options.push_back({ci, total, lane[0] != 0, cut_short, std::move(r), std::move(cand)});
  }
  // Hysteresis: leaving last cycle's candidate costs switch_cost while that one is still free of
  // conflicts (a robot that changes its mind every cycle turns on the spot and gets nowhere);
  // once it has a conflict, any candidate may take over.
  bool previous_free = false;
  for (const Option& o : options) {
    if (o.index == previous_candidate_) previous_free = o.result.conflicts == 0 && !o.cut_short;
  }
  std::size_t chosen = options.size();
  for (std::size_t i = 0; i < options.size(); ++i) {
    const double total =
        options[i].total +
        (options[i].index != previous_candidate_ && previous_free ? P.switch_cost : 0.0);
    if (total < best_total) {
      best_total = total;
      chosen = i;
    }
  }
  if (chosen < options.size()) {
    best_c = options[chosen].index;
    best_lane_now = options[chosen].lane_now;
    best_r = std::move(options[chosen].result);
    best_cand = std::move(options[chosen].candidate);
  }
  if (best_c < 0) return snap;
  previous_candidate_ = best_c;
  snap.offset = best_cand.offset;
  snap.feasible = best_r.depth == steps && best_r.conflicts == 0;
  snap.in_lane = best_lane_now;

  snap.lane_wait = best_r.lane_wait;
  double s = 0.0;
  snap.profile.push_back(best_cand.path.at(0.0));
  for (int j : best_r.speeds) {
    snap.speeds.push_back(j * dv);
    s += j * ds;
    snap.profile.push_back(s >= 0.0 ? best_cand.path.at(s) : pose.position() + heading_now * s);
  }
  // The chosen candidate, for the heading.
  candidate_path_ = best_cand.path.points;
  return snap;
}

bool TimeAwareController::ttcStop(const Pose2D& pose, double v, double w, const Pose2D& map_to_odom,
                                  Time now) {
  const msg::LaserScan* scan = bus_->latest<msg::LaserScan>(params_.scan_topic);
  if (scan == nullptr || (now - scan->header.stamp).seconds() > params_.scan_timeout) {
    snapshot_.stale_scan = true;
    return true;
  }
  if (v <= 0.0 || params_.ttc_time <= 0.0) {
    ttc_hits_ = 0;
    return false;
  }
  const auto sensor = tf_->lookup("odom", scan->header.frame_id, scan->header.stamp);
  if (!sensor) return false;
  const Pose2D odom_to_map = map_to_odom.inverse();
  Polygon footprint;
  if (costmap_node_ != nullptr) footprint = costmap_node_->layered().footprint();
  if (footprint.size() < 3) {
    const double r = robotRadius();
    footprint = {{r, r}, {-r, r}, {-r, -r}, {r, -r}};
  }
  // Padded by 2 cm.
  for (Vec2& q : footprint) {
    const double n = q.norm();
    if (n > 1e-9) q = q * ((n + 0.02) / n);
  }
  std::vector<Vec2> points;
  for (std::size_t i = 0; i < scan->ranges.size(); ++i) {
    const float r = scan->ranges[i];
    if (!std::isfinite(r) || r <= scan->range_min || r >= scan->range_max || r > 2.5F) continue;
    const double a = scan->angle_min + static_cast<double>(i) * scan->angle_increment;
    const Vec2 q = sensor->transformPoint({r * std::cos(a), r * std::sin(a)});
    if (field_ && field_->distance(odom_to_map.transformPoint(q)) < params_.static_tolerance) {
      continue;
    }
    bool mine = false;
    for (const Prediction& p : snapshot_.predictions) {
      const Vec2 c = p.at(0.0).mean;
      mine = mine || distance(q, c) < p.agent.radius + params_.track_mask_padding;
    }
    if (!mine) points.push_back(q);
  }
  bool hit = false;
  Pose2D x = pose;
  const double dt = 0.1;
  for (double t = dt; t <= params_.ttc_time + 1e-9 && !hit; t += dt) {
    x.x += v * std::cos(x.theta) * dt;
    x.y += v * std::sin(x.theta) * dt;
    x.theta = normalizeAngle(x.theta + w * dt);
    for (Vec2 q : points) {
      if (insideConvex(footprint, x.inverseTransformPoint(q))) {
        hit = true;
        break;
      }
    }
  }
  ttc_hits_ = hit ? ttc_hits_ + 1 : 0;
  return ttc_hits_ >= params_.ttc_debounce;
}

nav::ControlResult TimeAwareController::computeVelocityCommands(const nav::Costmap2D& costmap,
                                                                const Pose2D& pose,
                                                                const Pose2D& velocity,
                                                                const Pose2D& plan_to_local,
                                                                Time now) {
  nav::ControlResult result;
  if (plan_.empty()) {
    result.error = nav::ControlError::kEmptyPlan;
    return result;
  }
  const TimeAwareParams& P = params_;
  // The plan in the odom frame from the pose nearest the robot on (searched ahead of the last).
  std::vector<Pose2D> local;
  local.reserve(plan_.size());
  for (const Pose2D& q : plan_) local.push_back(plan_to_local.compose(q));
  if (plan_index_ >= local.size()) plan_index_ = 0;
  double best = std::numeric_limits<double>::max();
  std::size_t nearest = plan_index_;
  for (std::size_t i = plan_index_; i < local.size(); ++i) {
    const double dd = distance(local[i].position(), pose.position());
    if (dd < best) {
      best = dd;
      nearest = i;
    }
    if (i > plan_index_ + 200) break;
  }
  plan_index_ = nearest;
  std::vector<Pose2D> reference(local.begin() + static_cast<std::ptrdiff_t>(nearest), local.end());
  const Pose2D goal = local.back();

  const double dt_cycle = last_cycle_ ? std::max(1e-3, (now - *last_cycle_).seconds()) : 0.05;
  last_cycle_ = now;
  snapshot_ = plan(costmap, pose, velocity.x, reference, predictPeople(plan_to_local, now), now);

  double v = snapshot_.speeds.empty() ? 0.0 : snapshot_.speeds.front();
  double w = 0.0;
  const double to_goal = distance(pose.position(), goal.position());
  if (goal_turning_ || to_goal <= P.xy_goal_tolerance) {
    goal_turning_ = true;  // the goal checker is stateful too: once there, only turn
    v = 0.0;
    w = P.rotate_gain * angleDiff(goal.theta, pose.theta);
  } else if (v < 0.0) {
    w = 0.0;  // backing out of a lane: straight back along the heading, as planned
  } else {
    // Pure pursuit on the chosen candidate.
    Polyline path;
    for (Vec2 q : candidate_path_) path.push(q);
    const Vec2 target = path.at(std::min(P.lookahead_distance, path.length()));
    const Vec2 rel = pose.inverseTransformPoint(target);
    const double alpha = std::atan2(rel.y, rel.x);
    if (std::fabs(alpha) > P.rotate_in_place_angle) {
      v = 0.0;
      w = P.rotate_gain * alpha;
    } else if (v > 0.0) {
      const double l2 = std::max(1e-6, rel.squaredNorm());
      w = 2.0 * v * rel.y / l2;
    } else {
      w = P.rotate_gain * alpha;
    }
  }
  w = std::clamp(w, -P.max_vel_theta, P.max_vel_theta);
  // Acceleration limits over this cycle.
  v = std::clamp(v, last_v_ + P.decel_lim_x * dt_cycle, last_v_ + P.acc_lim_x * dt_cycle);
  v = std::clamp(v, P.reverse_levels > 0 ? -P.reverse_levels * P.max_vel_x / P.speed_levels : 0.0,
                 P.max_vel_x);
  w = std::clamp(w, last_w_ - P.acc_lim_theta * dt_cycle, last_w_ + P.acc_lim_theta * dt_cycle);
  if (bus_ != nullptr && ttcStop(pose, v, w, plan_to_local, now)) {
    snapshot_.ttc_stop = true;
    v = 0.0;
    if (snapshot_.stale_scan) w = 0.0;
  }
  last_v_ = v;
  last_w_ = w;
  if (bus_ != nullptr) bus_->publish(kPredictivePlanTopic, snapshot_);
  result.cmd_vel = Pose2D{v, 0.0, w};
  result.best.velocity = *result.cmd_vel;
  for (Vec2 q : snapshot_.profile) result.best.poses.push_back({q.x, q.y, pose.theta});
  result.legal = 1;
  return result;
}

}  // namespace dmsnav::predictive
