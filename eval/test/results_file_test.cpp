#include "dmsnav/eval/results_file.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "dmsnav/eval/result_json.hpp"
#include "support/fake_campaign.hpp"

namespace dmsnav::eval {
namespace {

// Expectations and event fields in the order an episode writes them, which is not alphabetical.
EpisodeResult unsortedEpisode() {
  EpisodeResult r;
  r.scenario = "dynamic_world_peds_0.5";
  r.system = "dms";
  r.seed = 3167992149630043406ULL;
  r.outcome = Outcome::kCollision;
  r.expectations = {{"reach_goal", false}, {"no_collision", false}};
  r.metrics.path_length = 4.265942;
  r.metrics.sim_time = 17.06;
  r.metrics.wall_time = 0.5;
  r.events.push_back(Event{Time::fromSeconds(17.06),
                           "contact",
                           {{"phase", std::string("start")},
                            {"with", std::string("pedestrian")},
                            {"mover", std::string("pedestrian")}}});
  return r;
}

// `dmsnav merge` writes back the episodes it read: a line read and written again
// must be the line that was read (docs/campaigns.md: a merge equals a single run apart from
// wall_time), not the same object with its keys sorted.
TEST(ResultsFile, ALineReadBackIsWrittenAgainByteForByte) {
  const std::string line = toJson(unsortedEpisode()).dump();
  ASSERT_LT(line.find("\"reach_goal\""), line.find("\"no_collision\""));
  const std::filesystem::path file = testing::freshDir("results_file") / "results.jsonl";
  std::ofstream(file) << line << "\n";
  const ResultsFileContents contents = readResultsFile(file);
  ASSERT_EQ(contents.results.size(), 1u);
  EXPECT_EQ(toJson(contents.results[0]).dump(), line);
  EXPECT_EQ(contents.lines.at(0), line);
}

}  // namespace
}  // namespace dmsnav::eval
