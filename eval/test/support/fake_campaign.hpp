#pragma once
// Test doubles for campaigns: plans built without scenario files and an episode function whose
// outcome is a pure function of the seed, that can throw, abort or dawdle on chosen seeds.

#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "dmsnav/eval/campaign.hpp"

namespace dmsnav::eval::testing {

struct FakeCell {
  std::string scenario;
  std::string system;
  int runs;
  std::string vary_label{};  ///< non-empty: the cell varies `pedestrians[*].speed`
};

/// A plan over `cells` (consecutive cells with the same scenario form one variant).
CampaignPlan makePlan(const std::string& suite, const std::vector<FakeCell>& cells,
                      uint64_t seed = 1);

struct FakeEpisodeOptions {
  std::set<uint64_t> abort_seeds{};
  std::set<uint64_t> throw_seeds{};
  unsigned sleep_us{0};  ///< per episode, so a test can kill a campaign midway
};

/// Outcome and metrics drawn from the seed (and the system), identical in every process.
EpisodeFunction fakeEpisode(const FakeEpisodeOptions& options = {});

/// A fresh empty folder under the test temp dir.
std::filesystem::path freshDir(const std::string& name);

std::string readText(const std::filesystem::path& file);
/// results.jsonl lines with wall_time zeroed, sorted.
std::vector<std::string> normalisedResults(const std::filesystem::path& file);
/// summary.json with wall_time removed.
std::string summaryWithoutWallTime(const std::filesystem::path& dir);

}  // namespace dmsnav::eval::testing
