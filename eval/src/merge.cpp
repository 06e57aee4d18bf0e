#include "dmsnav/eval/merge.hpp"

#include <fstream>
#include <set>

#include "dmsnav/core/error.hpp"
#include "dmsnav/eval/campaign.hpp"
#include "dmsnav/eval/result_json.hpp"
#include "dmsnav/eval/results_file.hpp"
#include "dmsnav/eval/summary.hpp"

namespace dmsnav::eval {
namespace {

double wallTimeOf(const std::filesystem::path& dir) {
  std::ifstream in(dir / "campaign.json");
  try {
    return nlohmann::json::parse(in).value("wall_time", 0.0);
  } catch (const nlohmann::json::exception&) {
    return 0.0;
  }
}

}  // namespace

MergedCampaign mergeCampaigns(const std::vector<std::filesystem::path>& dirs) {
  if (dirs.empty()) throw InputError("merge", 0, "", "one or more campaign folders", "none");
  MergedCampaign merged;
  std::vector<EpisodeResult> all;
  std::set<EpisodeKey> seen;
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    CampaignPlan plan = readCampaignPlan(dirs[i]);
    if (i == 0) {
      merged.plan = std::move(plan);
    } else if (planIdentity(plan, true) != planIdentity(merged.plan, true)) {
      throw InputError(
          (dirs[i] / "campaign.json").string(), 0, "cells",
          "the same campaign as " + (dirs[0] / "campaign.json").string(),
          "suite " + plan.suite + " with " + std::to_string(plan.tasks.size()) + " episodes");
    }
    for (EpisodeResult& result : readResultsFile(dirs[i] / "results.jsonl").results) {
      if (!seen.insert({result.scenario, result.system, result.seed}).second) {
        ++merged.duplicates;
        continue;
      }
      all.push_back(std::move(result));
    }
    merged.wall_time += wallTimeOf(dirs[i]);
  }
  merged.results = canonicalResults(merged.plan, std::move(all));
  return merged;
}

void writeMergedCampaign(const MergedCampaign& merged, const std::filesystem::path& out_dir) {
  std::filesystem::create_directories(out_dir);
  {
    ResultsWriter writer(out_dir / "results.jsonl", 0);
    for (const EpisodeResult& result : merged.results) writer.append(toJson(result).dump());
  }
  nlohmann::ordered_json json = planToJson(merged.plan);
  json["shard"] = "0/1";
  json["wall_time"] = merged.wall_time;
  std::ofstream(out_dir / "campaign.json", std::ios::trunc) << json.dump(1) << "\n";
  writeCampaignReport(out_dir, merged.plan, merged.results, merged.wall_time);
}

}  // namespace dmsnav::eval
