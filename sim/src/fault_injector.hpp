#pragma once
// SPEC 4 faults: sensor dropouts (with the /restart_sensor service that brings a driver back),
// planner deactivation through its lifecycle service, and tilt events.

#include <vector>

#include "sim_state.hpp"

namespace dmsnav::sim {

class FaultInjector {
 public:
  /// Validates the faults (target/kind pairs) and advertises /restart_sensor.
  explicit FaultInjector(SimState& state);
  /// Fires every fault whose trigger holds at time t (s) on the true state; each fires once.
  void check(double t);

 private:
  bool triggered(const FaultTrigger& at, double t) const;
  void fire(const FaultConfig& fault);
  msg::RestartSensorResponse restart(const msg::RestartSensorRequest& request);

  SimState& state_;
  std::vector<bool> fired_;
};

}  // namespace dmsnav::sim
