#include "dmsnav/eval/report.hpp"

#include <gtest/gtest.h>

#include "dmsnav/eval/countings.hpp"
#include "dmsnav/eval/summary.hpp"
#include "support/fake_campaign.hpp"

namespace dmsnav::eval {
namespace {

EpisodeResult episode(const std::string& scenario, const std::string& system, uint64_t seed,
                      Outcome outcome, bool wait = false) {
  EpisodeResult result;
  result.scenario = scenario;
  result.system = system;
  result.seed = seed;
  result.outcome = outcome;
  result.metrics.wait_ran = wait;
  result.metrics.path_length = 10.0;
  result.metrics.shortest_path_length = 8.0;
  if (outcome == Outcome::kSuccess) result.metrics.time_to_goal = 40.0 + seed % 3;
  result.metrics.min_pedestrian_distance = 0.1 * static_cast<double>(seed % 5);
  judgeCountings(result, outcome == Outcome::kCollision);  // as the runner does
  return result;
}

/// 25 std episodes at 0.75 m/s: 16 successes, 9 collisions (the thesis' 64 / 36).
std::vector<EpisodeResult> table9Results(const CampaignPlan& plan) {
  std::vector<EpisodeResult> results;
  int k = 0;
  for (const EpisodeTask& task : plan.tasks) {
    const Outcome outcome = k++ < 16 ? Outcome::kSuccess : Outcome::kCollision;
    results.push_back(episode(task.scenario, task.system, task.seed, outcome, k % 5 == 0));
  }
  return results;
}

CampaignPlan table9Plan() {
  CampaignPlan plan = testing::makePlan("table9", {{"dynamic_world_peds_0.75", "std", 25, "0.75"}});
  plan.skipped.push_back({"dms", "not built into this dmsnav yet"});
  return plan;
}

TEST(Report, FormatsARateWithItsWilsonInterval) {
  EXPECT_EQ(formatRate(16, 25), "64% [45–80]");
  EXPECT_EQ(formatRate(0, 5), "0% [0–43]");
  EXPECT_EQ(formatRate(0, 0), "–");
}

TEST(Report, Table9HasStdAndDmsSideBySideAndTheThesisNumbers) {
  const CampaignPlan plan = table9Plan();
  const CampaignSummary summary = summarize(plan, canonicalResults(plan, table9Results(plan)));
  const std::string report = renderReport(summary, {});
  EXPECT_NE(report.find("thesis Table 9"), std::string::npos);
  EXPECT_NE(report.find("| 0.75 | 25 / – | 64% [45–80] | skipped | 64 vs 72 |"), std::string::npos)
      << report;
  EXPECT_NE(report.find("36% [20–55] | skipped | 36 vs 28 |"), std::string::npos) << report;
  EXPECT_NE(report.find("system `dms` was skipped"), std::string::npos);
  EXPECT_EQ(report.find("thesis Table 7"), std::string::npos);
}

TEST(Report, Table7ListsTheThesisTestNames) {
  const CampaignPlan plan =
      testing::makePlan("table7", {{"lidar_1", "std", 5}, {"collision_2", "std", 10}});
  std::vector<EpisodeResult> results;
  for (const EpisodeTask& task : plan.tasks) {
    results.push_back(episode(task.scenario, task.system, task.seed, Outcome::kAborted));
  }
  const std::string report = renderReport(summarize(plan, canonicalResults(plan, results)), {});
  EXPECT_NE(report.find("| lidar_1 | 5 / – | 0% [0–43] | – | 0% [0–43] | 0% [0–43] | – | 0% vs "
                        "100% (5) |"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("| collision_2 | 10 / – | 0% [0–28] | – | 0% [0–28] | 0% [0–28] | – | "
                        "0% vs 60% (10) |"),
            std::string::npos);
  EXPECT_EQ(report.find("Beyond the thesis"), std::string::npos);
}

TEST(Report, Table7SaysWhetherStdReachedOrCollidedAndHowSoonDmsRecovered) {
  const CampaignPlan plan = testing::makePlan(
      "table7", {{"lidar_2", "std", 4}, {"lidar_2", "dms", 4}, {"lidar_dead", "dms", 2}});
  std::vector<EpisodeResult> results;
  for (const EpisodeTask& task : plan.tasks) {
    EpisodeResult r = episode(task.scenario, task.system, task.seed, Outcome::kFailed);
    if (task.system == "std") {
      // Two of four reached the goal without the restart the criteria ask for; one collided.
      if (task.run < 2) r.metrics.time_to_goal = 50.0;
      if (task.run == 3) r.metrics.collisions = 1;
    } else {
      r.outcome = Outcome::kSuccess;
      r.metrics.fault_time = 10.0;
      r.metrics.recovery_time = 10.0 + 1.0 + task.run % 2;  // 1 s and 2 s
    }
    results.push_back(r);
  }
  const std::string report = renderReport(summarize(plan, canonicalResults(plan, results)), {});
  EXPECT_NE(report.find("| lidar_2 | 4 / 4 | 0% [0–49] | 100% [51–100] | 50% [15–85] | "
                        "25% [5–70] | 1.5 ± 0.6 (4/4) |"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("### Beyond the thesis"), std::string::npos);
  EXPECT_NE(report.find("| lidar_dead | – / 2 | – | 100% [34–100] | – | – | 1.5 ± 0.7 (2/2) |"),
            std::string::npos)
      << report;
}

TEST(Report, CellsShowTimePathRatioAndPedestrianDistance) {
  const CampaignPlan plan = table9Plan();
  const CampaignSummary summary = summarize(plan, canonicalResults(plan, table9Results(plan)));
  ASSERT_EQ(summary.cells.size(), 1u);
  const CellSummary& cell = summary.cells[0];
  EXPECT_EQ(cell.count(Outcome::kSuccess), 16);
  EXPECT_EQ(cell.wait_ran, 5);
  ASSERT_TRUE(cell.path_length_ratio);
  EXPECT_DOUBLE_EQ(cell.path_length_ratio->mean, 1.25);
  EXPECT_EQ(cell.time_to_goal->n, 16);
  EXPECT_NE(renderReport(summary, {}).find("1.25 ± 0.00"), std::string::npos);
}

TEST(Report, CellsShowTheLocalizationErrorWhenEpisodesHadAnEstimate) {
  const CampaignPlan plan = table9Plan();
  std::vector<EpisodeResult> results = table9Results(plan);
  const std::string without = renderReport(summarize(plan, canonicalResults(plan, results)), {});
  // No estimate: the row ends with a dash in the localization column. (The pedestrian distances
  // are seed % 5 / 10, so their mean depends on the derived seeds: 0.18 with 53-bit seeds.)
  EXPECT_NE(without.find("| 0.00 / 0.18 | – |\n"), std::string::npos) << without;
  for (std::size_t i = 0; i < results.size(); ++i) {
    results[i].metrics.localization_error_mean = i < 5 ? 0.1 : 0.05;
    results[i].metrics.localization_error_max = i == 3 ? 1.5 : 0.2;
  }
  const CampaignSummary summary = summarize(plan, canonicalResults(plan, results));
  ASSERT_TRUE(summary.cells[0].localization_error && summary.cells[0].max_localization_error);
  EXPECT_NEAR(summary.cells[0].localization_error->mean, (5 * 0.1 + 20 * 0.05) / 25, 1e-12);
  EXPECT_DOUBLE_EQ(*summary.cells[0].max_localization_error, 1.5);
  EXPECT_NE(renderReport(summary, {}).find("| 0.06 / 1.50 |"), std::string::npos);
  const auto json = summaryToJson(summary, 0.0);
  EXPECT_DOUBLE_EQ(json["cells"][0]["max_localization_error"].get<double>(), 1.5);
}

TEST(Report, ReportsAnIncompleteCampaign) {
  const CampaignPlan plan = table9Plan();
  auto results = table9Results(plan);
  results.resize(20);
  const std::string report = renderReport(summarize(plan, canonicalResults(plan, results)), {});
  EXPECT_NE(report.find("20 episodes of 25 planned"), std::string::npos) << report;
  EXPECT_NE(report.find("| 20 of 25 |"), std::string::npos);
}

TEST(Report, PlotsRatesAgainstTheVariedValueAsPlainSvg) {
  const CampaignPlan plan = testing::makePlan("sweep", {{"peds_0.5", "std", 4, "0.5"},
                                                        {"peds_0.5", "dms", 4, "0.5"},
                                                        {"peds_1.0", "std", 4, "1.0"},
                                                        {"peds_1.0", "dms", 4, "1.0"}});
  std::vector<EpisodeResult> results;
  for (const EpisodeTask& task : plan.tasks) {
    results.push_back(episode(task.scenario, task.system, task.seed,
                              task.run % 2 ? Outcome::kSuccess : Outcome::kCollision));
  }
  const CampaignSummary summary = summarize(plan, canonicalResults(plan, results));
  const std::vector<PlotFile> plots = renderPlots(summary);
  ASSERT_EQ(plots.size(), 1u);
  EXPECT_EQ(plots[0].name, "plots/peds_pedestrians_speed.svg");
  const std::string& svg = plots[0].svg;
  EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
  EXPECT_EQ(svg.find("<script"), std::string::npos);
  EXPECT_EQ(svg.find("href"), std::string::npos);
  EXPECT_NE(svg.find("success rate"), std::string::npos);
  EXPECT_NE(svg.find("collision rate"), std::string::npos);
  EXPECT_NE(svg.find(">dms<"), std::string::npos);
  // Two points per system and panel, each with an interval bar and its two caps.
  std::size_t circles = 0;
  for (std::size_t at = svg.find("<circle"); at != std::string::npos;
       at = svg.find("<circle", at + 1)) {
    ++circles;
  }
  EXPECT_EQ(circles, 8u);
  EXPECT_NE(renderReport(summary, plots).find("![peds: success and collision rate"),
            std::string::npos);
}

TEST(Report, ListsErrorEpisodesWithTheirSeed) {
  const CampaignPlan plan = testing::makePlan("e", {{"x", "std", 2}});
  std::vector<EpisodeResult> results;
  for (const EpisodeTask& task : plan.tasks) {
    EpisodeResult result = episode(task.scenario, task.system, task.seed, Outcome::kError);
    result.error_message = "episode crashed: killed by signal 6 (Aborted)";
    results.push_back(result);
  }
  const CampaignSummary summary = summarize(plan, canonicalResults(plan, results));
  const std::string report = renderReport(summary, {});
  EXPECT_NE(report.find("| x | std | " + std::to_string(plan.tasks[0].seed) +
                        " | episode crashed: killed by signal 6 (Aborted) |"),
            std::string::npos)
      << report;
  EXPECT_EQ(summaryToJson(summary, 0.0)["errors"].size(), 2u);
}

}  // namespace
}  // namespace dmsnav::eval
