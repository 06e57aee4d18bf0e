#pragma once
// A test double for the simulator: a kinematic unicycle that follows /cmd_vel exactly,
// publishes exact /odom at 30 Hz and a ray-cast /scan (360 beams, base frame at the robot
// centre) from an occupancy grid at 5 Hz, and records contact of its disc with occupied cells.

#include <string>

#include "dmsnav/core/bus.hpp"
#include "dmsnav/core/executor.hpp"
#include "dmsnav/core/messages.hpp"

namespace dmsnav::nav::test {

struct UnicycleSimOptions {
  Pose2D start{};
  double radius{0.2};     ///< m, for contact checks
  double range_max{3.5};  ///< m (LDS-01)
  double range_min{0.12};
  int beams{360};
  double physics_hz{100.0};
};

/// Builds an occupancy grid of `width` x `height` metres at `resolution` with a border wall;
/// `walls` are filled boxes {x0, y0, x1, y1} in metres.
msg::OccupancyGrid makeGrid(double width, double height, double resolution,
                            const std::vector<std::array<double, 4>>& walls);

class UnicycleSim : public Component {
 public:
  UnicycleSim(Bus& bus, const msg::OccupancyGrid& map, const UnicycleSimOptions& options);
  std::string_view name() const override { return "unicycle_sim"; }
  Duration period() const override { return period_; }
  void tick(Time now) override;

  /// Publishes /map and /initialpose (what the episode runner does at t = 0).
  void publishStart();
  const Pose2D& pose() const { return pose_; }
  bool contact() const { return contact_; }
  int contactTicks() const { return contact_ticks_; }
  double pathLength() const { return path_length_; }
  bool occupied(Vec2 p) const;

 private:
  void publishOdom(Time now);
  void publishScan(Time now);
  Bus& bus_;
  msg::OccupancyGrid map_;
  UnicycleSimOptions options_;
  Duration period_;
  Pose2D pose_;
  Vec2 origin_{};
  msg::Twist cmd_{};
  int64_t ticks_{0};
  bool contact_{false};
  int contact_ticks_{0};
  double path_length_{0.0};
};

}  // namespace dmsnav::nav::test
