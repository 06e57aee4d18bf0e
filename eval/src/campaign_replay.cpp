// `dmsnav eval --replay`: after the campaign, rerun the chosen episodes with record_replay (they
// are deterministic, so the rerun is the episode that was counted) and write one HTML each.
#include <map>

#include "dmsnav/core/error.hpp"
#include "dmsnav/eval/campaign.hpp"
#include "dmsnav/eval/replay_html.hpp"
#include "worker_pool.hpp"

namespace dmsnav::eval {
namespace {

std::string fileSafe(const std::string& text) {
  std::string out;
  for (char c : text) {
    const bool keep =
        std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_';
    out += keep ? c : '_';
  }
  return out;
}

std::vector<const EpisodeResult*> choose(const std::vector<EpisodeResult>& results,
                                         const ReplaySelection& selection) {
  std::vector<const EpisodeResult*> failures, others;
  for (const EpisodeResult& result : results) {
    (result.outcome == Outcome::kSuccess ? others : failures).push_back(&result);
  }
  if (selection.kind == ReplaySelection::Kind::kFailures) return failures;
  std::vector<const EpisodeResult*> chosen = failures;
  chosen.insert(chosen.end(), others.begin(), others.end());
  if (selection.kind == ReplaySelection::Kind::kCount && chosen.size() > selection.count) {
    chosen.resize(selection.count);
  }
  return chosen;
}

}  // namespace

std::string replayFileName(const std::string& scenario, const std::string& system, uint64_t seed) {
  return fileSafe(scenario + "_" + system + "_" + std::to_string(seed)) + ".html";
}

ReplaySelection parseReplaySelection(const std::string& text) {
  if (text == "failures") return {ReplaySelection::Kind::kFailures, 0};
  if (text == "all") return {ReplaySelection::Kind::kAll, 0};
  if (!text.empty() && text.size() < 10 &&
      text.find_first_not_of("0123456789") == std::string::npos) {
    return {ReplaySelection::Kind::kCount, static_cast<std::size_t>(std::stoul(text))};
  }
  throw InputError("--replay", 0, "", "failures, all or a number of episodes", text);
}

std::vector<std::filesystem::path> writeReplays(const CampaignPlan& plan,
                                                const std::vector<EpisodeResult>& results,
                                                const ReplaySelection& selection,
                                                const EpisodeFunction& episode,
                                                const std::filesystem::path& dir, int jobs,
                                                std::ostream& log) {
  if (selection.kind == ReplaySelection::Kind::kNone) return {};
  std::map<EpisodeKey, std::size_t> task_of;
  for (const EpisodeTask& task : plan.tasks) {
    task_of[{task.scenario, task.system, task.seed}] = task.index;
  }
  std::vector<std::size_t> items;
  std::map<std::size_t, const EpisodeResult*> counted;
  for (const EpisodeResult* result : choose(results, selection)) {
    auto it = task_of.find({result->scenario, result->system, result->seed});
    if (it == task_of.end()) continue;
    items.push_back(it->second);
    counted[it->second] = result;
  }
  const std::filesystem::path replays = dir / "replays";
  std::filesystem::create_directories(replays);
  auto path_of = [&](std::size_t index) {
    const EpisodeTask& task = plan.tasks[index];
    return replays / replayFileName(task.scenario, task.system, task.seed);
  };
  std::vector<std::filesystem::path> written;
  WorkerPoolOptions pool;
  pool.jobs = jobs > 0 ? jobs : onlineCores();
  runForked(
      items,
      [&](std::size_t index) {
        RunOptions options;
        options.record_replay = true;
        EpisodeRun run = episode(plan.tasks[index], options);
        if (!run.replay) throw std::runtime_error("the episode recorded no replay");
        writeReplayHtml(*run.replay, path_of(index));
        // Episodes are deterministic, so the rerun must be the episode the campaign counted.
        const EpisodeResult& before = *counted.at(index);
        const bool same = run.result.outcome == before.outcome &&
                          run.result.trajectory_hash == before.trajectory_hash;
        return (same ? "same\t" : "differs\t") + path_of(index).string();
      },
      [&](const WorkerReport& report) {
        if (report.ok) {
          const std::size_t tab = report.line.find('\t');
          written.emplace_back(report.line.substr(tab + 1));
          if (report.line.rfind("differs", 0) == 0) {
            log << "warning: the replay " << written.back().string()
                << " differs from the counted episode (outcome or trajectory): the episode is "
                   "not deterministic\n";
          }
        } else {
          const EpisodeTask& task = plan.tasks[report.item];
          log << "replay of " << task.scenario << " " << task.system << " seed " << task.seed
              << " failed: " << report.failure << "\n";
        }
      },
      pool);
  std::sort(written.begin(), written.end());
  rewriteCampaignReport(dir, plan, results);
  return written;
}

}  // namespace dmsnav::eval
