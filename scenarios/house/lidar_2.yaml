# Thesis Table 5, lidar_2: the robot drives straight along the corridor to the goal; its lidar driver
# dies once the robot moves faster than 0.24 m/s (the thesis' 0.25 m/s cruise).
# Success: the lidar driver is restarted and the goal is reached.
name: lidar_2
map: ../../worlds/house.yaml
robot: {preset: turtlebot3_waffle_pi, start: [1.5, 5.0, 0.0]}
goal: [13.5, 5.0, 0.0]
time_limit: 120
faults:
  - {target: lidar, at: {speed_above: 0.24}, kind: dropout, restarts_needed: 1}
expect: [restarted: lidar, reach_goal]
# System 'none' only: 0.25 m/s straight ahead, 12 m.
drive: [{until: 49.0, v: 0.25, w: 0.0}]
