# Thesis Table 9 (SPEC 3): dynamic_world, three pedestrians crossing the robot's 8 m path at
# 0.75 m/s, each starting at a phase drawn from the episode seed.
name: dynamic_world_peds_0.75
map: ../../worlds/dynamic_world.yaml
robot: {preset: turtlebot3_waffle_pi, start: [1.0, 2.5, 0.0]}
goal: [9.0, 2.5, 0.0]
time_limit: 120
end_on_collision: true
pedestrians:
  - {waypoints: [[3.0, 0.5], [3.0, 4.5]], speed: 0.75, mode: pingpong, phase: random, radius: 0.15}
  - {waypoints: [[5.0, 0.5], [5.0, 4.5]], speed: 0.75, mode: pingpong, phase: random, radius: 0.15}
  - {waypoints: [[7.0, 0.5], [7.0, 4.5]], speed: 0.75, mode: pingpong, phase: random, radius: 0.15}
expect: [reach_goal, no_collision]
# Only system 'none' reads this: a blind robot driving straight at 0.25 m/s (8 m in 32 s), the
# open-loop reference for how often a robot that ignores the pedestrians gets hit.
drive: [{until: 34.0, v: 0.25, w: 0.0}]
