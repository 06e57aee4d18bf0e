#include "dmsnav/eval/wilson.hpp"

#include <algorithm>
#include <cmath>

#include "dmsnav/core/error.hpp"

namespace dmsnav::eval {

std::optional<Interval> wilsonInterval(long successes, long trials, double z) {
  DMSNAV_ASSERT(successes >= 0 && successes <= trials);
  if (trials == 0) return std::nullopt;
  const double n = static_cast<double>(trials);
  const double p = static_cast<double>(successes) / n;
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denominator;
  const double half = z / denominator * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  // At k = 0 or k = n the exact bound is 0 or 1; clamp rounding so it prints as such.
  Interval interval{std::max(0.0, centre - half), std::min(1.0, centre + half)};
  if (successes == 0) interval.low = 0.0;
  if (successes == trials) interval.high = 1.0;
  return interval;
}

}  // namespace dmsnav::eval
