#pragma once
/// report.md and its SVG plots (SPEC 11): per scenario and system rates with 95% Wilson
/// intervals, time to goal, path length ratio and pedestrian distance; tables shaped like the
/// thesis' Tables 7 and 9 with std and dms side by side and the thesis' numbers (SPEC 12) beside
/// them. Nothing here reads a clock or a file: the report is a function of the summary and the
/// links (replays beside it) alone.

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "dmsnav/eval/summary.hpp"

namespace dmsnav::eval {

/// A plot to write beside the report, e.g. plots/dynamic_world_peds_speed.svg.
struct PlotFile {
  std::string name{};  ///< relative to the report's folder
  std::string title{};
  std::string svg{};
};

/// Success and collision rate (with interval bars) against the varied value, one SVG per suite
/// entry that varies exactly one field over numbers.
std::vector<PlotFile> renderPlots(const CampaignSummary& summary);

/// What report.md links beside the numbers: files that exist next to it.
struct ReportLinks {
  /// Replays written by `--replay`, by episode, relative to the report ("replays/x.html").
  std::map<EpisodeKey, std::string> replays{};
};

/// The Markdown report; `plots` are linked and embedded as images, each failed episode (at most
/// kListedFailuresPerCell per cell, all that have a replay) and each replayed one is listed with
/// the command that reruns it and a link to its replay.
std::string renderReport(const CampaignSummary& summary, const std::vector<PlotFile>& plots,
                         const ReportLinks& links = {});
inline constexpr std::size_t kListedFailuresPerCell = 20;

/// The command that reruns one episode of `cell` exactly: `dmsnav run FILE [--set 'PATH=VALUE']...
/// --system SYSTEM --seed SEED`, the --set flags being the cell's vary values (shell-quoted).
std::string rerunCommand(const CampaignCell& cell, uint64_t seed);

/// "64% [45–80]": a rate and its interval in whole percent.
std::string formatRate(int count, int trials);

/// Thesis reference numbers (SPEC 12), success % std and dms, for a Table 7 test name.
struct Table7Reference {
  const char* test;
  int runs;
  int std_success;
  int dms_success;
};
std::vector<Table7Reference> table7Reference();

struct Table9Reference {
  const char* speed;  ///< the label in the cell name dynamic_world_peds_<speed>
  int success[2];     ///< std, dms
  int wait[2];
  int collision[2];
};
std::vector<Table9Reference> table9Reference();

}  // namespace dmsnav::eval
