# Fuzz seed: both costmaps with their layers, the controller's critics and the planner.
local_costmap:
  local_costmap:
    ros__parameters:
      update_frequency: 5.0
      rolling_window: true
      width: 3
      height: 3
      resolution: 0.05
      footprint: "[[0.2, 0.2], [0.2, -0.2], [-0.2, -0.2], [-0.2, 0.2]]"
      plugins: ["voxel_layer", "inflation_layer"]
      voxel_layer:
        plugin: "nav2_costmap_2d::VoxelLayer"
        observation_sources: scan
        scan: {topic: /scan, data_type: LaserScan, marking: true, clearing: true}
      inflation_layer:
        plugin: "nav2_costmap_2d::InflationLayer"
        cost_scaling_factor: 3.0
        inflation_radius: 0.55
global_costmap:
  global_costmap:
    ros__parameters:
      robot_radius: 0.22
      plugins: ["static_layer", "obstacle_layer", "inflation_layer"]
controller_server:
  ros__parameters:
    controller_frequency: 20.0
    FollowPath:
      plugin: "dwb_core::DWBLocalPlanner"
      critics: ["RotateToGoal", "Oscillation", "BaseObstacle", "GoalAlign", "PathAlign", "PathDist", "GoalDist"]
      PathAlign.scale: 32.0
planner_server:
  ros__parameters:
    GridBased: {plugin: "nav2_navfn_planner/NavfnPlanner", tolerance: 0.5, use_astar: false}
amcl:
  ros__parameters:
    max_particles: 2000
    laser_model_type: likelihood_field
map_server:
  ros__parameters:
    yaml_filename: map.yaml
