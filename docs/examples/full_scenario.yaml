# docs/examples/full_scenario.yaml: every scenario key in one file (docs/scenario.md).
#   dmsnav validate docs/examples/full_scenario.yaml
#   dmsnav run docs/examples/full_scenario.yaml --system std --seed 7
# Paths inside are relative to this file.
name: docs_full_example               # required; names the results
map: ../../worlds/dynamic_world.yaml  # required: a map_server YAML; the robot is given this map
robot:                                # required
  preset: turtlebot3_waffle_pi        # default; or turtlebot3_waffle_pi_gazebo (the thesis profile)
  start: [1.0, 2.5, 0.0]              # required: x m, y m, yaw rad in the map frame, or `random`
goal: [9.0, 2.5, 0.0]                 # optional: [x, y, yaw] or `random`; omit for standing tests
time_limit: 120                       # s of simulated time (default 120)
end_on_collision: true                # default true: the first touch ends the run as `collision`
objects:                              # real things the robot's map does not show
  # 5 cm tall: below the LIDAR's 0.2 m plane, so only the bumper can find it. Off the path.
  - {box: {center: [4.0, 4.2], size: [0.4, 0.3], yaw: 0.3}, height: 0.05}
  # 1 m tall: the LIDAR sees it and the costmaps mark it.
  - {disc: {center: [6.0, 0.6], radius: 0.2}, height: 1.0}
pedestrian_contact: physical          # default for every pedestrian: physical | actor
pedestrian_time_offset: 0.0           # s (default 0), or `random`: one clock offset for all
pedestrians:
  # Crosses the robot's path back and forth; where it starts is drawn from the seed.
  - {waypoints: [[5.0, 0.5], [5.0, 4.5]], speed: 0.5, mode: pingpong, phase: random, radius: 0.15}
  # Walks a closed rectangle near the south-west corner, steering round the robot and the others.
  - {waypoints: [[0.5, 0.5], [2.5, 0.5], [2.5, 1.2], [0.5, 1.2]], speed: 0.4, mode: loop,
     phase: 0.25, model: social_force}
  # A recorded walker (walker.txt, id 1) along the north wall, entering 10 s late; a Gazebo-actor
  # contact (it would walk through the robot, pushing it out at 0.01 m/s).
  - {trajectory: {file: walker.txt, id: 1, offset: [0.0, 0.0], time_offset: 10.0, frame_rate: 2.5},
     radius: 0.2, contact: actor}
faults:
  # The IMU driver dies 5 s in and needs one restart request (std never restarts it; dms does).
  - {target: imu, at: {time: 5.0}, kind: dropout, restarts_needed: 1}
battery: {initial: 90.0, idle_consumption: 0.005, drive_consumption: 0.05, rate_hz: 1.0}
expect: [reach_goal, no_collision, battery_never_empty]   # add `restarted: imu` to judge the fault
drive: [{until: 34.0, v: 0.25, w: 0.0}]  # read by system `none` only: 0.25 m/s straight for 34 s
localization: amcl                    # default; or odometry
params: nav_overrides.yaml            # Nav2-style overrides laid over the defaults
tree: ../../trees/navigate_to_pose.xml  # the navigator's tree (this is the default's text)
random_poses: {clearance: 0.4, min_distance: 2.0}  # used only by `random` poses (defaults shown)
