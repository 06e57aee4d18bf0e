# Thesis Table 9: dynamic_world with three pedestrians at 0.5, 0.75 and 1.0 m/s, 25 runs each,
# std vs dms. Cells: dynamic_world_peds_0.5, dynamic_world_peds_0.75, dynamic_world_peds_1.0.
name: table9
systems: [std, dms]
runs: 25
seed: 1
scenarios:
  - file: ../scenarios/dynamic_world/peds.yaml
    vary: {pedestrians[*].speed: [0.5, 0.75, 1.0]}
