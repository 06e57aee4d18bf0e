#include "dmsnav/core/random.hpp"

#include <charconv>
#include <cmath>

namespace dmsnav {

uint64_t mixSeed(uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

uint64_t deriveSeed(uint64_t base, uint64_t a, uint64_t b, uint64_t c) {
  return mixSeed(mixSeed(mixSeed(mixSeed(base) ^ a) ^ b) ^ c) & kMaxSeed;
}

std::optional<uint64_t> parseSeed(std::string_view text) {
  uint64_t value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  // from_chars accepts no sign or space; an overflow of uint64 is errc::result_out_of_range.
  if (text.empty() || ec != std::errc() || ptr != end || !isValidSeed(value)) return std::nullopt;
  return value;
}

double Rng::uniform() {
  // 53 random bits into [0, 1): exact and library-independent.
  return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
}

uint64_t Rng::index(uint64_t n) {
  if (n <= 1) return 0;
  // Rejection sampling to avoid modulo bias.
  const uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  uint64_t r = engine_();
  while (r >= limit) r = engine_();
  return r % n;
}

double Rng::normal(double mean, double sigma) {
  if (has_spare_) {
    has_spare_ = false;
    return mean + sigma * spare_;
  }
  double u = 0.0, v = 0.0, s = 0.0;
  do {
    u = uniform() * 2.0 - 1.0;
    v = uniform() * 2.0 - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double factor = std::sqrt(-2.0 * std::log(s) / s);
  spare_ = v * factor;
  has_spare_ = true;
  return mean + sigma * u * factor;
}

}  // namespace dmsnav
