#include "sensor_noise.hpp"

#include <cmath>

namespace dmsnav::sim {
namespace {

// P. J. Acklam, "An algorithm for computing the inverse normal cumulative distribution
// function" (2003): rational approximations in the central region and the two tails.
constexpr double kA[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                         1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
constexpr double kB[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                         6.680131188771972e+01, -1.328068155288572e+01};
constexpr double kC[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                         -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
constexpr double kD[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                         3.754408661907416e+00};
constexpr double kLow = 0.02425;

double tail(double p) {
  const double q = std::sqrt(-2.0 * std::log(p));
  return (((((kC[0] * q + kC[1]) * q + kC[2]) * q + kC[3]) * q + kC[4]) * q + kC[5]) /
         ((((kD[0] * q + kD[1]) * q + kD[2]) * q + kD[3]) * q + 1.0);
}

}  // namespace

double inverseNormalCdf(double p) {
  if (p < kLow) return tail(p);
  if (p > 1.0 - kLow) return -tail(1.0 - p);
  const double q = p - 0.5;
  const double r = q * q;
  return (((((kA[0] * r + kA[1]) * r + kA[2]) * r + kA[3]) * r + kA[4]) * r + kA[5]) * q /
         (((((kB[0] * r + kB[1]) * r + kB[2]) * r + kB[3]) * r + kB[4]) * r + 1.0);
}

NormalTable::NormalTable() : values_(kSize) {
  double sum2 = 0.0;
  for (uint64_t i = 0; i < kSize; ++i) {
    values_[i] = inverseNormalCdf((static_cast<double>(i) + 0.5) / static_cast<double>(kSize));
    sum2 += values_[i] * values_[i];
  }
  // The quantiles are symmetric (mean 0); rescale so the discrete distribution has variance 1.
  const double scale = 1.0 / std::sqrt(sum2 / static_cast<double>(kSize));
  for (double& z : values_) z *= scale;
}

}  // namespace dmsnav::sim
