name: real_test
systems: [none, std]
runs: 2
seed: 3
scenarios:
  - file: drive.yaml
    vary: {pedestrians[*].speed: [0.5, 1.0]}
  - {file: crash.yaml, runs: 1}
