# Test-only: the episode aborts its process at 1.0 s of simulated time.
name: crash_test
map: ../../../../worlds/dynamic_world.yaml
robot: {preset: turtlebot3_waffle_pi, start: [1.0, 2.5, 0.0]}
goal: [9.0, 2.5, 0.0]
time_limit: 5
drive: [{until: 5.0, v: 0.2, w: 0.0}]
debug: {crash_at: 1.0, crash: abort}
