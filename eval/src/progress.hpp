#pragma once
// The campaign's progress line: done/total, episodes per second, ETA and the running success rate
// per system. On a terminal one line is redrawn with \r; elsewhere a plain line every period.
// After --resume the counts and rates cover the whole campaign (the kept episodes too); only the
// episodes per second and the ETA are of this invocation's episodes.

#include <chrono>
#include <map>
#include <string>
#include <vector>

#include "dmsnav/eval/campaign.hpp"

namespace dmsnav::eval {

/// What the progress line shows.
struct ProgressCounts {
  std::size_t total{0};     ///< episodes the campaign (this shard) owes
  std::size_t done{0};      ///< of those, finished: kept from before and run now
  std::size_t done_now{0};  ///< run by this invocation (the rate's numerator)
  std::vector<std::string> systems{};
  std::map<std::string, std::pair<int, int>> success{};  ///< system -> (successes, episodes)

  /// Counts one finished episode; `now` false for one kept from before.
  void add(const EpisodeResult& result, bool now);
};

/// `eval 123/320  41.2 ep/s  ETA 5 s  std 62%  dms 70%` after `elapsed_s` seconds of this
/// invocation.
std::string progressText(const ProgressCounts& counts, double elapsed_s);

class ProgressMeter {
 public:
  /// `kept`: the episodes of this campaign (shard) found in results.jsonl, counted as done.
  ProgressMeter(const ProgressOptions& options, std::size_t total,
                const std::vector<EpisodeResult>& kept, std::vector<std::string> systems);
  /// One more episode finished.
  void add(const EpisodeResult& result);
  /// Redraws (TTY, at most 10 times a second) or prints a plain line when the period passed.
  void tick();
  /// The final line.
  void finish();

 private:
  void print(bool force);

  ProgressOptions options_;
  ProgressCounts counts_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
};

}  // namespace dmsnav::eval
