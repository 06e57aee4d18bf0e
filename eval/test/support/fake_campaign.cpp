#include "support/fake_campaign.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "dmsnav/core/random.hpp"

namespace dmsnav::eval::testing {

CampaignPlan makePlan(const std::string& suite, const std::vector<FakeCell>& cells, uint64_t seed) {
  nlohmann::json json;
  json["format"] = kCampaignFormat;
  json["suite"] = suite;
  json["seed"] = seed;
  json["skipped_systems"] = nlohmann::json::array();
  std::vector<std::string> systems;
  std::size_t variant = 0;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const FakeCell& cell = cells[i];
    if (i > 0 && cells[i - 1].scenario != cell.scenario) ++variant;
    if (std::find(systems.begin(), systems.end(), cell.system) == systems.end()) {
      systems.push_back(cell.system);
    }
    const bool varied = !cell.vary_label.empty();
    json["cells"].push_back(
        {{"scenario", cell.scenario},
         {"system", cell.system},
         {"runs", cell.runs},
         {"entry", varied ? 0 : variant},
         {"variant", varied ? variant : 0},
         {"base_name", varied ? std::string("peds") : cell.scenario},
         {"vary_paths",
          varied ? std::vector<std::string>{"pedestrians[*].speed"} : std::vector<std::string>{}},
         {"vary_labels",
          varied ? std::vector<std::string>{cell.vary_label} : std::vector<std::string>{}}});
  }
  json["systems"] = systems;
  return planFromJson(json, "test");
}

EpisodeFunction fakeEpisode(const FakeEpisodeOptions& options) {
  return [options](const EpisodeTask& task, const RunOptions& run_options) {
    if (options.sleep_us > 0) ::usleep(options.sleep_us);
    if (options.abort_seeds.count(task.seed)) std::abort();
    if (options.throw_seeds.count(task.seed)) throw std::runtime_error("fake episode threw");
    Rng rng(deriveSeed(task.seed, task.system == "std" ? 1 : 2));
    EpisodeRun run;
    EpisodeResult& result = run.result;
    result.scenario = task.scenario;
    result.system = task.system;
    result.seed = task.seed;
    const double u = rng.uniform();
    result.outcome = u < 0.6    ? Outcome::kSuccess
                     : u < 0.85 ? Outcome::kCollision
                                : Outcome::kTimeout;
    result.metrics.path_length = 8.0 + rng.uniform();
    result.metrics.shortest_path_length = 8.0;
    if (result.outcome == Outcome::kSuccess)
      result.metrics.time_to_goal = 30.0 + 10 * rng.uniform();
    result.metrics.min_pedestrian_distance = rng.uniform();
    result.metrics.wait_ran = rng.uniform() < 0.3;
    result.metrics.wall_time = 0.001 * static_cast<double>(::getpid() % 97);  // differs per run
    if (run_options.record_replay) {
      ReplayData replay;
      replay.title = task.scenario;
      replay.result = result;
      for (int i = 0; i < 20; ++i) {
        ReplayFrame frame;
        frame.t = 0.1 * i;
        frame.robot = Pose2D{1.0 + 0.1 * i, 2.5, 0.0};
        replay.frames.push_back(frame);
      }
      run.replay = replay;
    }
    return run;
  };
}

std::filesystem::path freshDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("dmsnav_eval_test_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::vector<std::string> normalisedResults(const std::filesystem::path& file) {
  std::vector<std::string> lines;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    nlohmann::json json = nlohmann::json::parse(line);
    json["metrics"]["wall_time"] = 0.0;
    lines.push_back(json.dump());
  }
  std::sort(lines.begin(), lines.end());
  return lines;
}

std::string summaryWithoutWallTime(const std::filesystem::path& dir) {
  nlohmann::json json = nlohmann::json::parse(readText(dir / "summary.json"));
  json.erase("wall_time");
  return json.dump(1);
}

}  // namespace dmsnav::eval::testing
