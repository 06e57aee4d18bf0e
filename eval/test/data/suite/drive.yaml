# A cheap real episode for campaign tests: open-loop driving (system none) or std for 8 s among
# two pedestrians.
name: drive_test
map: ../../../../worlds/dynamic_world.yaml
robot: {preset: turtlebot3_waffle_pi, start: [1.0, 2.5, 0.0]}
goal: [9.0, 2.5, 0.0]
time_limit: 8
pedestrians:
  - {waypoints: [[2.0, 0.5], [2.0, 4.5]], speed: 1.0, mode: pingpong, phase: random, radius: 0.15}
  - {waypoints: [[2.6, 0.5], [2.6, 4.5]], speed: 1.0, mode: pingpong, phase: random, radius: 0.15}
drive: [{until: 8.0, v: 0.25, w: 0.0}]
