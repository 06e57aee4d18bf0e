# A short navigation task in the test room (about 2 m), with one pedestrian behind the inner
# wall: small enough for a std determinism test.
name: room_nav
map: room.yaml
robot: {preset: turtlebot3_waffle_pi, start: [0.6, 0.6, 0.0]}
goal: [1.4, 2.3, 1.5708]
time_limit: 40
pedestrians:
  - {waypoints: [[3.0, 0.5], [3.0, 2.0]], speed: 0.5, mode: pingpong, phase: random, radius: 0.15}
