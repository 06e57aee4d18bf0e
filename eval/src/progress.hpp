#pragma once
// The campaign's progress line: done/total, episodes per second, ETA and the running success rate
// per system. On a terminal one line is redrawn with \r; elsewhere a plain line every period.

#include <chrono>
#include <map>
#include <string>
#include <vector>

#include "dmsnav/eval/campaign.hpp"

namespace dmsnav::eval {

class ProgressMeter {
 public:
  ProgressMeter(const ProgressOptions& options, std::size_t total, std::size_t already_done,
                std::vector<std::string> systems);
  /// One more episode finished.
  void add(const EpisodeResult& result);
  /// Redraws (TTY, at most 10 times a second) or prints a plain line when the period passed.
  void tick();
  /// The final line.
  void finish();

 private:
  std::string line() const;
  void print(bool force);

  ProgressOptions options_;
  std::size_t total_{0};
  std::size_t done_{0};
  std::size_t done_now_{0};
  std::vector<std::string> systems_;
  std::map<std::string, std::pair<int, int>> success_;  // system -> (successes, episodes)
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
};

}  // namespace dmsnav::eval
