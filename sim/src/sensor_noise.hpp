#pragma once
// Fast seeded Gaussian noise for the sensors. The LIDAR alone needs 1,800 samples per simulated
// second; Rng::normal (polar method: two draws, a log and a sqrt per pair) would cost more than
// the rest of the simulator. Instead: inverse-CDF sampling from a table of 4,096 equiprobable
// standard-normal quantiles, four 12-bit indices per 53-bit draw of dmsnav::Rng. The result is
// a 4,096-point discrete approximation of N(0, 1) (rescaled to unit variance, tails cut at
// 3.7 sigma), deterministic from the seed.

#include <cstdint>
#include <vector>

#include "dmsnav/core/random.hpp"

namespace dmsnav::sim {

/// Inverse standard-normal CDF (Acklam's rational approximation, relative error < 1.2e-9).
double inverseNormalCdf(double p);

/// The 4,096 equiprobable quantiles, built once per simulation and shared by the sensors.
class NormalTable {
 public:
  static constexpr unsigned kBits = 12;
  static constexpr uint64_t kSize = uint64_t{1} << kBits;
  NormalTable();
  double operator[](uint64_t i) const { return values_[i]; }

 private:
  std::vector<double> values_;
};

class SensorNoise {
 public:
  /// `table` must outlive this.
  SensorNoise(uint64_t seed, const NormalTable& table) : rng_(seed), table_(table) {}
  /// A standard-normal sample.
  double gaussian() {
    if (left_ == 0) {
      bits_ = static_cast<uint64_t>(rng_.uniform() * 0x1p53);
      left_ = 4;
    }
    --left_;
    const double z = table_[bits_ & (NormalTable::kSize - 1)];
    bits_ >>= NormalTable::kBits;
    return z;
  }
  double gaussian(double sigma) { return sigma * gaussian(); }
  Rng& rng() { return rng_; }

 private:
  Rng rng_;
  const NormalTable& table_;
  uint64_t bits_{0};
  int left_{0};
};

}  // namespace dmsnav::sim
