# A small valid scenario on the test room.
name: room_basic
map: room.yaml
robot: {preset: turtlebot3_waffle_pi, start: [0.6, 0.6, 0.0]}
goal: [3.4, 0.6, 0.0]
time_limit: 30
pedestrians:
  - {waypoints: [[1.0, 2.5], [1.8, 2.5]], speed: 0.5, mode: pingpong, phase: random, radius: 0.15}
  - {trajectory: {file: trajectory_ok.txt, id: 1, offset: [0.0, 1.0], time_offset: 2.0, frame_rate: 2.5}, radius: 0.2}
