# The small campaign of tools/slurm_campaign.sh: 18 episodes (std and dms on the same seeds), a mix
# of cheap and expensive cells so that the round-robin shards differ: Table 9's pedestrians at two
# speeds, a LIDAR fault (std fails, dms recovers), random start/goal pairs in the house. About 10 s
# with --jobs 2 on 2 cores. Fixed seed: the campaign is the same on every machine.
name: slurm_smoke
systems: [std, dms]
seed: 7
scenarios:
  - file: ../scenarios/dynamic_world/peds.yaml
    vary: {pedestrians[*].speed: [0.5, 1.0]}
    runs: 2
  - {file: ../scenarios/house/lidar_1.yaml, runs: 2}
  - {file: ../scenarios/house/goals_template.yaml, runs: 3}
