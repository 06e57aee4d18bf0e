// `dmsnav run --set PATH=VALUE`: the scenario loader with a suite's `vary:` code path.
#include <gtest/gtest.h>

#include <filesystem>

#include "dmsnav/core/error.hpp"
#include "dmsnav/eval/scenario.hpp"
#include "dmsnav/eval/suite.hpp"

namespace dmsnav::eval {
namespace {

const std::filesystem::path kSuiteData = std::filesystem::path(DMSNAV_TEST_DATA_DIR) / "suite";

void requireWorld() {
  if (!std::filesystem::exists(std::filesystem::path(DMSNAV_SOURCE_DIR) / "worlds" /
                               "dynamic_world.yaml")) {
    GTEST_SKIP() << "worlds/dynamic_world.yaml is not in this tree yet";
  }
}

InputError loadError(const std::vector<std::string>& sets) {
  std::vector<ScenarioOverride> overrides;
  try {
    for (const std::string& set : sets) overrides.push_back(parseScenarioOverride(set));
    loadScenarioFile(kSuiteData / "peds.yaml", overrides);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected InputError";
  return InputError("", 0, "", "");
}

TEST(ScenarioOverride, ParsesAPathAndAYamlValue) {
  const ScenarioOverride speed = parseScenarioOverride("pedestrians[*].speed=0.75");
  EXPECT_EQ(speed.path, "pedestrians[*].speed");
  EXPECT_EQ(speed.value.Scalar(), "0.75");
  EXPECT_EQ(speed.origin, "--set");
  const ScenarioOverride start = parseScenarioOverride("robot.start=[1.0, 2.5, 0.0]");
  ASSERT_TRUE(start.value.IsSequence());
  EXPECT_EQ(start.value.size(), 3u);
  // Split at the first '=' only.
  EXPECT_EQ(parseScenarioOverride("name=a=b").value.Scalar(), "a=b");
  // The value reads back as --set takes it, so a report can print it.
  EXPECT_EQ(overrideValueText(start.value), "[1.0, 2.5, 0.0]");
  EXPECT_EQ(overrideValueText(speed.value), "0.75");
}

TEST(ScenarioOverride, MalformedTextIsBadInputNamingSet) {
  for (const char* text : {"pedestrians[*].speed", "=1", "time_limit=", "pedestrians[x].speed=1",
                           "time_limit=[1, 2", "a..b=1", "goal=&a [*a]"}) {
    try {
      parseScenarioOverride(text);
      ADD_FAILURE() << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "--set") << text << ": " << e.what();
    }
  }
}

TEST(ScenarioOverride, ABadPathIsBadInputNamingSetAndThePath) {
  requireWorld();
  const InputError e = loadError({"pedestrian[*].speed=1"});
  EXPECT_EQ(e.file(), "--set") << e.what();
  EXPECT_EQ(e.field(), "pedestrian[*].speed") << e.what();
  EXPECT_EQ(loadError({"pedestrians[9].speed=1"}).field(), "pedestrians[9].speed");
}

TEST(ScenarioOverride, AValueTheScenarioRejectsNamesSetThePathAndTheField) {
  requireWorld();
  const InputError e = loadError({"time_limit=30", "pedestrians[*].speed=-1"});
  EXPECT_EQ(e.file(), "--set") << e.what();
  EXPECT_EQ(e.field(), "pedestrians[*].speed") << e.what();
  EXPECT_NE(std::string(e.what()).find("pedestrians[0].speed"), std::string::npos) << e.what();
  EXPECT_EQ(e.found(), "-1");
  const InputError word = loadError({"time_limit=soon"});
  EXPECT_EQ(word.field(), "time_limit") << word.what();
}

TEST(ScenarioOverride, SetsTheValueAndNamesTheScenarioLikeTheSuitesVariant) {
  requireWorld();
  const Scenario plain = loadScenarioFile(kSuiteData / "peds.yaml", {});
  EXPECT_EQ(plain.name, "peds_test");
  const Scenario set = loadScenarioFile(
      kSuiteData / "peds.yaml",
      {parseScenarioOverride("pedestrians[*].speed=0.75"), parseScenarioOverride("time_limit=20")});
  EXPECT_EQ(set.name, "peds_test_0.75_20");
  EXPECT_DOUBLE_EQ(set.time_limit, 20.0);
  ASSERT_EQ(set.world.pedestrians.size(), 2u);
  for (const auto& ped : set.world.pedestrians) EXPECT_DOUBLE_EQ(ped.speed, 0.75);
  // The suite's variant of the same values has the same name and fields.
  const Suite suite = loadSuiteFile(kSuiteData / "sweep.yaml");
  const SuiteVariant& variant = suite.entries[0].variants[1];
  EXPECT_EQ(variant.name, "peds_test_0.75");
  const Scenario one = loadScenarioFile(kSuiteData / "peds.yaml",
                                        {parseScenarioOverride("pedestrians[*].speed=0.75")});
  EXPECT_EQ(one.name, variant.name);
  EXPECT_DOUBLE_EQ(one.world.pedestrians[1].speed, variant.scenario.world.pedestrians[1].speed);
}

}  // namespace
}  // namespace dmsnav::eval
