#include "support/sim_fixture.hpp"

#include "dmsnav/core/map_io.hpp"

namespace dmsnav::sim::testing {

WorldConfig dynamicWorld(uint64_t seed) {
  WorldConfig c;
  c.map = loadMap(std::string(DMSNAV_SOURCE_DIR) + "/worlds/dynamic_world.yaml");
  c.robot.start = {1.0, 2.5, 0.0};
  c.seed = seed;
  return c;
}

WorldConfig emptyRoom(double size, uint64_t seed) {
  WorldConfig c;
  const double res = 0.05;
  const int inner = static_cast<int>(size / res + 0.5);
  const int n = inner + 2;  // one wall cell on each side
  c.map.info.resolution = static_cast<float>(res);
  c.map.info.width = static_cast<uint32_t>(n);
  c.map.info.height = static_cast<uint32_t>(n);
  c.map.info.origin.position = {-res, -res, 0.0};
  c.map.data.assign(static_cast<std::size_t>(n * n), 0);
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      if (x == 0 || y == 0 || x == n - 1 || y == n - 1) {
        c.map.data[static_cast<std::size_t>(y * n + x)] = 100;
      }
    }
  }
  c.robot.start = {size / 2.0, size / 2.0, 0.0};
  c.seed = seed;
  return c;
}

PedestrianConfig standingPedestrian(Vec2 at, double radius) {
  PedestrianConfig p;
  p.waypoints = {at};
  p.speed = 0.0;
  p.radius = radius;
  return p;
}

void ConstantDriver::tick(Time now) {
  if (now.seconds() >= until_) return;
  msg::Twist t;
  t.linear.x = v_;
  t.angular.z = w_;
  bus_.publish("/cmd_vel", t);
}

Harness::Harness(const WorldConfig& config) {
  bus.subscribe<Event>(kEventsTopic, [this](const Event& e) { events.push_back(e); });
  sim = std::make_unique<Simulation>(config, bus, executor);
}

std::vector<Event> Harness::eventsOf(const std::string& type) const {
  std::vector<Event> out;
  for (const Event& e : events) {
    if (e.type == type) out.push_back(e);
  }
  return out;
}

}  // namespace dmsnav::sim::testing
