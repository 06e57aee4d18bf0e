#pragma once
/// Helpers shared by the benchmark programs.

#include <cmath>
#include <filesystem>
#include <limits>

#include "dmsnav/core/geometry.hpp"
#include "dmsnav/core/messages.hpp"

namespace dmsnav::bench {

inline std::filesystem::path houseMap() {
  return std::filesystem::path(DMSNAV_SOURCE_DIR) / "worlds/house.yaml";
}

/// A noiseless 360-beam scan from `pose` against `map`, marching each ray in 12.5 mm steps from
/// `range_min` to `range_max`; a ray ends at the first cell whose value is at least `occupied`
/// (or off the map), infinity when it hits nothing.
inline msg::LaserScan scanFrom(const msg::OccupancyGrid& map, const Pose2D& pose, Time stamp,
                               float range_min, float range_max, int occupied) {
  msg::LaserScan s;
  s.header.stamp = stamp;
  s.header.frame_id = "base_scan";
  s.angle_increment = static_cast<float>(2.0 * kPi / 360.0);
  s.angle_max = s.angle_increment * 359.0F;
  s.range_min = range_min;
  s.range_max = range_max;
  const Pose2D origin = msg::toPose2D(map.info.origin);
  for (int i = 0; i < 360; ++i) {
    const double a = pose.theta + i * s.angle_increment;
    float range = std::numeric_limits<float>::infinity();
    for (double r = range_min; r <= range_max; r += 0.0125) {
      const int x = static_cast<int>((pose.x + r * std::cos(a) - origin.x) / map.info.resolution);
      const int y = static_cast<int>((pose.y + r * std::sin(a) - origin.y) / map.info.resolution);
      if (x < 0 || y < 0 || x >= static_cast<int>(map.info.width) ||
          y >= static_cast<int>(map.info.height) || map.data[y * map.info.width + x] >= occupied) {
        range = static_cast<float>(r);
        break;
      }
    }
    s.ranges.push_back(range);
  }
  return s;
}

}  // namespace dmsnav::bench
