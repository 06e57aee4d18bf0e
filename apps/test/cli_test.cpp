#include "cli.hpp"

#if __has_include("dmsnav/eval/replay_html.hpp")
#define DMSNAV_HAVE_REPLAY_HTML 1
#endif
#if __has_include("dmsnav/bt/cli.hpp")
#define DMSNAV_HAVE_BT_CLI 1
#endif

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <sstream>
#include <string>

namespace dmsnav::app {
namespace {

namespace fs = std::filesystem;
const fs::path kSource = DMSNAV_SOURCE_DIR;
const fs::path kData = DMSNAV_TEST_DATA_DIR;
const fs::path kAppData = fs::path(DMSNAV_SOURCE_DIR) / "apps/test/data";

struct Outcome {
  int code{0};
  std::string out{};
  std::string err{};
};

Outcome cli(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  const int code = runCli(args, out, err);
  return {code, out.str(), err.str()};
}

std::string blankWallTime(const std::string& json) {
  return std::regex_replace(json, std::regex("\"wall_time\":[0-9.eE+-]+"), "\"wall_time\":0");
}

TEST(Cli, HelpListsTheCommands) {
  const Outcome r = cli({"--help"});
  EXPECT_EQ(r.code, kExitOk);
  for (const char* word : {"run", "eval", "merge", "validate", "bt"}) {
    EXPECT_NE(r.out.find(word), std::string::npos) << word;
  }
}

TEST(Cli, NoArgumentsOrUnknownCommandIsBadInput) {
  EXPECT_EQ(cli({}).code, kExitBadInput);
  const Outcome r = cli({"fly"});
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_NE(r.err.find("unknown command 'fly'"), std::string::npos);
}

TEST(Cli, RunJsonIsTheEpisodeShapeAndIdenticalAcrossRuns) {
  const std::string scenario = (kSource / "scenarios/dynamic_world/peds_1.0.yaml").string();
  const Outcome a = cli({"run", scenario, "--system", "none", "--seed", "7", "--json"});
  const Outcome b = cli({"run", scenario, "--system", "none", "--seed", "7", "--json"});
  ASSERT_EQ(a.code, kExitOk) << a.err;
  ASSERT_EQ(b.code, kExitOk) << b.err;
  EXPECT_EQ(blankWallTime(a.out), blankWallTime(b.out));
  EXPECT_EQ(a.out.rfind("{\"scenario\":\"dynamic_world_peds_1.0\",\"system\":\"none\",\"seed\":7,"
                        "\"outcome\":",
                        0),
            0U)
      << a.out;
  for (const char* key : {"\"expectations\":{\"reach_goal\":", "\"metrics\":{\"time_to_goal\":",
                          "\"recoveries\":{\"spin\":0,\"backup\":0,\"wait\":0,\"clear_costmap\":0}",
                          "\"events\":["}) {
    EXPECT_NE(a.out.find(key), std::string::npos) << key << " in " << a.out;
  }
  EXPECT_EQ(a.out.back(), '\n');
}

TEST(Cli, RunWithoutJsonPrintsASummaryAndWritesOut) {
  const fs::path dir = fs::temp_directory_path() / "dmsnav_cli_test_out";
  fs::remove_all(dir);
  const Outcome r = cli(
      {"run", (kData / "room_scenario.yaml").string(), "--system", "none", "--out", dir.string()});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  EXPECT_NE(r.out.find("room_basic (none, seed 1): "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("expectations:"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "result.json"));
  fs::remove_all(dir);
}

TEST(Cli, RunTakesAnySixtyFourBitSeed) {
  // Campaign seeds (deriveSeed) span all of uint64; results.jsonl's seed must replay.
  const std::string scenario = (kData / "room_scenario.yaml").string();
  const Outcome r =
      cli({"run", scenario, "--system", "none", "--seed", "18446744073709551615", "--json"});
  EXPECT_EQ(r.code, kExitOk) << r.err;
  EXPECT_NE(r.out.find("\"seed\":18446744073709551615"), std::string::npos) << r.out;
}

TEST(Cli, RunBadInputExitsTwoWithTheField) {
  const std::string scenario = (kData / "room_scenario.yaml").string();
  Outcome r = cli({"run", (kData / "missing.yaml").string()});
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_EQ(r.err.rfind("error: ", 0), 0U) << r.err;
  r = cli({"run", scenario, "--seed", "seven"});
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_NE(r.err.find("--seed"), std::string::npos) << r.err;
  r = cli({"run", scenario, "--seed", "18446744073709551616"});  // 2^64
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_NE(r.err.find("--seed"), std::string::npos) << r.err;
  r = cli({"run", scenario, "--system", "warp"});
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_NE(r.err.find("system"), std::string::npos) << r.err;
  r = cli({"run", scenario, "--fast"});
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_NE(r.err.find("unknown option '--fast'"), std::string::npos) << r.err;
  r = cli({"run", (kData / "bad_syntax.yaml").string()});
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_NE(r.err.find("bad_syntax.yaml:"), std::string::npos) << r.err;
}

TEST(Cli, ValidateTellsKindsApart) {
  const Outcome r =
      cli({"validate", (kData / "room.yaml").string(), (kData / "room_scenario.yaml").string(),
           (kSource / "scenarios/house/gl_pl_1.yaml").string()});
  EXPECT_EQ(r.code, kExitOk) << r.err;
  EXPECT_NE(r.out.find("room.yaml: ok (map, 40 x 30 cells)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("room_scenario.yaml: ok (scenario, 'room_basic')"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("gl_pl_1.yaml: ok (scenario"), std::string::npos) << r.out;
}

TEST(Cli, ValidateAcceptsEveryShippedSuite) {
  // Suites spell vary keys as SPEC 4 does ({pedestrians[*].speed: ...}), which plain YAML would
  // read as an alias.
  std::vector<std::string> args{"validate"};
  for (const auto& entry : fs::directory_iterator(kSource / "suites")) {
    if (entry.path().extension() == ".yaml") args.push_back(entry.path().string());
  }
  ASSERT_GT(args.size(), 4u);
  const Outcome r = cli(args);
  EXPECT_EQ(r.code, kExitOk) << r.err;
  EXPECT_NE(r.out.find("table9.yaml: ok (suite, 'table9')"), std::string::npos) << r.out;
}

TEST(Cli, ValidateReportsEveryBadFileAndExitsTwo) {
  const Outcome r = cli({"validate", (kData / "bad_syntax.yaml").string(),
                         (kData / "trajectory_ok.txt").string(), (kData / "room.yaml").string()});
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_NE(r.err.find("bad_syntax.yaml"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("trajectory_ok.txt"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("room.yaml: ok"), std::string::npos) << "the good file is still checked";
}

TEST(Cli, ValidateChecksTreesWithTheirLine) {
  Outcome r = cli({"validate", (kAppData / "tiny_tree.xml").string()});
  EXPECT_EQ(r.code, kExitOk) << r.err;
  EXPECT_NE(r.out.find("tiny_tree.xml: ok (behavior tree)"), std::string::npos) << r.out;
  r = cli({"validate", (kAppData / "bad_tree.xml").string()});
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_NE(r.err.find("bad_tree.xml:5"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("TeleportToGoal"), std::string::npos) << r.err;
}

#ifdef DMSNAV_HAVE_BT_CLI
TEST(Cli, BtIsForwardedToTheTreeLayer) {
  Outcome r = cli({"bt", "validate", (kAppData / "tiny_tree.xml").string()});
  EXPECT_EQ(r.code, kExitOk) << r.err;
  r = cli({"bt", "validate", (kAppData / "bad_tree.xml").string()});
  EXPECT_EQ(r.code, kExitBadInput) << r.out;
  r = cli({"bt", "models"});
  EXPECT_EQ(r.code, kExitOk) << r.err;
  EXPECT_NE(r.out.find("ComputePathToPose"), std::string::npos) << "Nav2's nodes are registered";
}
#endif

#ifdef DMSNAV_HAVE_REPLAY_HTML
TEST(Cli, RunReplayWritesASelfContainedHtmlFile) {
  const fs::path file = fs::temp_directory_path() / "dmsnav_cli_test_replay.html";
  fs::remove(file);
  const Outcome r = cli({"run", (kData / "room_scenario.yaml").string(), "--system", "none",
                         "--replay", file.string()});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  ASSERT_TRUE(fs::exists(file));
  EXPECT_GT(fs::file_size(file), 1000U);
  fs::remove(file);
}
#endif

}  // namespace
}  // namespace dmsnav::app
