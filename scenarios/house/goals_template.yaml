# Random start and goal in the house (SPEC 4 `random`), drawn from the episode seed: free cells
# at least 0.4 m from anything, the goal at least 2 m from the start and reachable. The
# house_goals suite runs it with many seeds.
name: house_goals
map: ../../worlds/house.yaml
robot: {preset: turtlebot3_waffle_pi, start: random}
goal: random
random_poses: {clearance: 0.4, min_distance: 2.0}
time_limit: 180
expect: [reach_goal, no_collision]
