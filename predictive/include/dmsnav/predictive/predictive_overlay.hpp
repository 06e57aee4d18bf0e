#pragma once
/// The built-in parameter overlay of dms-predictive, laid over dms's (docs/predictive.md): the
/// people tracker's section, the moving-people mask in both costmaps, and the time-aware
/// controller as controller_server's FollowPath. A user's file laid over it may change any key,
/// or choose DWB back.

namespace dmsnav::predictive {

inline constexpr const char* kPredictiveOverlayName = "built-in:dms_predictive.yaml";

inline constexpr const char* kPredictiveOverlayYaml =
    R"yaml(# dms-predictive (issue 15), docs/predictive.md
people_tracker:
  ros__parameters:
    scan_topic: /scan
    tracks_topic: /predictive/tracks
    static_tolerance: 0.15
    cluster_distance: 0.25
    min_points: 2
    max_points: 80
    max_cluster_extent: 1.0
    min_radius: 0.15
    max_radius: 0.4
    moving_speed: 0.3
    stopped_speed: 0.1
    stopped_time: 1.0
    process_noise_acceleration: 2.0
    measurement_noise_variance: 0.01
    initial_position_variance: 0.01
    initial_velocity_variance: 1.0
    gate_distance: 1.0
    max_missed_frames: 5
    min_hits: 2
local_costmap:
  local_costmap:
    ros__parameters:
      plugins: ["voxel_layer", "moving_people_mask", "inflation_layer", "dynamic_layer"]
      moving_people_mask:
        plugin: "dmsnav_predictive::MovingPeopleMask"
        enabled: true
        tracks_topic: /predictive/tracks
        padding: 0.15
        lag: 0.5
        tracking_timeout: 1.0
global_costmap:
  global_costmap:
    ros__parameters:
      plugins: ["static_layer", "obstacle_layer", "moving_people_mask", "inflation_layer"]
      moving_people_mask:
        plugin: "dmsnav_predictive::MovingPeopleMask"
        enabled: true
        tracks_topic: /predictive/tracks
        padding: 0.15
        lag: 0.5
        tracking_timeout: 1.0
controller_server:
  ros__parameters:
    FollowPath:
      plugin: "dmsnav_predictive::TimeAwareController"
      tracks_topic: /predictive/tracks
      scan_topic: /scan
      max_vel_x: 0.26
      max_vel_theta: 1.0
      acc_lim_x: 2.5
      decel_lim_x: -2.5
      acc_lim_theta: 3.2
      horizon: 6.0
      time_step: 0.2
      speed_levels: 4
      lateral_offsets: [0.0, -0.4, 0.4, -0.8, 0.8]
      robot_radius: 0.0
      safety_margin: 0.05
      uncertainty_scale: 1.0
      max_uncertainty: 0.1
      xy_goal_tolerance: 0.25
      ttc_time: 1.0
      ttc_debounce: 2
      scan_timeout: 0.5
)yaml";

}  // namespace dmsnav::predictive
