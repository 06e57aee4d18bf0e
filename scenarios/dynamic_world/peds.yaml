# The Table 9 scenario for suites: the same as peds_<speed>.yaml, with the pedestrians' speed
# swept by the suite's `vary: {pedestrians[*].speed: [0.5, 0.75, 1.0]}` (cells are named
# dynamic_world_peds_<speed>). On its own it runs at 1.0 m/s.
name: dynamic_world_peds
map: ../../worlds/dynamic_world.yaml
robot: {preset: turtlebot3_waffle_pi, start: [1.0, 2.5, 0.0]}
goal: [9.0, 2.5, 0.0]
time_limit: 120
end_on_collision: true
pedestrians:
  - {waypoints: [[3.0, 0.5], [3.0, 4.5]], speed: 1.0, mode: pingpong, phase: random, radius: 0.15}
  - {waypoints: [[5.0, 0.5], [5.0, 4.5]], speed: 1.0, mode: pingpong, phase: random, radius: 0.15}
  - {waypoints: [[7.0, 0.5], [7.0, 4.5]], speed: 1.0, mode: pingpong, phase: random, radius: 0.15}
expect: [reach_goal, no_collision]
drive: [{until: 34.0, v: 0.25, w: 0.0}]
