# 50 seeded random start/goal pairs in the house (SPEC 4 `random` poses, at least 2 m apart):
# the navigation stack's acceptance suite (issue: std reaches at least 98% with no collision).
name: house_goals
systems: [std]
runs: 50
seed: 1
scenarios:
  - file: ../scenarios/house/goals_template.yaml
