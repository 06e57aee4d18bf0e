#include "dmsnav/eval/suite.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "dmsnav/core/error.hpp"
#include "dmsnav/eval/campaign_plan.hpp"

namespace dmsnav::eval {
namespace {

const std::filesystem::path kData = std::filesystem::path(DMSNAV_TEST_DATA_DIR) / "suite";

void requireWorld() {
  if (!std::filesystem::exists(std::filesystem::path(DMSNAV_SOURCE_DIR) / "worlds" /
                               "dynamic_world.yaml")) {
    GTEST_SKIP() << "worlds/dynamic_world.yaml is not in this tree yet";
  }
}

Suite suiteFrom(const std::string& text) {
  return loadSuiteYaml(loadYamlString(quoteFlowVaryKeys(text), (kData / "inline.yaml").string()),
                       kData / "inline.yaml");
}

InputError errorOf(const std::string& text) {
  try {
    suiteFrom(text);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected InputError for:\n" << text;
  return InputError("", 0, "", "");
}

PlanOptions planOptions() {
  PlanOptions options;
  options.known_systems = {"none", "std"};
  return options;
}

TEST(Suite, VaryMakesOneVariantPerValueNamedAfterIt) {
  requireWorld();
  const Suite suite = loadSuiteFile(kData / "sweep.yaml");
  EXPECT_EQ(suite.name, "sweep_test");
  EXPECT_EQ(suite.seed, 5u);
  ASSERT_EQ(suite.entries.size(), 2u);
  const SuiteEntry& entry = suite.entries[0];
  ASSERT_EQ(entry.variants.size(), 3u);
  EXPECT_EQ(entry.variants[0].name, "peds_test_0.5");
  EXPECT_EQ(entry.variants[1].name, "peds_test_0.75");
  EXPECT_EQ(entry.variants[2].name, "peds_test_1.0");
  EXPECT_EQ(entry.variants[1].scenario.name, "peds_test_0.75");
  for (const auto& pedestrian : entry.variants[1].scenario.world.pedestrians) {
    EXPECT_DOUBLE_EQ(pedestrian.speed, 0.75);
  }
  EXPECT_EQ(suite.entries[1].runs, 2);
  EXPECT_DOUBLE_EQ(suite.entries[1].variants[0].scenario.time_limit, 20.0);
}

TEST(Suite, PlanSkipsAPlannedSystemThisBuildLacksAndSharesSeedsAcrossSystems) {
  requireWorld();
  const Suite suite = loadSuiteFile(kData / "sweep.yaml");
  PlanOptions options = planOptions();
  options.known_systems = {"none", "std", "ours"};
  CampaignPlan plan = buildPlan(suite, options);
  EXPECT_EQ(plan.systems, std::vector<std::string>{"std"});
  ASSERT_EQ(plan.skipped.size(), 1u);
  EXPECT_EQ(plan.skipped[0].name, "dms");
  EXPECT_EQ(plan.tasks.size(), 3u * 3u + 2u);
  EXPECT_EQ(plan.tasks[0].scenario_data, &suite.entries[0].variants[0].scenario);

  options.systems = std::vector<std::string>{"std", "ours"};
  plan = buildPlan(suite, options);
  ASSERT_EQ(plan.tasks.size(), 2u * (3u * 3u + 2u));
  EXPECT_EQ(plan.tasks[0].seed, plan.tasks[1].seed);
  EXPECT_NE(plan.tasks[0].system, plan.tasks[1].system);
  EXPECT_NE(plan.tasks[0].seed, plan.tasks[2].seed);
}

TEST(Suite, RunsAndSeedOverridesApply) {
  requireWorld();
  const Suite suite = loadSuiteFile(kData / "sweep.yaml");
  PlanOptions options = planOptions();
  options.runs = 4;
  options.seed = 99;
  const CampaignPlan plan = buildPlan(suite, options);
  EXPECT_EQ(plan.tasks.size(), 4u * 4u);
  EXPECT_EQ(plan.tasks[0].seed, episodeSeed(99, 0, 0, 0));
  // More runs extend a campaign: the first runs keep their seeds.
  const CampaignPlan base = buildPlan(suite, planOptions());
  EXPECT_EQ(buildPlan(suite,
                      [] {
                        PlanOptions o;
                        o.known_systems = {"std"};
                        o.runs = 10;
                        return o;
                      }())
                .tasks[2]
                .seed,
            base.tasks[2].seed);
}

TEST(Suite, AnExplicitlyRequestedUnknownSystemIsBadInput) {
  requireWorld();
  const Suite suite = loadSuiteFile(kData / "sweep.yaml");
  PlanOptions options = planOptions();
  options.systems = std::vector<std::string>{"dms"};
  EXPECT_THROW(buildPlan(suite, options), InputError);
}

TEST(Suite, AnUnplannedSystemInASuiteIsBadInput) {
  requireWorld();
  const Suite suite = suiteFrom("systems: [std, typo]\nruns: 1\nscenarios: [{file: peds.yaml}]\n");
  try {
    buildPlan(suite, planOptions());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "systems");
    EXPECT_EQ(e.line(), 1);
  }
}

TEST(Suite, UnknownKeysAreBadInputWithTheirLine) {
  const InputError top = errorOf("name: x\nrunz: 3\nscenarios: [{file: peds.yaml}]\n");
  EXPECT_EQ(top.line(), 2);
  const InputError entry = errorOf("runs: 1\nscenarios:\n  - {file: peds.yaml, speed: 2}\n");
  EXPECT_EQ(entry.line(), 3);
}

TEST(Suite, MissingPiecesAreBadInput) {
  errorOf("name: x\nruns: 1\n");                            // no scenarios
  errorOf("name: x\nruns: 1\nscenarios: []\n");             // empty
  errorOf("name: x\nscenarios: [{file: peds.yaml}]\n");     // no runs anywhere
  errorOf("runs: 0\nscenarios: [{file: peds.yaml}]\n");     // runs out of range
  errorOf("runs: 1\nscenarios: [{file: missing.yaml}]\n");  // missing file
  errorOf("runs: 1\nsystems: []\nscenarios: [{file: peds.yaml}]\n");
}

TEST(Suite, AVaryPathThatNamesNothingIsBadInput) {
  requireWorld();
  for (const char* path : {"pedestrian[*].speed", "pedestrians[7].speed", "pedestrians[x].speed",
                           "robot.start.x", "pedestrians[*]..speed", "goal[*]."}) {
    const InputError e =
        errorOf(std::string("runs: 1\nscenarios:\n  - file: peds.yaml\n    vary: {") + "\"" + path +
                "\": [1]}\n");
    EXPECT_NE(e.field().find("vary"), std::string::npos) << path << ": " << e.what();
  }
}

TEST(Suite, AVariedValueTheScenarioRejectsIsBadInput) {
  requireWorld();
  errorOf("runs: 1\nscenarios:\n  - {file: peds.yaml, vary: {pedestrians[*].speed: [-1]}}\n");
  errorOf("runs: 1\nscenarios:\n  - {file: peds.yaml, vary: {pedestrians[*].speed: [1, 1]}}\n");
}

// A vary value the scenario rejects names the suite's file and the line of the vary key that
// wrote it, and the scenario field that rejected it (not the scenario file at a suite line).
TEST(Suite, AVariedValueTheScenarioRejectsNamesTheVaryLineAndTheField) {
  requireWorld();
  const InputError flow = errorOf(
      "runs: 1\nscenarios:\n  - file: peds.yaml\n    vary: {pedestrians[*].speed: [1, -1]}\n");
  EXPECT_EQ(flow.file(), (kData / "inline.yaml").string()) << flow.what();
  EXPECT_EQ(flow.line(), 4) << flow.what();
  EXPECT_EQ(flow.field(), "vary.pedestrians[*].speed") << flow.what();
  EXPECT_NE(std::string(flow.what()).find("pedestrians[0].speed"), std::string::npos)
      << flow.what();
  EXPECT_EQ(flow.found(), "-1");
  const InputError block = errorOf(
      "runs: 1\nscenarios:\n  - file: peds.yaml\n    vary:\n      time_limit: [20]\n"
      "      robot.start: [[1.0, 2.5, 0.0], [0.05, 0.05, 0.0]]\n");
  EXPECT_EQ(block.file(), (kData / "inline.yaml").string()) << block.what();
  EXPECT_EQ(block.line(), 6) << block.what();
  EXPECT_EQ(block.field(), "vary.robot.start") << block.what();
  EXPECT_NE(std::string(block.what()).find("robot.start"), std::string::npos) << block.what();
}

TEST(Suite, AMissingScenarioFileNamesTheSuiteLineOfItsFile) {
  const InputError e = errorOf(
      "runs: 1\nscenarios:\n  - {file: peds.yaml, runs: 1}\n  - file: no_such.yaml\n"
      "    runs: 2\n");
  EXPECT_EQ(e.file(), (kData / "inline.yaml").string()) << e.what();
  EXPECT_EQ(e.line(), 4) << e.what();
  EXPECT_EQ(e.field(), "scenarios[1].file") << e.what();
  EXPECT_NE(std::string(e.what()).find("no_such.yaml"), std::string::npos) << e.what();
}

// JavaScript (replays) and jq 1.6 read JSON numbers as doubles: a seed of 2^53 or more would
// come back with other digits, so a suite may not give one.
TEST(Suite, ASeedOfTwoToThe53OrMoreIsBadInput) {
  requireWorld();
  for (const char* seed : {"11118928094391531714", "9007199254740992", "-1", "1.5", "[1]"}) {
    const InputError e =
        errorOf(std::string("runs: 1\nseed: ") + seed + "\nscenarios:\n  - file: peds.yaml\n");
    EXPECT_EQ(e.line(), 2) << e.what();
    EXPECT_EQ(e.field(), "seed") << e.what();
    EXPECT_EQ(e.expected(), "an integer below 2^53 (9007199254740992)") << e.what();
  }
  EXPECT_EQ(std::string(errorOf("runs: 1\nseed: 11118928094391531714\nscenarios:\n  - file: "
                                "peds.yaml\n")
                            .what()),
            (kData / "inline.yaml").string() +
                ":2: seed: expected an integer below 2^53 (9007199254740992), got "
                "11118928094391531714");
  const Suite suite =
      suiteFrom("runs: 1\nseed: 9007199254740991\nscenarios:\n  - file: peds.yaml\n");
  EXPECT_EQ(suite.seed, 9007199254740991u);
  PlanOptions options = planOptions();
  options.seed = 9007199254740992u;  // --seed
  EXPECT_THROW(buildPlan(suite, options), InputError);
  options.seed = 9007199254740991u;
  EXPECT_EQ(buildPlan(suite, options).base_seed, 9007199254740991u);
}

TEST(Suite, TwoEntriesWithTheSameNameAreBadInput) {
  requireWorld();
  const InputError e =
      errorOf("runs: 1\nscenarios:\n  - {file: peds.yaml}\n  - {file: peds.yaml}\n");
  EXPECT_EQ(e.line(), 4);
}

TEST(Vary, WritesIntoEveryItemOrOneIndex) {
  YAML::Node doc = YAML::Load("a: [{s: 1}, {s: 2}]\nb: {c: [0, 0]}\n");
  applyVary(doc, "a[*].s", YAML::Load("9"), "suite.yaml", 3);
  EXPECT_EQ(doc["a"][0]["s"].as<int>(), 9);
  EXPECT_EQ(doc["a"][1]["s"].as<int>(), 9);
  applyVary(doc, "b.c[1]", YAML::Load("5"), "suite.yaml", 3);
  EXPECT_EQ(doc["b"]["c"][1].as<int>(), 5);
  EXPECT_EQ(doc["b"]["c"][0].as<int>(), 0);
  applyVary(doc, "b.new", YAML::Load("[1, 2]"), "suite.yaml", 3);
  EXPECT_EQ(doc["b"]["new"].size(), 2u);
  try {
    applyVary(doc, "b.missing.x", YAML::Load("1"), "suite.yaml", 3);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "suite.yaml");
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.field(), "vary.b.missing.x");
  }
}

// Found while writing the fuzz targets (docs/fuzzing.md): an index of 20 digits threw
// std::out_of_range out of the loader (exit 1, "internal error: stoul") instead of bad input.
TEST(Vary, AnIndexTooLargeForAnyListIsBadInput) {
  const std::string huge = "99999999999999999999999";
  YAML::Node doc = YAML::Load("a: [0, 1]\n");
  try {
    applyVary(doc, "a[" + huge + "]", YAML::Load("9"), "suite.yaml", 4);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.field(), "vary.a[" + huge + "]");
    EXPECT_NE(e.found().find("too large"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parseScenarioOverride("pedestrians[" + huge + "].speed=1"), InputError);
}

TEST(Suite, TheSpecsFlowSpellingOfVaryKeysIsQuoted) {
  EXPECT_EQ(quoteFlowVaryKeys("  - {file: a.yaml, vary: {pedestrians[*].speed: [0.5, 1.0]}}\n"),
            "  - {file: a.yaml, vary: {\"pedestrians[*].speed\": [0.5, 1.0]}}\n");
  EXPECT_EQ(quoteFlowVaryKeys("vary: {a[0].b: [1], c.d[*]: [2]}"),
            "vary: {\"a[0].b\": [1], \"c.d[*]\": [2]}");
  // Lines without `vary` and block keys stay as they are.
  EXPECT_EQ(quoteFlowVaryKeys("x: {a[0]: 1}\n  pedestrians[*].speed: [1]"),
            "x: {a[0]: 1}\n  pedestrians[*].speed: [1]");
}

TEST(Suite, AVariedValueIsAppliedBeforeTheScenarioIsChecked) {
  requireWorld();
  const InputError e =
      errorOf("runs: 1\nscenarios:\n  - {file: peds.yaml, vary: {pedestrians[*].speed: [-1]}}\n");
  EXPECT_NE(std::string(e.what()).find("speed"), std::string::npos) << e.what();
}

TEST(Vary, LabelsAreTheValuesAsWritten) {
  EXPECT_EQ(varyLabel(YAML::Load("0.75")), "0.75");
  EXPECT_EQ(varyLabel(YAML::Load("1.0")), "1.0");
  EXPECT_EQ(varyLabel(YAML::Load("[1, 2.5]")), "1_2.5");
}

TEST(Suite, BuiltInSuitesLoadWhenTheirScenariosExist) {
  const std::filesystem::path suites = std::filesystem::path(DMSNAV_SOURCE_DIR) / "suites";
  for (const char* name : {"table9", "table7", "thesis"}) {
    const std::filesystem::path file = suites / (std::string(name) + ".yaml");
    ASSERT_TRUE(std::filesystem::exists(file)) << file;
  }
  if (!std::filesystem::exists(std::filesystem::path(DMSNAV_SOURCE_DIR) / "scenarios" /
                               "dynamic_world" / "peds.yaml")) {
    GTEST_SKIP() << "scenarios/dynamic_world/peds.yaml is not in this tree yet";
  }
  const Suite table9 = loadSuiteFile(suites / "table9.yaml");
  ASSERT_EQ(table9.entries.size(), 2u);
  std::vector<std::string> names;
  for (const auto& entry : table9.entries) {
    for (const auto& variant : entry.variants) names.push_back(variant.name);
    EXPECT_EQ(entry.runs, 25);
  }
  EXPECT_EQ(names, (std::vector<std::string>{
                       "dynamic_world_peds_0.5", "dynamic_world_peds_0.75",
                       "dynamic_world_peds_1.0", "dynamic_world_gazebo_peds_0.5",
                       "dynamic_world_gazebo_peds_0.75", "dynamic_world_gazebo_peds_1.0"}));
  if (!std::filesystem::exists(std::filesystem::path(DMSNAV_SOURCE_DIR) / "scenarios" / "house" /
                               "gl_pl_1.yaml")) {
    GTEST_SKIP() << "the house scenarios are not in this tree yet";
  }
  const Suite thesis = loadSuiteFile(suites / "thesis.yaml");
  PlanOptions options;
  options.known_systems = {"std", "dms"};
  EXPECT_EQ(buildPlan(thesis, options).tasks.size(), 2u * (2u * 75u + 9u * 5u + 4u * 10u));
  // Table 7 at four times the thesis' runs, plus the seven faults beyond it.
  const Suite table7 = loadSuiteFile(suites / "table7.yaml");
  EXPECT_EQ(buildPlan(table7, options).tasks.size(), 2u * (9u * 20u + 4u * 40u + 7u * 20u));
  // Every suite shipped loads and plans (each variant validated by the scenario loader).
  for (const auto& file : std::filesystem::directory_iterator(suites)) {
    if (file.path().extension() != ".yaml") continue;
    SCOPED_TRACE(file.path().string());
    EXPECT_FALSE(buildPlan(loadSuiteFile(file.path()), options).tasks.empty());
  }
}

}  // namespace
}  // namespace dmsnav::eval
