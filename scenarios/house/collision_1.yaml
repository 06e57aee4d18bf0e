# Thesis Table 6, collision_1: the robot stands in the corridor and a person walking along it
# (a scripted pedestrian that ignores the robot, like a Gazebo actor) runs into its front bumper.
# Success: navigation is cancelled, the collision object is put on the map and every component
# is checked (the supervisor waits for the contact to end before resuming).
name: collision_1
map: ../../worlds/house.yaml
robot: {preset: turtlebot3_waffle_pi, start: [7.5, 5.0, 0.0]}
time_limit: 40
end_on_collision: false
pedestrians:
  - {waypoints: [[11.0, 5.0], [4.0, 5.0]], speed: 0.5, mode: once, phase: 0.0, radius: 0.2}
expect: [navigation_cancelled, collision_marked_on_map, components_checked]
