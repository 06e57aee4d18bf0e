# Fuzz seed: two vary axes (index, [*] and a new key), per-entry runs, a sibling scenario.
name: two_axes
systems: [none, std]
runs: 2
seed: 7
scenarios:
  - file: peds.yaml
    vary: {pedestrians[*].speed: [0.5, 1.0], "pedestrians[0].radius": [0.2], time_limit: [10]}
  - {file: ../scenarios/house/lidar_1.yaml, runs: 1, vary: {robot.start: [[7.5, 5.0, 0.0]]}}
