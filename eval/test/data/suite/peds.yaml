# A small scenario for suite tests: two pedestrians whose speed a suite sweeps.
name: peds_test
map: ../../../../worlds/dynamic_world.yaml
robot: {preset: turtlebot3_waffle_pi, start: [1.0, 2.5, 0.0]}
goal: [9.0, 2.5, 0.0]
time_limit: 30
pedestrians:
  - {waypoints: [[3.0, 0.5], [3.0, 4.5]], speed: 1.0, mode: pingpong, phase: random, radius: 0.15}
  - {waypoints: [[5.0, 0.5], [5.0, 4.5]], speed: 1.0, mode: pingpong, phase: random, radius: 0.15}
