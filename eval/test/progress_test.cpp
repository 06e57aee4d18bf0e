#include "progress.hpp"

#include <gtest/gtest.h>

namespace dmsnav::eval {
namespace {

EpisodeResult episode(const std::string& system, Outcome outcome) {
  EpisodeResult result;
  result.system = system;
  result.outcome = outcome;
  return result;
}

TEST(Progress, ShowsDoneOfTotalRateEtaAndSuccessPerSystem) {
  ProgressCounts counts;
  counts.total = 10;
  counts.systems = {"std", "dms"};
  counts.add(episode("std", Outcome::kSuccess), true);
  counts.add(episode("std", Outcome::kCollision), true);
  EXPECT_EQ(progressText(counts, 1.0), "eval 2/10  2.0 ep/s  ETA 4 s  std 50%  dms –");
}

// After --resume the kept episodes count as done and in the rates; the episodes per second and
// the ETA are of the episodes this invocation ran.
TEST(Progress, KeptEpisodesCountInDoneAndRatesButNotInTheSpeed) {
  ProgressCounts counts;
  counts.total = 8;
  counts.systems = {"std", "dms"};
  for (int i = 0; i < 3; ++i) counts.add(episode("std", Outcome::kSuccess), false);
  counts.add(episode("dms", Outcome::kTimeout), false);
  counts.add(episode("dms", Outcome::kSuccess), true);
  counts.add(episode("std", Outcome::kCollision), true);
  EXPECT_EQ(counts.done, 6u);
  EXPECT_EQ(counts.done_now, 2u);
  EXPECT_EQ(progressText(counts, 2.0), "eval 6/8  1.0 ep/s  ETA 2 s  std 75%  dms 50%");
  EXPECT_EQ(progressText(counts, 0.0), "eval 6/8  0.0 ep/s  std 75%  dms 50%");
}

}  // namespace
}  // namespace dmsnav::eval
