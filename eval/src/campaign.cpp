#include "dmsnav/eval/campaign.hpp"

#include <chrono>
#include <fstream>
#include <set>

#include "dmsnav/core/error.hpp"
#include "dmsnav/eval/report.hpp"
#include "dmsnav/eval/result_json.hpp"
#include "dmsnav/eval/results_file.hpp"
#include "dmsnav/eval/summary.hpp"
#include "progress.hpp"
#include "worker_pool.hpp"

namespace dmsnav::eval {
namespace {

EpisodeResult errorResult(const EpisodeTask& task, const std::string& message) {
  EpisodeResult result;
  result.scenario = task.scenario;
  result.system = task.system;
  result.seed = task.seed;
  result.outcome = Outcome::kError;
  result.error_message = message;
  return result;
}

/// Runs in the worker: one episode to one JSON line. The episode's identity is the task's, so a
/// result can never land in another cell.
std::string episodeLine(const EpisodeTask& task, const EpisodeFunction& episode) {
  EpisodeResult result;
  try {
    result = episode(task, RunOptions{}).result;
  } catch (const std::exception& e) {
    result = errorResult(task, std::string("episode threw: ") + e.what());
  }
  result.scenario = task.scenario;
  result.system = task.system;
  result.seed = task.seed;
  return toJson(result).dump();
}

/// In the parent: the worker's line, or an `error` episode when it crashed or said nonsense.
std::pair<EpisodeResult, std::string> reportToResult(const EpisodeTask& task,
                                                     const WorkerReport& report) {
  if (report.ok) {
    try {
      EpisodeResult result = episodeFromJson(nlohmann::json::parse(report.line));
      if (result.scenario == task.scenario && result.system == task.system &&
          result.seed == task.seed) {
        return {std::move(result), report.line};
      }
    } catch (const std::exception&) {
      // falls through: recorded as error below
    }
    EpisodeResult bad = errorResult(task, "episode process returned a malformed result");
    return {bad, toJson(bad).dump()};
  }
  EpisodeResult failed = errorResult(task, report.failure);
  return {failed, toJson(failed).dump()};
}

std::filesystem::path campaignFile(const std::filesystem::path& dir) {
  return dir / "campaign.json";
}

void writeText(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw InputError(file.string(), 0, "", "a writable output file", "write failed");
}

double previousWallTime(const std::filesystem::path& dir) {
  std::ifstream in(campaignFile(dir));
  if (!in) return 0.0;
  try {
    return nlohmann::json::parse(in).value("wall_time", 0.0);
  } catch (const nlohmann::json::exception&) {
    return 0.0;
  }
}

/// With --resume the folder must hold the same campaign (same cells, seeds and systems).
void checkSamePlan(const std::filesystem::path& dir, const CampaignPlan& plan) {
  const std::filesystem::path file = campaignFile(dir);
  if (!std::filesystem::exists(file)) return;
  const CampaignPlan previous = readCampaignPlan(dir);
  if (planToJson(previous) != planToJson(plan)) {
    throw InputError(file.string(), 0, "cells",
                     "the campaign being resumed (same suite, runs, systems and seed)",
                     "a different campaign (suite " + previous.suite + ", " +
                         std::to_string(previous.tasks.size()) + " episodes)");
  }
}

void writeCampaignJson(const std::filesystem::path& dir, const CampaignPlan& plan,
                       const Shard& shard, double wall_time) {
  nlohmann::ordered_json json = planToJson(plan);
  json["shard"] = shardText(shard);
  json["wall_time"] = wall_time;
  writeText(campaignFile(dir), json.dump(1) + "\n");
}

}  // namespace

EpisodeFunction defaultEpisodeFunction() {
  return [](const EpisodeTask& task, const RunOptions& options) {
    DMSNAV_ASSERT(task.scenario_data != nullptr);
    return runEpisode(*task.scenario_data, task.system, task.seed, options);
  };
}

CampaignPlan readCampaignPlan(const std::filesystem::path& dir) {
  const std::filesystem::path file = campaignFile(dir);
  std::ifstream in(file);
  if (!in)
    throw InputError(file.string(), 0, "", "a campaign folder written by dmsnav eval",
                     "no campaign.json");
  try {
    return planFromJson(nlohmann::json::parse(in), file.string());
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string(), 0, "", "JSON", e.what());
  }
}

void writeCampaignReport(const std::filesystem::path& dir, const CampaignPlan& plan,
                         std::vector<EpisodeResult> results, double wall_time, const Shard& shard) {
  const std::vector<EpisodeResult> canonical = canonicalResults(plan, std::move(results));
  CampaignSummary summary = summarize(plan, canonical);
  if (shard.count > 1) {
    summary.shard = shardText(shard);
    summary.expected_episodes = shardTasks(plan, shard).size();
  }
  writeText(dir / "summary.json", summaryToJson(summary, wall_time).dump(1) + "\n");
  const std::vector<PlotFile> plots = renderPlots(summary);
  if (!plots.empty()) std::filesystem::create_directories(dir / "plots");
  for (const PlotFile& plot : plots) writeText(dir / plot.name, plot.svg);
  writeText(dir / "report.md", renderReport(summary, plots));
}

CampaignRun runCampaign(const CampaignPlan& plan, const EpisodeFunction& episode,
                        const CampaignOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const std::filesystem::path& dir = options.out_dir;
  std::filesystem::create_directories(dir);
  double wall_before = 0.0;
  ResultsFileContents kept;
  if (options.resume) {
    checkSamePlan(dir, plan);
    kept = readResultsFile(dir / "results.jsonl");
    wall_before = previousWallTime(dir);
  }
  writeCampaignJson(dir, plan, options.shard, wall_before);

  std::set<EpisodeKey> done;
  for (const EpisodeResult& result : kept.results) {
    done.insert({result.scenario, result.system, result.seed});
  }
  std::vector<std::size_t> todo;
  std::size_t shard_total = 0;
  for (const EpisodeTask* task : shardTasks(plan, options.shard)) {
    ++shard_total;
    if (!done.count({task->scenario, task->system, task->seed})) todo.push_back(task->index);
  }

  CampaignRun run;
  run.resumed = shard_total - todo.size();
  std::vector<EpisodeResult> all = kept.results;
  ResultsWriter writer(dir / "results.jsonl", kept.complete_bytes);
  ProgressMeter progress(options.progress, shard_total, run.resumed, plan.systems);
  WorkerPoolOptions pool;
  pool.jobs = options.jobs > 0 ? options.jobs : onlineCores();
  pool.wall_limit_s = options.episode_wall_limit_s;
  pool.tick = [&] { progress.tick(); };
  runForked(
      todo, [&](std::size_t index) { return episodeLine(plan.tasks[index], episode); },
      [&](const WorkerReport& report) {
        auto [result, line] = reportToResult(plan.tasks[report.item], report);
        writer.append(line);
        progress.add(result);
        all.push_back(std::move(result));
        ++run.ran;
      },
      pool);
  progress.finish();

  run.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  writeCampaignJson(dir, plan, options.shard, wall_before + run.wall_time);
  writeCampaignReport(dir, plan, all, wall_before + run.wall_time, options.shard);
  run.results = canonicalResults(plan, std::move(all));
  return run;
}

}  // namespace dmsnav::eval
