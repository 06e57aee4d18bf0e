# Fuzz seed: most scenario fields once, on the eval tests' room (room.yaml, trajectory_ok.txt
# beside the document in the sandbox).
name: every_part
map: room.yaml
robot: {preset: turtlebot3_waffle_pi, start: [0.6, 0.6, 0.0]}
goal: random
random_poses: {clearance: 0.3, min_distance: 1.0}
time_limit: 30
end_on_collision: false
localization: odometry
params: ../../params/nav2_default.yaml
tree: ../../trees/navigate_to_pose.xml
objects:
  - {box: {center: [2.0, 2.0], size: [0.2, 0.3], yaw: 0.5}, height: 0.5}
  - {disc: {center: [3.0, 3.0], radius: 0.1}, height: 1.0}
pedestrian_contact: actor
pedestrian_time_offset: random
pedestrians:
  - {waypoints: [[1.0, 2.5], [1.8, 2.5]], speed: 0.5, mode: loop, phase: 0.25, radius: 0.15, model: social_force, contact: physical}
  - {trajectory: {file: trajectory_ok.txt, id: 1, offset: [0.0, 1.0], time_offset: 2.0, frame_rate: 2.5}, radius: 0.2}
faults:
  - {target: lidar, at: {time: 2.0, on_collision: true}, kind: flapping, period: 2.0, silent_for: 0.5, restarts_needed: never}
  - {target: robot, at: {turn_rate_above: 0.1}, kind: tilt, roll_deg: 10, pitch_deg: -5, duration: 1.0}
  - {target: navigator, at: {speed_above: 0.1}, kind: hang}
battery: {initial: 50.0, idle_consumption: 0.01, drive_consumption: 0.2, rate_hz: 1.0}
expect: [restarted: lidar, no_collision]
drive: [{until: 1.0, v: 0.1, w: 0.2}, {until: 2.0}]
debug: {crash_at: 1.0, crash: throw}
