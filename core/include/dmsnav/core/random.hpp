#pragma once
/// Seeded random numbers that are bit-for-bit identical on every standard library:
/// std::mt19937_64 is fully specified, but std::normal_distribution is not, so the
/// distributions here are written out.

#include <cstdint>
#include <optional>
#include <random>
#include <string_view>

namespace dmsnav {

/// The largest seed the project uses or accepts: 2^53 - 1. Seeds travel through JSON into
/// JavaScript (replays) and jq 1.6, which hold numbers as doubles; above 2^53 a seed comes back
/// with other digits (11118928094391531714 reads as 11118928094391532000) and replays nothing.
inline constexpr uint64_t kMaxSeed = (uint64_t{1} << 53) - 1;
/// What a message about a too-large user-given seed expects (a suite's `seed:`, `--seed`).
inline constexpr const char* kSeedExpectation = "an integer below 2^53 (9007199254740992)";
/// True when `seed` is one the project accepts from a user (seed <= kMaxSeed).
constexpr bool isValidSeed(uint64_t seed) { return seed <= kMaxSeed; }
/// Parses a decimal seed text (digits only, no sign) at most kMaxSeed; nothing otherwise.
std::optional<uint64_t> parseSeed(std::string_view text);

/// SplitMix64 finaliser: a well-mixed 64-bit hash of x.
uint64_t mixSeed(uint64_t x);
/// A seed derived from a base seed and up to three stream indices (episode, entry, component):
/// the hash masked to its low 53 bits, so every derived seed is at most kMaxSeed and survives a
/// trip through JSON doubles exactly.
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
