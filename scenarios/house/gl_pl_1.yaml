# Thesis Table 6, gl_pl_1: the robot stands in the corridor with a goal in the north bedroom and
# the global planner's lifecycle is deactivated at once, so no path can be computed.
# Success: the planner is restarted (active again), the path is replanned and the goal reached.
name: gl_pl_1
map: ../../worlds/house.yaml
robot: {preset: turtlebot3_waffle_pi, start: [7.5, 5.0, 0.0]}
goal: [12.0, 7.0, 1.5708]
time_limit: 120
faults:
  - {target: planner, at: {time: 0.0}, kind: deactivate}
expect: [planner_restarted, reach_goal]
