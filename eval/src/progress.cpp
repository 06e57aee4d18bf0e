#include "progress.hpp"

#include <cstdio>

namespace dmsnav::eval {

ProgressMeter::ProgressMeter(const ProgressOptions& options, std::size_t total,
                             std::size_t already_done, std::vector<std::string> systems)
    : options_(options),
      total_(total),
      done_(already_done),
      systems_(std::move(systems)),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

void ProgressMeter::add(const EpisodeResult& result) {
  ++done_;
  ++done_now_;
  auto& [successes, episodes] = success_[result.system];
  ++episodes;
  if (result.outcome == Outcome::kSuccess) ++successes;
  print(false);
}

void ProgressMeter::tick() { print(false); }

void ProgressMeter::finish() {
  print(true);
  if (options_.stream != nullptr && options_.tty) *options_.stream << "\n";
  if (options_.stream != nullptr) options_.stream->flush();
}

std::string ProgressMeter::line() const {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0.0 ? static_cast<double>(done_now_) / elapsed : 0.0;
  char text[160];
  std::snprintf(text, sizeof text, "eval %zu/%zu  %.1f ep/s", done_, total_, rate);
  std::string out = text;
  if (rate > 0.0 && done_ < total_) {
    std::snprintf(text, sizeof text, "  ETA %.0f s", static_cast<double>(total_ - done_) / rate);
    out += text;
  }
  for (const std::string& system : systems_) {
    auto it = success_.find(system);
    if (it == success_.end() || it->second.second == 0) {
      out += "  " + system + " –";
      continue;
    }
    std::snprintf(text, sizeof text, "  %s %.0f%%", system.c_str(),
                  100.0 * it->second.first / it->second.second);
    out += text;
  }
  return out;
}

void ProgressMeter::print(bool force) {
  if (options_.stream == nullptr) return;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_print_).count();
  const double period = options_.tty ? 0.1 : options_.plain_period_s;
  if (!force && since < period) return;
  last_print_ = now;
  if (options_.tty) {
    // \033[K clears what a longer previous line left behind.
    *options_.stream << "\r" << line() << "\033[K" << std::flush;
  } else {
    *options_.stream << line() << "\n" << std::flush;
  }
}

}  // namespace dmsnav::eval
