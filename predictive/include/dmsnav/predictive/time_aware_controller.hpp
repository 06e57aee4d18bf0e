#pragma once
/// A time-aware local controller (issue 15, beyond the thesis), a controller_server plugin
/// `dmsnav_predictive::TimeAwareController` that a parameter file selects as it selects DWB:
///
///   controller_server:
///     ros__parameters:
///       FollowPath:
///         plugin: "dmsnav_predictive::TimeAwareController"
///
/// Every cycle (controller_frequency, 20 Hz by default) it plans over path position x speed x
/// time, `horizon` seconds ahead, against the predicted positions of the moving people on
/// `tracks_topic` (PeopleTracker, MotionPredictor), on the global path and a few lateral offsets
/// of it. Per candidate path a table marks the (time step, path position) cells where the robot's
/// disc would come within robot_radius + the person's radius + safety_margin + the prediction's
/// uncertainty of a predicted person, and where the local costmap is lethal on the path (the
/// static world; the cells of tracked people are not read from the costmap, prediction handles
/// them). A dynamic program over (step, position, speed level) within the acceleration limits
/// then finds the profile with the most progress at the horizon, where waiting is allowed only at
/// positions no predicted sweep crosses within the horizon (never inside a lane) and a plan that
/// ends inside a lane is penalised. The first speed of the best profile is commanded, with the
/// heading from pure pursuit on the chosen candidate. Last, a time-to-collision check on the raw
/// scan returns that neither the static map nor a moving track explains stops the robot
/// (debounced), and a scan older than `scan_timeout` stops it (navigation2 #6346's ask).
///
/// Limitations: the robot is a disc (robot_radius) against people; the costmap check is on the
/// path's centre line, as DWB's BaseObstacle critic does; it drives forward only.

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dmsnav/core/bus.hpp"
#include "dmsnav/core/transform_buffer.hpp"
#include "dmsnav/nav/controller_registry.hpp"
#include "dmsnav/nav/local_controller.hpp"
#include "dmsnav/predictive/motion_predictor.hpp"

namespace dmsnav::predictive {

inline constexpr const char* kTimeAwareControllerPlugin = "dmsnav_predictive::TimeAwareController";
/// Every cycle's PlanSnapshot, for replays.
inline constexpr const char* kPredictivePlanTopic = "/predictive/plan";

struct TimeAwareParams {
  std::string tracks_topic{"/predictive/tracks"};
  std::string scan_topic{"/scan"};
  double max_vel_x{0.26};     ///< m/s
  double max_vel_theta{1.0};  ///< rad/s
  double acc_lim_x{2.5};      ///< m/s^2
  double decel_lim_x{-2.5};   ///< m/s^2
  double acc_lim_theta{3.2};  ///< rad/s^2
  double horizon{6.0};        ///< s
  double time_step{0.2};      ///< s, the planning grid's step
  int speed_levels{4};        ///< speeds j max_vel_x / speed_levels, j = 0..speed_levels
  /// m, left positive: wide ones let the robot cross a lane near its end, where the gaps
  /// between passes are long.
  std::vector<double> lateral_offsets{0.0, -0.4, 0.4, -0.8, 0.8};
  double offset_blend_distance{1.5};  ///< m of path over which an offset is reached
  double offset_weight{0.5};          ///< cost per metre of offset
  double switch_cost{20.0};           ///< cost of leaving the last cycle's candidate
  double early_progress_weight{5.0};  ///< cost per metre still to go, summed over the steps
  double conflict_cost{1000.0};       ///< cost of a step in conflict with a predicted person
  /// cost of a step that comes within a prediction's uncertainty of a person but not within
  /// their radius + safety_margin
  double soft_conflict_cost{2.0};
  /// speed levels backwards (reverse at most reverse_levels x max_vel_x / speed_levels); 0: never
  int reverse_levels{1};
  double max_reverse_distance{0.5};  ///< m the search may back up within its horizon
  double reverse_weight{1.0};        ///< cost per step moving backwards
  /// A track slower than turn_back_ratio x its fastest speed of the last turn_back_memory s
  /// (at least turn_back_min_speed) may be turning back: it is also predicted walking back at
  /// that speed (a person who slows at a lane's end or a wall mostly turns round). 0: never.
  double turn_back_ratio{0.6};
  double turn_back_memory{3.0};     ///< s
  double turn_back_min_speed{0.5};  ///< m/s
  /// m; a place to wait keeps this much more than the clearance from every predicted sweep, so
  /// that a small change of the prediction or of the robot's heading does not put it inside.
  double wait_buffer{0.1};
  /// Cost of every step spent within wait_buffer of a lane, moving or not: lanes are crossed
  /// briskly, not crept through.
  double lane_presence_weight{0.2};
  /// m; 0: the robot is the bounding box of the local costmap's footprint (a disc of this radius
  /// otherwise).
  double robot_radius{0.0};
  double safety_margin{0.05};         ///< m, between the robot's shape and a person's disc
  double uncertainty_scale{1.0};      ///< sigmas of the predicted position added to the clearance
  double max_uncertainty{0.1};        ///< m, at most this added
  double lethal_cost{253.0};          ///< costmap cells this high on the path block it
  double track_mask_padding{0.35};    ///< m around a tracked person where the costmap is not read
  double track_mask_lag{0.5};         ///< s of the person's past path masked too (stale marks)
  double progress_weight{10.0};       ///< cost per metre of progress lost at the horizon
  double wait_weight{0.05};           ///< cost per step stopped outside a lane
  double lane_wait_weight{1.0};       ///< cost per step stopped inside a lane
  double end_in_lane_weight{5.0};     ///< cost of a plan that ends inside a lane
  double lookahead_distance{0.6};     ///< m, pure pursuit
  double rotate_in_place_angle{1.0};  ///< rad, larger heading errors turn on the spot first
  double rotate_gain{2.0};            ///< rad/s per rad while turning on the spot
  double xy_goal_tolerance{0.25};     ///< m, within it the robot turns to the goal's heading
  double ttc_time{1.0};               ///< s, the time-to-collision stop's look-ahead
  int ttc_debounce{2};                ///< cycles in a row before it stops
  double scan_timeout{0.5};           ///< s, an older scan stops the robot
  double static_tolerance{0.15};      ///< m, returns this close to the static map are the map's
  /// The prediction of the people (horizon and step follow the planner's); people keep about
  /// 0.3 m from a wall where they turn.
  PredictorParams predictor{defaultPredictor()};

  static PredictorParams defaultPredictor() {
    PredictorParams p;
    p.wall_clearance = 0.3;
    // The calibrated spread on ETH/UCY at 4 s (docs/prediction.md); 0.5 is several times too wide.
    p.acceleration_sigma = 0.1;
    return p;
  }
};

/// Reads the plugin's section strictly.
TimeAwareParams readTimeAwareParams(const nav::ControllerConfig& config, nav::ParamReport& report);

/// Registers the plugin with a controller registry.
void registerTimeAwareController(nav::ControllerRegistry& registry);

/// The robot's shape against people: a box in the robot's frame, or a disc when radius > 0.
struct RobotShape {
  double radius{0.0};
  double min_x{0.0}, max_x{0.0}, min_y{0.0}, max_y{0.0};
  /// From p to the shape of a robot at `centre` heading along the unit vector `heading`.
  double distance(Vec2 centre, Vec2 heading, Vec2 p) const;
};

/// One cycle's plan, for replays and tests: the chosen candidate's offset, the speed profile and
/// the predicted people (odom frame).
struct PlanSnapshot {
  Time stamp{};
  double offset{0.0};
  bool feasible{false};  ///< a profile reached the horizon without conflict
  bool in_lane{false};   ///< the robot stands where a predicted person passes within the horizon
  bool ttc_stop{false};
  bool stale_scan{false};
  std::vector<double> speeds{};           ///< m/s at each step from now
  std::vector<Vec2> profile{};            ///< the robot's planned position at each step
  std::vector<Prediction> predictions{};  ///< the people, in the odom frame
  double lane_wait{0.0};                  ///< s of the profile stopped inside a lane
  double time_step{0.2};                  ///< s between the profile's steps (the parameter)
  double max_uncertainty{0.1};            ///< m, the cap on the uncertainty added to the clearance
};

/// The turn-back hypotheses: a track slower than `ratio` x its fastest speed of the last
/// `memory` s (at least `min_speed`) may be turning round, so it is also predicted walking back
/// at that speed. A person who slows at a lane's end or a wall mostly turns round, and a
/// constant-velocity filter takes a second to see it (a track at 0.25 m/s at the turn of a 1 m/s
/// walk predicts them 1.5 m short of where they will be 2 s on).
class TurnBackHypotheses {
 public:
  TurnBackHypotheses(double ratio, double memory, double min_speed)
      : ratio_(ratio), memory_(memory), min_speed_(min_speed) {}
  /// The tracks of `tracks`, then one reversed copy of each slowing track. Tracks not in
  /// `tracks` are forgotten.
  std::vector<msg::Obstacle> update(const msg::ObstacleArray& tracks);

 private:
  struct Peak {
    Vec2 velocity{};
    double speed{0.0};
    Time stamp{};
  };
  double ratio_;
  double memory_;
  double min_speed_;
  std::map<std::string, Peak> peaks_{};
};

class TimeAwareController : public nav::LocalController {
 public:
  /// With `bus` null (checking a parameter file) nothing subscribes.
  TimeAwareController(const TimeAwareParams& params, Bus* bus, const nav::CostmapNode* costmap);

  void setPlan(const std::vector<Pose2D>& plan) override;
  nav::ControlResult computeVelocityCommands(const nav::Costmap2D& costmap, const Pose2D& pose,
                                             const Pose2D& velocity, const Pose2D& plan_to_local,
                                             Time now) override;
  const PlanSnapshot& lastPlan() const { return snapshot_; }
  const TimeAwareParams& params() const { return params_; }

  /// Plans one cycle against `people` (odom frame predictions) without the bus: the search alone,
  /// for tests and the benchmark. `reference` is the path ahead in the odom frame starting near
  /// the robot.
  PlanSnapshot plan(const nav::Costmap2D& costmap, const Pose2D& pose, double speed,
                    const std::vector<Pose2D>& reference, const std::vector<Prediction>& people,
                    Time now);

 private:
  struct Candidate;
  std::vector<Prediction> predictPeople(const Pose2D& map_to_odom, Time now);
  bool ttcStop(const Pose2D& pose, double v, double w, const Pose2D& map_to_odom, Time now);
  double robotRadius() const;
  RobotShape robotShape() const;

  TimeAwareParams params_;
  Bus* bus_;
  const nav::CostmapNode* costmap_node_;
  std::unique_ptr<TransformBuffer> tf_{};
  std::shared_ptr<const ObstacleField> field_{};
  std::vector<Pose2D> plan_{};
  std::size_t plan_index_{0};
  std::vector<Vec2> candidate_path_{};  ///< the last plan's chosen candidate (odom)
  PlanSnapshot snapshot_{};
  int previous_candidate_{-1};  ///< none yet: no hysteresis on a new plan
  int ttc_hits_{0};
  TurnBackHypotheses turn_back_;
  double last_v_{0.0};
  double last_w_{0.0};
  std::optional<Time> last_cycle_{};
  bool goal_turning_{false};
};

}  // namespace dmsnav::predictive
