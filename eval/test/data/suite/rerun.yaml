# Rerun tests: a two-key sweep and a plain entry of a cheap open-loop episode, at the largest
# base seed a suite may give (2^53 - 1).
name: rerun_test
systems: [none]
runs: 2
seed: 9007199254740991
scenarios:
  - file: drive.yaml
    vary: {pedestrians[*].speed: [0.5, 1.0], time_limit: [6]}
  - {file: drive.yaml, runs: 1}
