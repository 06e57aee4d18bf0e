#pragma once
/// Simulated time. Integer nanoseconds so that rates and schedules never drift (a 30 Hz sensor
/// fires at exactly the same instants in every run); seconds are derived.

#include <cmath>
#include <compare>
#include <cstdint>

namespace dmsnav {

/// A span of simulated time in nanoseconds.
struct Duration {
  int64_t ns{0};

  static constexpr Duration fromSeconds(double s) {
    return Duration{static_cast<int64_t>(s * 1e9 + (s >= 0 ? 0.5 : -0.5))};
  }
  static constexpr Duration fromMilliseconds(int64_t ms) { return Duration{ms * 1'000'000}; }
  static constexpr Duration fromHz(double hz) { return fromSeconds(1.0 / hz); }
  constexpr double seconds() const { return static_cast<double>(ns) * 1e-9; }

  constexpr auto operator<=>(const Duration&) const = default;
  constexpr Duration operator+(Duration o) const { return {ns + o.ns}; }
  constexpr Duration operator-(Duration o) const { return {ns - o.ns}; }
  constexpr Duration operator*(int64_t k) const { return {ns * k}; }
};

/// A point in simulated time, nanoseconds since the start of the episode.
struct Time {
  int64_t ns{0};

  static constexpr Time fromSeconds(double s) { return Time{Duration::fromSeconds(s).ns}; }
  constexpr double seconds() const { return static_cast<double>(ns) * 1e-9; }

  constexpr auto operator<=>(const Time&) const = default;
  constexpr Time operator+(Duration d) const { return {ns + d.ns}; }
  constexpr Time operator-(Duration d) const { return {ns - d.ns}; }
  constexpr Duration operator-(Time o) const { return {ns - o.ns}; }
};

}  // namespace dmsnav
