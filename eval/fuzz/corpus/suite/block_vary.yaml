name: block_vary
runs: 1
scenarios:
  - file: ../../../../scenarios/dynamic_world/peds.yaml
    vary:
      pedestrians[*].speed: [0.5]
      faults: [[{target: lidar, at: {time: 1.0}, kind: dropout}]]
