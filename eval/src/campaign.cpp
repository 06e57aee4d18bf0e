#include "dmsnav/eval/campaign.hpp"

#include <chrono>
#include <fstream>
#include <map>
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

/// With --resume the folder must hold the same campaign (same suite, cells, systems and seed).
/// The run counts may differ: `--runs N --resume` extends (or cuts) a campaign, since run r has
/// the same seed whatever the count (docs/campaigns.md).
void checkSamePlan(const std::filesystem::path& dir, const CampaignPlan& plan) {
  const std::filesystem::path file = campaignFile(dir);
  if (!std::filesystem::exists(file)) return;
  const CampaignPlan previous = readCampaignPlan(dir);
  if (planIdentity(previous, false) != planIdentity(plan, false)) {
    throw InputError(file.string(), 0, "cells",
                     "the campaign being resumed (same suite, scenarios, systems and seed)",
                     "a different campaign (suite " + previous.suite + ", " +
                         std::to_string(previous.tasks.size()) + " episodes)");
  }
}

/// The replays present in dir/replays for `results`, as report links.
std::map<EpisodeKey, std::string> replayLinks(const std::filesystem::path& dir,
                                              const std::vector<EpisodeResult>& results) {
  std::map<EpisodeKey, std::string> links;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir / "replays", ec)) return links;
  for (const EpisodeResult& result : results) {
    const std::string name = replayFileName(result.scenario, result.system, result.seed);
    if (std::filesystem::is_regular_file(dir / "replays" / name, ec)) {
      links[{result.scenario, result.system, result.seed}] = "replays/" + name;
    }
  }
  return links;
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
  ReportLinks links;
  links.replays = replayLinks(dir, canonical);
  writeText(dir / "report.md", renderReport(summary, plots, links));
}

void rewriteCampaignReport(const std::filesystem::path& dir, const CampaignPlan& plan,
                           std::vector<EpisodeResult> results) {
  if (!std::filesystem::exists(campaignFile(dir))) return;  // not a campaign folder
  Shard shard;
  double wall_time = 0.0;
  std::ifstream in(campaignFile(dir));
  try {
    const nlohmann::json json = nlohmann::json::parse(in);
    wall_time = json.value("wall_time", 0.0);
    shard = parseShard(json.value("shard", std::string("0/1")), processEnvironment());
  } catch (const std::exception&) {
    // An unreadable campaign.json: report a whole campaign with no recorded wall time.
  }
  writeCampaignReport(dir, plan, std::move(results), wall_time, shard);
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
  const std::vector<const EpisodeTask*> shard_tasks = shardTasks(plan, options.shard);
  std::set<EpisodeKey> owed;
  for (const EpisodeTask* task : shard_tasks) {
    owed.insert({task->scenario, task->system, task->seed});
    if (!done.count({task->scenario, task->system, task->seed})) todo.push_back(task->index);
  }
  // The kept episodes this shard owes, each once: what the progress line counts as done (a
  // resumed file may hold duplicates, or runs beyond a --runs that shrank).
  std::vector<EpisodeResult> kept_owed;
  for (const EpisodeResult& result : kept.results) {
    if (owed.erase({result.scenario, result.system, result.seed}) > 0) {
      kept_owed.push_back(result);
    }
  }

  CampaignRun run;
  run.resumed = shard_tasks.size() - todo.size();
  std::vector<EpisodeResult> all = kept.results;
  ResultsWriter writer(dir / "results.jsonl", kept.complete_bytes);
  ProgressMeter progress(options.progress, shard_tasks.size(), kept_owed, plan.systems);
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
