name: broken
map: room.yaml
robot: {preset: turtlebot3_waffle_pi, start: [1.0, 1.0, 0.0]
