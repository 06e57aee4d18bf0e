// The report's rerun commands reproduce their episodes, `--runs N --resume` extends a campaign to
// a fresh N-run campaign, and seeds stay below 2^53 end to end. Real episodes of system `none`
// (open-loop driving), which take milliseconds.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "dmsnav/core/random.hpp"
#include "dmsnav/eval/campaign.hpp"
#include "dmsnav/eval/result_json.hpp"
#include "dmsnav/eval/results_file.hpp"
#include "dmsnav/eval/runner.hpp"
#include "dmsnav/eval/suite.hpp"
#include "support/fake_campaign.hpp"

namespace dmsnav::eval {
namespace {

const std::filesystem::path kSuiteData = std::filesystem::path(DMSNAV_TEST_DATA_DIR) / "suite";

void requireWorld() {
  if (!std::filesystem::exists(std::filesystem::path(DMSNAV_SOURCE_DIR) / "worlds" /
                               "dynamic_world.yaml")) {
    GTEST_SKIP() << "worlds/dynamic_world.yaml is not in this tree yet";
  }
}

PlanOptions noneOnly(std::optional<int> runs = {}) {
  PlanOptions options;
  options.known_systems = {"none"};
  options.runs = runs;
  return options;
}

CampaignOptions optionsFor(const std::filesystem::path& dir) {
  CampaignOptions options;
  options.out_dir = dir;
  options.jobs = 2;
  return options;
}

/// The words of a POSIX shell command made of plain and single-quoted words.
std::vector<std::string> shellWords(const std::string& command) {
  std::vector<std::string> words;
  std::string word;
  bool in_word = false;
  for (std::size_t i = 0; i < command.size(); ++i) {
    const char c = command[i];
    if (c == '\'') {
      const std::size_t close = command.find('\'', i + 1);
      EXPECT_NE(close, std::string::npos) << command;
      word += command.substr(i + 1, close - i - 1);
      i = close;
      in_word = true;
    } else if (c == '\\') {
      word += command[++i];
      in_word = true;
    } else if (c == ' ') {
      if (in_word) words.push_back(word);
      word.clear();
      in_word = false;
    } else {
      word += c;
      in_word = true;
    }
  }
  if (in_word) words.push_back(word);
  return words;
}

/// Runs a `dmsnav run FILE [--set P=V]... --system S --seed N` command through the loader and
/// the runner `dmsnav run` uses; the result line with its wall time zeroed.
std::string runCommand(const std::string& command) {
  const std::vector<std::string> words = shellWords(command);
  EXPECT_GE(words.size(), 7u) << command;
  EXPECT_EQ(words[0], "dmsnav");
  EXPECT_EQ(words[1], "run");
  std::vector<ScenarioOverride> overrides;
  std::string system;
  std::optional<uint64_t> seed;
  for (std::size_t i = 3; i + 1 < words.size(); i += 2) {
    if (words[i] == "--set") {
      overrides.push_back(parseScenarioOverride(words[i + 1]));
    } else if (words[i] == "--system") {
      system = words[i + 1];
    } else if (words[i] == "--seed") {
      seed = parseSeed(words[i + 1]);
    } else {
      ADD_FAILURE() << "unexpected " << words[i] << " in " << command;
    }
  }
  EXPECT_TRUE(seed.has_value()) << command;
  const Scenario scenario = loadScenarioFile(words[2], overrides);
  nlohmann::ordered_json json =
      toJson(runEpisode(scenario, system, seed.value_or(0), RunOptions{}).result);
  json["metrics"]["wall_time"] = 0.0;
  return nlohmann::json::parse(json.dump()).dump();
}

/// The command on report.md's row of the failed episode with `seed`.
std::string commandOfRow(const std::string& report, const std::string& scenario, uint64_t seed) {
  const std::string row_start = "| " + scenario + " | none | ";
  std::size_t at = 0;
  while ((at = report.find(row_start, at)) != std::string::npos) {
    const std::size_t end = report.find('\n', at);
    const std::string row = report.substr(at, end - at);
    at = end;
    if (row.find(" | " + std::to_string(seed) + " | ") == std::string::npos) continue;
    const std::size_t open = row.find("`dmsnav run ");
    if (open == std::string::npos) continue;
    return row.substr(open + 1, row.find('`', open + 1) - open - 1);
  }
  ADD_FAILURE() << "no row for " << scenario << " seed " << seed << " in\n" << report;
  return {};
}

// The report prints, per failed episode, a command that reproduces it exactly: the scenario
// file, the --set flags of its vary cell and the suite's derived episode seed. Run through the
// same loader, each gives the campaign's result line (apart from the wall time).
TEST(Rerun, TheReportsCommandReproducesEveryEpisodeOfAVarySuite) {
  requireWorld();
  const Suite suite = loadSuiteFile(kSuiteData / "rerun.yaml");
  const CampaignPlan plan = buildPlan(suite, noneOnly());
  ASSERT_EQ(plan.tasks.size(), 2u * 2u + 1u);
  const auto dir = testing::freshDir("rerun");
  runCampaign(plan, defaultEpisodeFunction(), optionsFor(dir));
  const std::string report = testing::readText(dir / "report.md");
  EXPECT_NE(report.find("--set 'pedestrians[*].speed=0.5' --set time_limit=6 --system none"),
            std::string::npos)
      << report;
  const ResultsFileContents results = readResultsFile(dir / "results.jsonl");
  ASSERT_EQ(results.results.size(), plan.tasks.size());
  std::size_t varied = 0;
  for (std::size_t i = 0; i < results.results.size(); ++i) {
    const EpisodeResult& result = results.results[i];
    // Open-loop driving at 0.25 m/s cannot reach a goal 8 m away, so every episode is listed.
    ASSERT_NE(result.outcome, Outcome::kSuccess);
    varied += result.scenario != "drive_test";
    nlohmann::json line = nlohmann::json::parse(results.lines[i]);
    line["metrics"]["wall_time"] = 0.0;
    const std::string command = commandOfRow(report, result.scenario, result.seed);
    EXPECT_EQ(runCommand(command), line.dump()) << command;
  }
  EXPECT_EQ(varied, 4u);
  // The per-cell command of run 0 is the first run's episode as well.
  const std::string cell = "| drive_test_1.0_6 | none | `";
  const std::size_t at = report.find(cell);
  ASSERT_NE(at, std::string::npos) << report;
  const std::string command =
      report.substr(at + cell.size(), report.find('`', at + cell.size()) - at - cell.size());
  EXPECT_NE(command.find("--seed " + std::to_string(episodeSeed(plan.base_seed, 0, 1, 0))),
            std::string::npos)
      << command;
}

// `--runs N --resume` on a finished campaign runs only the new runs, and the folder then equals
// a fresh campaign of N runs.
TEST(Rerun, ResumingWithMoreRunsEqualsAFreshCampaign) {
  requireWorld();
  const Suite suite = loadSuiteFile(kSuiteData / "rerun.yaml");
  const auto dir = testing::freshDir("rerun_extend");
  runCampaign(buildPlan(suite, noneOnly(1)), defaultEpisodeFunction(), optionsFor(dir));
  CampaignOptions resume = optionsFor(dir);
  resume.resume = true;
  const CampaignPlan three = buildPlan(suite, noneOnly(3));
  const CampaignRun run = runCampaign(three, defaultEpisodeFunction(), resume);
  EXPECT_EQ(run.resumed, 3u);
  EXPECT_EQ(run.ran, 6u);
  const auto fresh = testing::freshDir("rerun_fresh");
  runCampaign(three, defaultEpisodeFunction(), optionsFor(fresh));
  EXPECT_EQ(testing::normalisedResults(dir / "results.jsonl"),
            testing::normalisedResults(fresh / "results.jsonl"));
  EXPECT_EQ(testing::summaryWithoutWallTime(dir), testing::summaryWithoutWallTime(fresh));
  EXPECT_EQ(testing::readText(dir / "report.md"), testing::readText(fresh / "report.md"));
}

// Seeds go through JSON into JavaScript and jq 1.6 as doubles: the largest accepted base seed
// is written exactly, and every derived one is below 2^53.
TEST(Rerun, SeedsBelowTwoToThe53AreWrittenExactly) {
  requireWorld();
  const Suite suite = loadSuiteFile(kSuiteData / "rerun.yaml");
  ASSERT_EQ(suite.seed, 9007199254740991u);
  const CampaignPlan plan = buildPlan(suite, noneOnly(1));
  const auto dir = testing::freshDir("rerun_seed");
  runCampaign(plan, defaultEpisodeFunction(), optionsFor(dir));
  EXPECT_NE(testing::readText(dir / "campaign.json").find("\"seed\": 9007199254740991,"),
            std::string::npos);
  for (const EpisodeResult& result : readResultsFile(dir / "results.jsonl").results) {
    EXPECT_LE(result.seed, kMaxSeed);
  }
  // One episode of that seed: results.jsonl holds its digits exactly.
  const Scenario scenario = loadScenarioFile(kSuiteData / "drive.yaml");
  const EpisodeResult result = runEpisode(scenario, "none", kMaxSeed, RunOptions{}).result;
  {
    ResultsWriter writer(dir / "one.jsonl", 0);
    writer.append(toJson(result).dump());
  }
  EXPECT_NE(testing::readText(dir / "one.jsonl").find("\"seed\":9007199254740991,"),
            std::string::npos);
  EXPECT_EQ(readResultsFile(dir / "one.jsonl").results.at(0).seed, 9007199254740991u);
}

}  // namespace
}  // namespace dmsnav::eval
