#pragma once
/// Binomial confidence intervals for the rates in reports (SPEC 11: 95% Wilson intervals).

#include <optional>

namespace dmsnav::eval {

struct Interval {
  double low{0.0};
  double high{1.0};
};

/// z for a two-sided 95% interval.
inline constexpr double kZ95 = 1.959963984540054;

/// The Wilson score interval of `successes` out of `trials` (E. B. Wilson 1927), which, unlike the
/// normal approximation, stays inside [0, 1] and is sensible at 0 and n successes. Nothing when
/// trials is 0. Requires 0 <= successes <= trials.
std::optional<Interval> wilsonInterval(long successes, long trials, double z = kZ95);

}  // namespace dmsnav::eval
