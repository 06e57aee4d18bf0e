# Predictive avoidance (system dms-predictive, beyond the thesis): people tracked from the whole
# LIDAR range, their motion predicted against the static map, and a time-aware controller plugin
# that plans path position x speed x time against the prediction. Eigen carries the covariances.
# The tests render people through the simulator's LIDAR and read ETH/UCY through its parser, so
# they (only they) link the simulator.
dmsnav_layer(NAME predictive DEPS dmsnav::core dmsnav::nav dmsnav::dynamic Eigen3::Eigen
             TEST_DEPS dmsnav::sim PCH <yaml-cpp/yaml.h> <Eigen/Core>)
