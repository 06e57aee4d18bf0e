#include "progress.hpp"

#include <cstdio>

namespace dmsnav::eval {

void ProgressCounts::add(const EpisodeResult& result, bool now) {
  ++done;
  if (now) ++done_now;
  auto& [successes, episodes] = success[result.system];
  ++episodes;
  if (result.outcome == Outcome::kSuccess) ++successes;
}

std::string progressText(const ProgressCounts& counts, double elapsed_s) {
  const double rate = elapsed_s > 0.0 ? static_cast<double>(counts.done_now) / elapsed_s : 0.0;
  char text[160];
  std::snprintf(text, sizeof text, "eval %zu/%zu  %.1f ep/s", counts.done, counts.total, rate);
  std::string out = text;
  if (rate > 0.0 && counts.done < counts.total) {
    std::snprintf(text, sizeof text, "  ETA %.0f s",
                  static_cast<double>(counts.total - counts.done) / rate);
    out += text;
  }
  for (const std::string& system : counts.systems) {
    auto it = counts.success.find(system);
    if (it == counts.success.end() || it->second.second == 0) {
      out += "  " + system + " –";
      continue;
    }
    std::snprintf(text, sizeof text, "  %s %.0f%%", system.c_str(),
                  100.0 * it->second.first / it->second.second);
    out += text;
  }
  return out;
}

ProgressMeter::ProgressMeter(const ProgressOptions& options, std::size_t total,
                             const std::vector<EpisodeResult>& kept,
                             std::vector<std::string> systems)
    : options_(options), start_(std::chrono::steady_clock::now()), last_print_(start_) {
  counts_.total = total;
  counts_.systems = std::move(systems);
  for (const EpisodeResult& result : kept) counts_.add(result, false);
}

void ProgressMeter::add(const EpisodeResult& result) {
  counts_.add(result, true);
  print(false);
}

void ProgressMeter::tick() { print(false); }

void ProgressMeter::finish() {
  print(true);
  if (options_.stream != nullptr && options_.tty) *options_.stream << "\n";
  if (options_.stream != nullptr) options_.stream->flush();
}

void ProgressMeter::print(bool force) {
  if (options_.stream == nullptr) return;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_print_).count();
  const double period = options_.tty ? 0.1 : options_.plain_period_s;
  if (!force && since < period) return;
  last_print_ = now;
  const std::string line =
      progressText(counts_, std::chrono::duration<double>(now - start_).count());
  if (options_.tty) {
    // \033[K clears what a longer previous line left behind.
    *options_.stream << "\r" << line << "\033[K" << std::flush;
  } else {
    *options_.stream << line << "\n" << std::flush;
  }
}

}  // namespace dmsnav::eval
