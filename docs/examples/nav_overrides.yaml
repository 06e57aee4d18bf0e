# A Nav2-style parameter overlay for docs/examples/full_scenario.yaml (docs/scenario.md, `params`).
# It is laid over dmsnav's defaults (params/nav2_default.yaml; under dms also over dms's built-in
# overlay) key by key: only what is written here changes. Lists (plugins, critics) are replaced
# whole, so this file names no `plugins:` list (that would drop dms's dynamic layer).
controller_server:
  ros__parameters:
    FollowPath:
      max_vel_x: 0.24        # m/s; Nav2's TurtleBot3 value is 0.26
      max_speed_xy: 0.24
local_costmap:
  local_costmap:
    ros__parameters:
      inflation_layer:
        inflation_radius: 0.5  # m; default 0.55
# Read by dms only (docs/supervisor.md "Parameters"); std accepts the section in a shared file.
supervisor:
  ros__parameters:
    battery_safety_margin: 0.25
