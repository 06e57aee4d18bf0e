#include "dmsnav/eval/merge.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "dmsnav/core/error.hpp"
#include "dmsnav/eval/campaign.hpp"
#include "dmsnav/eval/eval_command.hpp"
#include "support/fake_campaign.hpp"

namespace dmsnav::eval {
namespace {

using testing::fakeEpisode;
using testing::freshDir;

CampaignPlan sweepPlan() {
  return testing::makePlan("sweep", {{"peds_0.5", "std", 9, "0.5"},
                                     {"peds_0.5", "dms", 9, "0.5"},
                                     {"peds_1.0", "std", 8, "1.0"},
                                     {"peds_1.0", "dms", 8, "1.0"}});
}

CampaignRun runShard(const CampaignPlan& plan, const std::filesystem::path& dir, Shard shard) {
  CampaignOptions options;
  options.out_dir = dir;
  options.jobs = 2;
  options.shard = shard;
  return runCampaign(plan, fakeEpisode(), options);
}

TEST(Merge, ShardsMergedEqualASingleRun) {
  const CampaignPlan plan = sweepPlan();
  const auto single = freshDir("single");
  runShard(plan, single, Shard{});
  std::vector<std::filesystem::path> shards;
  for (std::size_t i = 0; i < 3; ++i) {
    shards.push_back(freshDir("shard" + std::to_string(i)));
    const CampaignRun run = runShard(plan, shards.back(), Shard{i, 3});
    EXPECT_LT(run.results.size(), plan.tasks.size());
  }
  const auto merged = freshDir("merged");
  std::ostringstream out, err;
  std::vector<std::string> args;
  for (const auto& dir : shards) args.push_back(dir.string());
  args.insert(args.end(), {"--out", merged.string()});
  ASSERT_EQ(runMergeCommand(args, out, err), 0) << err.str();
  EXPECT_EQ(testing::readText(merged / "report.md"), testing::readText(single / "report.md"));
  EXPECT_EQ(testing::summaryWithoutWallTime(merged), testing::summaryWithoutWallTime(single));
  EXPECT_EQ(testing::normalisedResults(merged / "results.jsonl"),
            testing::normalisedResults(single / "results.jsonl"));
  EXPECT_EQ(testing::readText(merged / "plots/peds_pedestrians_speed.svg"),
            testing::readText(single / "plots/peds_pedestrians_speed.svg"));
}

TEST(Merge, AShardAloneSaysItIsAShard) {
  const auto dir = freshDir("one_shard");
  runShard(sweepPlan(), dir, Shard{1, 2});
  EXPECT_NE(testing::readText(dir / "report.md").find("Shard 1/2 only"), std::string::npos);
}

TEST(Merge, OverlappingFoldersCountEachEpisodeOnce) {
  const CampaignPlan plan = sweepPlan();
  const auto a = freshDir("overlap_a");
  const auto b = freshDir("overlap_b");
  runShard(plan, a, Shard{});
  runShard(plan, b, Shard{0, 2});
  const MergedCampaign merged = mergeCampaigns({a, b});
  EXPECT_EQ(merged.results.size(), plan.tasks.size());
  EXPECT_EQ(merged.duplicates, shardTasks(plan, Shard{0, 2}).size());
}

TEST(Merge, DifferentCampaignsAreBadInput) {
  const auto a = freshDir("diff_a");
  const auto b = freshDir("diff_b");
  runShard(sweepPlan(), a, Shard{});
  runShard(testing::makePlan("other", {{"x", "std", 2}}), b, Shard{});
  EXPECT_THROW(mergeCampaigns({a, b}), InputError);
  std::ostringstream out, err;
  EXPECT_EQ(runMergeCommand({a.string(), b.string(), "--out", freshDir("m").string()}, out, err),
            2);
  EXPECT_NE(err.str().find("campaign.json"), std::string::npos) << err.str();
}

TEST(Merge, AFolderWithoutACampaignIsBadInput) {
  std::ostringstream out, err;
  EXPECT_EQ(runMergeCommand({freshDir("empty").string()}, out, err), 2);
  EXPECT_EQ(runMergeCommand({}, out, err), 2);
}

}  // namespace
}  // namespace dmsnav::eval
