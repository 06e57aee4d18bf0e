#pragma once
/// `dmsnav merge DIR...`: shards (or interrupted pieces) of one campaign combined into one
/// results.jsonl, summary.json and report.md, identical to a single run's (wall time aside),
/// because both are computed from the plan and the canonically sorted results.

#include <filesystem>
#include <string>
#include <vector>

#include "dmsnav/eval/campaign_plan.hpp"
#include "dmsnav/eval/episode.hpp"

namespace dmsnav::eval {

struct MergedCampaign {
  CampaignPlan plan{};
  std::vector<EpisodeResult> results{};  ///< canonical order, each episode once
  std::size_t duplicates{0};             ///< episodes found in more than one folder
  double wall_time{0.0};                 ///< s, the sum over the folders
};

/// Reads every folder's campaign.json and results.jsonl. InputError when a folder is not a
/// campaign or holds a different campaign than the first.
MergedCampaign mergeCampaigns(const std::vector<std::filesystem::path>& dirs);

/// Writes campaign.json, results.jsonl (canonical order), summary.json, report.md and plots/.
void writeMergedCampaign(const MergedCampaign& merged, const std::filesystem::path& out_dir);

}  // namespace dmsnav::eval
