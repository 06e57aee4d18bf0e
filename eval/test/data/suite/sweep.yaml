name: sweep_test
systems: [std, dms]
runs: 3
seed: 5
scenarios:
  - file: peds.yaml
    vary: {pedestrians[*].speed: [0.5, 0.75, 1.0]}
  - {file: peds.yaml, runs: 2, vary: {time_limit: [20]}}
