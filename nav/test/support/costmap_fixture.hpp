#pragma once
// Builds costmap layers outside a stack: a bus, odometry at a chosen pose and a layered costmap.

#include <memory>

#include "dmsnav/core/bus.hpp"
#include "dmsnav/nav/layer_registry.hpp"
#include "dmsnav/nav/layered_costmap.hpp"
#include "dmsnav/nav/localization.hpp"

namespace dmsnav::nav::test {

struct CostmapFixture {
  Bus bus;
  std::unique_ptr<RobotState> robot;
  LayeredCostmap costmap;
  ParamReport report;

  CostmapFixture(bool rolling, bool track_unknown)
      : robot(std::make_unique<RobotState>(bus, std::make_unique<OdometryLocalization>(bus))),
        costmap(rolling, track_unknown) {}

  /// Publishes odometry (odom frame) and, once, the initial pose so map == odom.
  void setPose(const Pose2D& pose) {
    msg::Odometry o;
    o.header.stamp = bus.now();
    o.pose.pose = msg::toPose(pose);
    bus.publish("/odom", o);
    if (bus.latest<msg::PoseStamped>("/initialpose") == nullptr) {
      msg::PoseStamped p;
      p.pose = o.pose.pose;  // map == odom
      bus.publish("/initialpose", p);
    }
  }
  LayerContext context(Frame frame) { return {&bus, robot.get(), &costmap, frame, "test"}; }
};

/// A scan from the robot centre with `ranges` evenly over [0, 2 pi).
inline msg::LaserScan makeScan(Time stamp, const std::vector<float>& ranges) {
  msg::LaserScan s;
  s.header.stamp = stamp;
  s.angle_min = 0.0F;
  s.angle_increment = static_cast<float>(2.0 * 3.14159265358979 / ranges.size());
  s.angle_max = s.angle_increment * static_cast<float>(ranges.size() - 1);
  s.range_min = 0.1F;
  s.range_max = 3.5F;
  s.ranges = ranges;
  return s;
}

}  // namespace dmsnav::nav::test
