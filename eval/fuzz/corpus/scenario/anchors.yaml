# Fuzz seed: anchors and aliases, flow and block styles, a pose given by an alias.
name: anchors
map: ../../../../worlds/dynamic_world.yaml
robot: {preset: turtlebot3_waffle_pi, start: &start [1.0, 2.5, 0.0]}
goal: [9.0, 2.5, 0.0]
pedestrians:
  - &ped {waypoints: [[3.0, 0.5], [3.0, 4.5]], speed: 1.0, mode: once}
  - *ped
expect:
  - reach_goal
