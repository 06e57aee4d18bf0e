#include <gtest/gtest.h>

#include <string>

#include "dmsnav/eval/result_json.hpp"
#include "dmsnav/eval/runner.hpp"

namespace dmsnav::eval {
namespace {

const std::filesystem::path kSource = DMSNAV_SOURCE_DIR;

// The JSON of an episode with wall_time, the only field allowed to differ, zeroed.
std::string withoutWallTime(EpisodeResult r) {
  r.metrics.wall_time = 0.0;
  return toJson(r).dump();
}

void expectReproducible(const std::string& scenario_file, const std::string& system,
                        uint64_t seed) {
  const Scenario s = loadScenarioFile(kSource / scenario_file);
  const EpisodeResult a = runEpisode(s, system, seed).result;
  const EpisodeResult b = runEpisode(s, system, seed).result;
  EXPECT_EQ(withoutWallTime(a), withoutWallTime(b));
  EXPECT_EQ(a.trajectory_hash, b.trajectory_hash);
  EXPECT_NE(a.trajectory_hash, 0U);
}

TEST(Determinism, NoneOnPedestriansIsByteIdenticalForASeed) {
  expectReproducible("scenarios/dynamic_world/peds_1.0.yaml", "none", 7);
}

TEST(Determinism, NoneWithFaultsAndRandomPosesIsByteIdentical) {
  expectReproducible("scenarios/house/lidar_2.yaml", "none", 3);
  expectReproducible("scenarios/house/goals_template.yaml", "none", 5);
}

TEST(Determinism, StdIsByteIdenticalForASeed) {
  expectReproducible("eval/test/data/room_nav.yaml", "std", 7);
}

TEST(Determinism, TheSeedChangesThePedestrians) {
  const Scenario s = loadScenarioFile(kSource / "scenarios/dynamic_world/peds_1.0.yaml");
  const EpisodeResult a = runEpisode(s, "none", 7).result;
  const EpisodeResult b = runEpisode(s, "none", 8).result;
  EXPECT_NE(withoutWallTime(a), withoutWallTime(b));
}

}  // namespace
}  // namespace dmsnav::eval
