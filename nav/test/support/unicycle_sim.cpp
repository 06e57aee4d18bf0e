#include "support/unicycle_sim.hpp"

#include <cmath>
#include <limits>

namespace dmsnav::nav::test {

msg::OccupancyGrid makeGrid(double width, double height, double resolution,
                            const std::vector<std::array<double, 4>>& walls) {
  msg::OccupancyGrid g;
  g.header.frame_id = "map";
  g.info.resolution = static_cast<float>(resolution);
  g.info.width = static_cast<uint32_t>(std::lround(width / resolution));
  g.info.height = static_cast<uint32_t>(std::lround(height / resolution));
  g.data.assign(static_cast<std::size_t>(g.info.width) * g.info.height, 0);
  for (uint32_t y = 0; y < g.info.height; ++y) {
    for (uint32_t x = 0; x < g.info.width; ++x) {
      const double cx = (x + 0.5) * resolution;
      const double cy = (y + 0.5) * resolution;
      bool wall = x == 0 || y == 0 || x + 1 == g.info.width || y + 1 == g.info.height;
      for (const auto& w : walls) {
        wall = wall || (cx >= w[0] && cx <= w[2] && cy >= w[1] && cy <= w[3]);
      }
      if (wall) g.data[y * g.info.width + x] = 100;
    }
  }
  return g;
}

UnicycleSim::UnicycleSim(Bus& bus, const msg::OccupancyGrid& map, const UnicycleSimOptions& options)
    : bus_(bus),
      map_(map),
      options_(options),
      period_(Duration::fromHz(options.physics_hz)),
      pose_(options.start),
      origin_(msg::toPose2D(map.info.origin).position()) {
  bus_.subscribe<msg::Twist>("/cmd_vel", [this](const msg::Twist& t) { cmd_ = t; });
}

void UnicycleSim::publishStart() {
  bus_.publish("/map", map_);
  msg::PoseStamped p;
  p.header.frame_id = "map";
  p.header.stamp = bus_.now();
  p.pose = msg::toPose(options_.start);
  bus_.publish("/initialpose", p);
}

bool UnicycleSim::occupied(Vec2 p) const {
  const double res = map_.info.resolution;
  const int x = static_cast<int>(std::floor((p.x - origin_.x) / res));
  const int y = static_cast<int>(std::floor((p.y - origin_.y) / res));
  if (x < 0 || y < 0 || x >= static_cast<int>(map_.info.width) ||
      y >= static_cast<int>(map_.info.height)) {
    return true;
  }
  return map_.data[static_cast<std::size_t>(y) * map_.info.width + x] >= 65;
}

void UnicycleSim::tick(Time now) {
  if (ticks_ > 0) {
    const double dt = period_.seconds();
    const Pose2D before = pose_;
    pose_.x += cmd_.linear.x * std::cos(pose_.theta) * dt;
    pose_.y += cmd_.linear.x * std::sin(pose_.theta) * dt;
    pose_.theta = normalizeAngle(pose_.theta + cmd_.angular.z * dt);
    path_length_ += distance(before.position(), pose_.position());
  }
  contact_ = false;
  for (int i = 0; i < 16 && !contact_; ++i) {
    const double a = i * kPi / 8.0;
    contact_ = occupied(pose_.position() + Vec2{std::cos(a), std::sin(a)} * options_.radius);
  }
  if (contact_) ++contact_ticks_;
  const int64_t per_odom = static_cast<int64_t>(std::lround(options_.physics_hz / 30.0));
  const int64_t per_scan = static_cast<int64_t>(std::lround(options_.physics_hz / 5.0));
  if (ticks_ % per_odom == 0) publishOdom(now);
  if (ticks_ % per_scan == 0) publishScan(now);
  ++ticks_;
}

void UnicycleSim::publishOdom(Time now) {
  // odom starts at identity at the start pose.
  const Pose2D odom = options_.start.inverse().compose(pose_);
  msg::Odometry o;
  o.header.stamp = now;
  o.header.frame_id = "odom";
  o.child_frame_id = "base_link";
  o.pose.pose = msg::toPose(odom);
  o.twist.twist = cmd_;
  bus_.publish("/odom", o);
}

void UnicycleSim::publishScan(Time now) {
  msg::LaserScan s;
  s.header.stamp = now;
  s.header.frame_id = "base_scan";
  s.angle_min = 0.0F;
  s.angle_increment = static_cast<float>(2.0 * kPi / options_.beams);
  s.angle_max = s.angle_increment * static_cast<float>(options_.beams - 1);
  s.range_min = static_cast<float>(options_.range_min);
  s.range_max = static_cast<float>(options_.range_max);
  s.scan_time = 0.2F;
  const double step = map_.info.resolution * 0.25;
  for (int i = 0; i < options_.beams; ++i) {
    const double a = pose_.theta + i * s.angle_increment;
    const Vec2 dir{std::cos(a), std::sin(a)};
    float range = std::numeric_limits<float>::infinity();
    for (double r = options_.range_min; r <= options_.range_max; r += step) {
      if (occupied(pose_.position() + dir * r)) {
        range = static_cast<float>(r);
        break;
      }
    }
    s.ranges.push_back(range);
  }
  bus_.publish("/scan", s);
}

}  // namespace dmsnav::nav::test
