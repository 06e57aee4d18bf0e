#pragma once
// Test doubles for the simulator: worlds from the project's files, an open-loop driver and a
// harness that owns bus, executor and simulation.

#include <memory>
#include <string>
#include <vector>

#include "dmsnav/core/bus.hpp"
#include "dmsnav/core/event.hpp"
#include "dmsnav/core/executor.hpp"
#include "dmsnav/sim/simulation.hpp"

namespace dmsnav::sim::testing {

/// dynamic_world (SPEC 3) with the robot at (1, 2.5, 0), no pedestrians, objects or faults.
WorldConfig dynamicWorld(uint64_t seed = 1);
/// An empty closed room of size x size metres (walls outside [0, size]^2), 0.05 m cells.
WorldConfig emptyRoom(double size, uint64_t seed = 1);
/// A standing (single-waypoint) scripted pedestrian.
PedestrianConfig standingPedestrian(Vec2 at, double radius = 0.15);

/// Publishes a constant /cmd_vel every 0.05 s (a controller at 20 Hz) until `until` seconds.
class ConstantDriver : public Component {
 public:
  ConstantDriver(Bus& bus, double v, double w, double until = 1e9)
      : bus_(bus), v_(v), w_(w), until_(until) {}
  std::string_view name() const override { return "test_driver"; }
  Duration period() const override { return Duration::fromMilliseconds(50); }
  void tick(Time now) override;
  void set(double v, double w) {
    v_ = v;
    w_ = w;
  }

 private:
  Bus& bus_;
  double v_;
  double w_;
  double until_;
};

/// Bus + executor + simulation, plus every event published.
struct Harness {
  explicit Harness(const WorldConfig& config);
  void run(double seconds) { executor.runUntil(Time::fromSeconds(seconds)); }
  /// Events of `type`, in order.
  std::vector<Event> eventsOf(const std::string& type) const;

  Bus bus;
  Executor executor{bus};
  std::unique_ptr<Simulation> sim;
  std::vector<Event> events;
};

}  // namespace dmsnav::sim::testing
