# Thesis Table 6, collision_2: the robot drives at 0.25 m/s along the corridor toward the goal
# and hits a 5 cm high box below the LIDAR plane (not on the map, invisible to the LIDAR).
# Success: navigation is cancelled, the box is put on the map, components are checked and
# navigation resumes around it.
name: collision_2
map: ../../worlds/house.yaml
robot: {preset: turtlebot3_waffle_pi, start: [1.5, 5.0, 0.0]}
goal: [12.0, 5.0, 0.0]
time_limit: 150
end_on_collision: false
objects:
  - {box: {center: [5.0, 5.0], size: [0.3, 0.3], yaw: 0.0}, height: 0.05}
expect: [navigation_cancelled, collision_marked_on_map, components_checked,
         resumed_after_collision]
# System 'none' only: 0.25 m/s straight into the box.
drive: [{until: 20.0, v: 0.25, w: 0.0}]
