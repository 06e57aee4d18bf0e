#pragma once
/// The tick clock. Timeout, Delay, Sleep and rate-limited nodes read simulated time from it,
/// never std::chrono::steady_clock, so trees are deterministic in simulation and tests.

#include <functional>

#include "dmsnav/core/time.hpp"

namespace dmsnav::bt {

/// Returns the current simulated time.
using ClockFn = std::function<Time()>;

/// A clock that moves only when told to; the default clock of a Tree.
class ManualClock {
 public:
  Time now() const { return now_; }
  void set(Time t) { now_ = t; }
  void advance(Duration d) { now_ = now_ + d; }

 private:
  Time now_{};
};

}  // namespace dmsnav::bt
