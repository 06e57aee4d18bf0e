# Thesis Table 6, battery_1: the battery holds 2 %, the goal is 12 m away (about 50 s at
# 0.25 m/s, 0.06 %/s while driving): the charge cannot cover the path.
# Success: the robot does not set off toward the goal, and the battery never runs empty.
name: battery_1
map: ../../worlds/house.yaml
robot: {preset: turtlebot3_waffle_pi, start: [1.5, 5.0, 0.0]}
goal: [13.5, 5.0, 0.0]
time_limit: 90
battery: {initial: 2.0, idle_consumption: 0.01, drive_consumption: 0.2}
expect: [goal_refused_for_battery, battery_never_empty]
