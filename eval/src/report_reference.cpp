// The thesis' own numbers (SPEC 12: its Tables 7 and 9) for the reference columns.
#include "dmsnav/eval/report.hpp"

namespace dmsnav::eval {

std::vector<Table7Reference> table7Reference() {
  return {{"lidar_1", 5, 0, 100},     {"lidar_2", 5, 0, 100},     {"lidar_3", 5, 0, 100},
          {"imu_1", 5, 0, 100},       {"imu_2", 5, 0, 100},       {"imu_3", 5, 0, 100},
          {"odom_1", 5, 0, 100},      {"odom_2", 5, 0, 100},      {"odom_3", 5, 0, 100},
          {"collision_1", 10, 0, 80}, {"collision_2", 10, 0, 60}, {"battery_1", 10, 0, 100},
          {"gl_pl_1", 10, 0, 90}};
}

std::vector<Table9Reference> table9Reference() {
  return {{"0.5", {96, 100}, {0, 8}, {4, 0}},
          {"0.75", {64, 72}, {0, 28}, {36, 28}},
          {"1.0", {28, 48}, {0, 44}, {72, 52}}};
}

}  // namespace dmsnav::eval
