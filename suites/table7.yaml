# Thesis Table 7: the house fault scenarios with the thesis' run counts (5 per sensor test, 10 for
# collision, battery and planner tests), std vs dms.
name: table7
systems: [std, dms]
seed: 1
scenarios:
  - {file: ../scenarios/house/lidar_1.yaml, runs: 5}
  - {file: ../scenarios/house/lidar_2.yaml, runs: 5}
  - {file: ../scenarios/house/lidar_3.yaml, runs: 5}
  - {file: ../scenarios/house/imu_1.yaml, runs: 5}
  - {file: ../scenarios/house/imu_2.yaml, runs: 5}
  - {file: ../scenarios/house/imu_3.yaml, runs: 5}
  - {file: ../scenarios/house/odom_1.yaml, runs: 5}
  - {file: ../scenarios/house/odom_2.yaml, runs: 5}
  - {file: ../scenarios/house/odom_3.yaml, runs: 5}
  - {file: ../scenarios/house/collision_1.yaml, runs: 10}
  - {file: ../scenarios/house/collision_2.yaml, runs: 10}
  - {file: ../scenarios/house/battery_1.yaml, runs: 10}
  - {file: ../scenarios/house/gl_pl_1.yaml, runs: 10}
