# Thesis Table 5, odom_1: the robot stands in the corridor and its odom driver dies 2 s in.
# Success: the odom driver is restarted (it publishes again).
name: odom_1
map: ../../worlds/house.yaml
robot: {preset: turtlebot3_waffle_pi, start: [7.5, 5.0, 0.0]}
time_limit: 20
faults:
  - {target: odom, at: {time: 2.0}, kind: dropout, restarts_needed: 1}
expect: [restarted: odom]
