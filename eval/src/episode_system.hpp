#pragma once
// The system under test inside one episode (SPEC 5): what the runner starts at t = 0 and asks
// for status while it steps. Private to eval.

#include <map>
#include <memory>
#include <optional>
#include <string>

#include "dmsnav/core/bus.hpp"
#include "dmsnav/core/executor.hpp"
#include "dmsnav/core/geometry.hpp"
#include "dmsnav/eval/scenario.hpp"

namespace dmsnav::eval {

enum class SystemStatus {
  kIdle,         ///< nothing to do (no goal)
  kRunning,      ///< navigating or driving
  kGoalReached,  ///< the navigator reported success
  kAborted,      ///< the navigator gave up
  kCancelled,    ///< the goal was cancelled (by a supervisor)
  kDone,         ///< `none`: the drive segments are over
};

class EpisodeSystem {
 public:
  virtual ~EpisodeSystem() = default;
  /// Called once at t = 0, after /map and /initialpose went out.
  virtual void start(const std::optional<Pose2D>& goal) = 0;
  virtual SystemStatus status() const = 0;
  /// Recovery behaviours run so far (spin, backup, wait, clear_costmap, ...).
  virtual std::map<std::string, int> recoveries() const { return {}; }
  /// Whether navigation failure ends the episode (a supervisor may instead retry).
  virtual bool endsOnAbort() const { return true; }
};

/// `none`: open-loop drive segments on /cmd_vel, zero after the last one.
std::unique_ptr<EpisodeSystem> makeNoneSystem(const Scenario& scenario, Bus& bus,
                                              Executor& executor);
/// `std`: nav::NavStack with /cmd_vel driven directly (no velocity mux). `seed` is the episode's:
/// the stack derives its own streams (AMCL's particles) from it.
std::unique_ptr<EpisodeSystem> makeStdSystem(const Scenario& scenario, uint64_t seed, Bus& bus,
                                             Executor& executor);

}  // namespace dmsnav::eval
