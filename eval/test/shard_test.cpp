#include "dmsnav/eval/shard.hpp"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "dmsnav/core/error.hpp"
#include "support/fake_campaign.hpp"

namespace dmsnav::eval {
namespace {

EnvLookup fakeEnv(std::map<std::string, std::string> values) {
  return [values](const std::string& name) -> std::optional<std::string> {
    auto it = values.find(name);
    if (it == values.end()) return std::nullopt;
    return it->second;
  };
}

TEST(Shard, ParsesIndexOverCount) {
  EXPECT_EQ(parseShard("0/1", fakeEnv({})), (Shard{0, 1}));
  EXPECT_EQ(parseShard("3/4", fakeEnv({})), (Shard{3, 4}));
}

TEST(Shard, RejectsMalformedOrOutOfRange) {
  for (const char* bad : {"4/4", "1/0", "a/2", "1", "-1/3", "1/2/3", "", "/3"}) {
    EXPECT_THROW(parseShard(bad, fakeEnv({})), InputError) << bad;
  }
}

TEST(Shard, AutoReadsASlurmArray) {
  EXPECT_EQ(
      parseShard("auto", fakeEnv({{"SLURM_ARRAY_TASK_ID", "7"}, {"SLURM_ARRAY_TASK_COUNT", "10"}})),
      (Shard{7, 10}));
  // --array=1-10: ids 1..10, relative to MIN.
  EXPECT_EQ(parseShard("auto", fakeEnv({{"SLURM_ARRAY_TASK_ID", "10"},
                                        {"SLURM_ARRAY_TASK_MIN", "1"},
                                        {"SLURM_ARRAY_TASK_MAX", "10"}})),
            (Shard{9, 10}));
  EXPECT_THROW(parseShard("auto", fakeEnv({{"SLURM_ARRAY_TASK_ID", "3"}})), InputError);
}

TEST(Shard, AutoReadsAKubernetesIndexedJob) {
  EXPECT_EQ(
      parseShard("auto", fakeEnv({{"JOB_COMPLETION_INDEX", "2"}, {kShardCountVariable, "5"}})),
      (Shard{2, 5}));
  EXPECT_THROW(parseShard("auto", fakeEnv({{"JOB_COMPLETION_INDEX", "2"}})), InputError);
  EXPECT_THROW(
      parseShard("auto", fakeEnv({{"JOB_COMPLETION_INDEX", "5"}, {kShardCountVariable, "5"}})),
      InputError);
}

TEST(Shard, AutoWithoutAnArrayIsBadInput) {
  EXPECT_THROW(parseShard("auto", fakeEnv({})), InputError);
}

TEST(Shard, ShardsPartitionTheTasksDeterministically) {
  const CampaignPlan plan =
      testing::makePlan("p", {{"a", "std", 7}, {"a", "dms", 7}, {"b", "std", 4}, {"b", "dms", 4}});
  std::multiset<std::size_t> seen;
  for (std::size_t i = 0; i < 3; ++i) {
    const auto tasks = shardTasks(plan, Shard{i, 3});
    EXPECT_EQ(tasks, shardTasks(plan, Shard{i, 3}));
    for (const EpisodeTask* task : tasks) seen.insert(task->index);
  }
  EXPECT_EQ(seen.size(), plan.tasks.size());
  EXPECT_EQ(std::set<std::size_t>(seen.begin(), seen.end()).size(), plan.tasks.size());
}

}  // namespace
}  // namespace dmsnav::eval
