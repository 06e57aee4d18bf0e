#pragma once
/// Campaigns (SPEC 11 `eval`): every episode of a plan run in forked worker processes, results
/// appended to DIR/results.jsonl as they finish, then summary.json, report.md and plots written
/// from the results in canonical order. A crash or exception in an episode is recorded as outcome
/// `error` with its scenario, system, seed and message; the campaign goes on.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "dmsnav/eval/campaign_plan.hpp"
#include "dmsnav/eval/runner.hpp"
#include "dmsnav/eval/shard.hpp"

namespace dmsnav::eval {

/// Runs one episode (in a worker process). The default calls runEpisode; tests inject fakes.
using EpisodeFunction = std::function<EpisodeRun(const EpisodeTask&, const RunOptions&)>;
EpisodeFunction defaultEpisodeFunction();

struct ProgressOptions {
  std::ostream* stream{nullptr};  ///< null: silent
  bool tty{false};                ///< redraw one line with \r; otherwise plain periodic lines
  double plain_period_s{10.0};    ///< wall seconds between plain lines
};

struct CampaignOptions {
  int jobs{0};  ///< worker processes; 0 = all online cores
  std::filesystem::path out_dir{};
  Shard shard{};
  bool resume{false};  ///< keep results.jsonl and run only the episodes it lacks
  ProgressOptions progress{};
  /// Wall-clock limit per episode process (a hung episode becomes `error`); 0 = none.
  unsigned episode_wall_limit_s{900};
};

struct CampaignRun {
  std::vector<EpisodeResult> results{};  ///< this shard's results, canonical order
  std::size_t ran{0};                    ///< episodes run now
  std::size_t resumed{0};                ///< episodes found in results.jsonl and kept
  double wall_time{0.0};                 ///< s, this invocation
};

/// Runs (the shard of) a campaign into options.out_dir: campaign.json, results.jsonl,
/// summary.json, report.md, plots/. With resume, results.jsonl's episodes are kept (a partial
/// last line from a kill is cut off) and campaign.json must describe the same plan (InputError
/// otherwise).
CampaignRun runCampaign(const CampaignPlan& plan, const EpisodeFunction& episode,
                        const CampaignOptions& options);

/// Writes summary.json, report.md and plots/ for `results` (any order) into `dir`.
/// For one shard of several, the report says so and counts only that shard's episodes as owed.
void writeCampaignReport(const std::filesystem::path& dir, const CampaignPlan& plan,
                         std::vector<EpisodeResult> results, double wall_time,
                         const Shard& shard = {});

/// writeCampaignReport again for a folder runCampaign wrote, with its shard and wall time from
/// campaign.json: after writeReplays, so report.md links the replays. Nothing when `dir` has no
/// campaign.json.
void rewriteCampaignReport(const std::filesystem::path& dir, const CampaignPlan& plan,
                           std::vector<EpisodeResult> results);

/// The replay of an episode in DIR/replays: `<scenario>_<system>_<seed>.html`, characters other
/// than letters, digits, '.', '-' and '_' replaced by '_'.
std::string replayFileName(const std::string& scenario, const std::string& system, uint64_t seed);

/// Which episodes `--replay` rewrites: `failures` (outcome not success), `all`, or a count N
/// (failures first, then the rest, canonical order).
struct ReplaySelection {
  enum class Kind { kNone, kFailures, kAll, kCount };
  Kind kind{Kind::kNone};
  std::size_t count{0};
};
ReplaySelection parseReplaySelection(const std::string& text);

/// Reruns the selected episodes with record_replay in worker processes and writes
/// DIR/replays/<scenario>_<system>_<seed>.html, then rewrites DIR/report.md (and summary.json,
/// plots) so it links them (rewriteCampaignReport). Returns the files written; episodes whose
/// rerun failed are reported on `log`.
std::vector<std::filesystem::path> writeReplays(const CampaignPlan& plan,
                                                const std::vector<EpisodeResult>& results,
                                                const ReplaySelection& selection,
                                                const EpisodeFunction& episode,
                                                const std::filesystem::path& dir, int jobs,
                                                std::ostream& log);

/// Reads DIR/campaign.json.
CampaignPlan readCampaignPlan(const std::filesystem::path& dir);

}  // namespace dmsnav::eval
