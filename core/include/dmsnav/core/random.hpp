#pragma once
/// Seeded random numbers that are bit-for-bit identical on every standard library:
/// std::mt19937_64 is fully specified, but std::normal_distribution is not, so the
/// distributions here are written out.

#include <cstdint>
#include <random>

namespace dmsnav {

/// SplitMix64 finaliser: a well-mixed 64-bit hash of x.
uint64_t mixSeed(uint64_t x);
/// A seed derived from a base seed and up to three stream indices (episode, entry, component).
uint64_t deriveSeed(uint64_t base, uint64_t a, uint64_t b = 0, uint64_t c = 0);

class Rng {
 public:
  explicit Rng(uint64_t seed) : engine_(mixSeed(seed)) {}
  /// Uniform in [0, 1).
  double uniform();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [0, n).
  uint64_t index(uint64_t n);
  /// Gaussian with the given mean and standard deviation (Marsaglia polar method).
  double normal(double mean = 0.0, double sigma = 1.0);

 private:
  std::mt19937_64 engine_;
  double spare_{0.0};
  bool has_spare_{false};
};

}  // namespace dmsnav
