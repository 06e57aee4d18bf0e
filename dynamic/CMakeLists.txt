# The dynamic-obstacle system (SPEC 9): detection, tracking, the velocity-shaped cost layer.
# Eigen carries the Kalman filter's matrices. The tests render real pedestrian trajectories through
# the simulator's LIDAR, so they (only they) link the simulator.
dmsnav_layer(NAME dynamic DEPS dmsnav::core dmsnav::nav Eigen3::Eigen TEST_DEPS dmsnav::sim
             PCH <yaml-cpp/yaml.h> <Eigen/Core>)
