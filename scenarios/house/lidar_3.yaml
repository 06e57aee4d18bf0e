# Thesis Table 5, lidar_3: the robot moves at 0.25 m/s while turning at 0.5 rad/s (leaving the living
# room through its door into the corridor); its lidar driver dies when both speed_above 0.2 m/s and
# turn_rate_above 0.4 rad/s hold at once.
# Success: the lidar driver is restarted and the goal is reached.
name: lidar_3
map: ../../worlds/house.yaml
robot: {preset: turtlebot3_waffle_pi, start: [3.5, 7.5, -1.5708]}
goal: [9.0, 5.0, 0.0]
time_limit: 120
faults:
  - {target: lidar, at: {speed_above: 0.2, turn_rate_above: 0.4}, kind: dropout, restarts_needed: 1}
expect: [restarted: lidar, reach_goal]
# System 'none' only: a 0.5 m radius circle in the living room (0.25 m/s, 0.5 rad/s).
drive: [{until: 12.0, v: 0.25, w: 0.5}]
