#pragma once
// The physics component (priority -100, so it runs before the sensors at the same instant):
// pedestrians, differential-drive motion with limits, physical contacts, ground truth, faults.

#include <string_view>

#include "dmsnav/core/executor.hpp"
#include "fault_injector.hpp"
#include "sim_state.hpp"

namespace dmsnav::sim {

class Physics : public Component {
 public:
  Physics(SimState& state, FaultInjector& faults);
  std::string_view name() const override { return "sim_physics"; }
  Duration period() const override { return period_; }
  /// Integrates the step (now - period, now].
  void tick(Time now) override;

 private:
  void updateVelocity(Time now, double dt);
  /// Moves the robot as far along this step's arc as it can go without overlapping a wall,
  /// object or (approaching) pedestrian; returns what stopped it, kNone when nothing did.
  ContactKind move(double dt);
  bool blockedAt(const Pose2D& from, const Box& from_box, const Pose2D& to, const Box& to_box,
                 ContactKind& kind) const;
  void updateContact(ContactKind blocked_by);
  void updateTilt(double t, double dt);
  void updateTruth(const Pose2D& before, double dt);

  SimState& state_;
  FaultInjector& faults_;
  Duration period_;
};

/// Pose after driving at (v, w) for dt from `pose` (midpoint rule on the heading).
Pose2D integrateDiffDrive(const Pose2D& pose, double v, double w, double dt);

}  // namespace dmsnav::sim
