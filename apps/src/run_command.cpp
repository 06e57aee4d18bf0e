// `dmsnav run SCENARIO [--system S] [--seed N] [--set PATH=VALUE]... [--json] [--out DIR]
//  [--replay FILE.html] [--wall-limit S]`.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "cli.hpp"
#include "dmsnav/core/command_line.hpp"
#include "dmsnav/core/error.hpp"
#include "dmsnav/core/output_path.hpp"
#include "dmsnav/eval/result_json.hpp"
#include "dmsnav/eval/runner.hpp"
#include "dmsnav/eval/scenario.hpp"

#if __has_include("dmsnav/eval/replay_html.hpp")
#include "dmsnav/eval/replay_html.hpp"
#define DMSNAV_HAVE_REPLAY_HTML 1
#endif

namespace dmsnav::app {
namespace {

/// SPEC 11 names std first; `none` is for sensor and fault tests.
constexpr const char* kDefaultSystem = "std";
constexpr uint64_t kDefaultSeed = 1;

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

std::string fixed(double value, int digits) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << value;
  return os.str();
}

void printSummary(const eval::EpisodeResult& r, std::ostream& out) {
  const auto& m = r.metrics;
  out << r.scenario << " (" << r.system << ", seed " << r.seed << "): " << outcomeName(r.outcome)
      << " after " << fixed(m.sim_time, 2) << " s simulated (" << fixed(m.wall_time, 3)
      << " s wall)\n";
  out << "  time to goal " << (m.time_to_goal ? fixed(*m.time_to_goal, 2) + " s" : std::string("-"))
      << ", path " << fixed(m.path_length, 2) << " m";
  if (m.shortest_path_length) out << " (shortest " << fixed(*m.shortest_path_length, 2) << " m)";
  out << ", collisions " << m.collisions << ", battery " << fixed(m.battery_end, 1) << " %\n";
  if (m.min_pedestrian_distance) {
    out << "  min pedestrian distance " << fixed(*m.min_pedestrian_distance, 2) << " m\n";
  }
  out << "  recoveries:";
  for (const auto& [name, count] : m.recoveries) out << " " << name << " " << count;
  out << "\n  expectations:";
  for (const auto& [name, held] : r.expectations) out << " " << name << (held ? " ok" : " FAILED");
  out << "\n  events: " << r.events.size() << "\n";
}

void writeResult(const std::filesystem::path& dir, const eval::EpisodeResult& result) {
  const auto file = dir / "result.json";
  std::ofstream os(file);
  os << eval::toJson(result).dump() << "\n";
  if (!os) throw InputError(file.string(), 0, "--out", "a file dmsnav can write", "a failed write");
}

/// A progress line on a terminal once an episode has taken a few seconds of wall time: simulated
/// time of the limit, the real-time factor and the wall time so far, redrawn in place.
class ProgressLine {
 public:
  ProgressLine(std::ostream& err, bool enabled) : err_(err), enabled_(enabled) {}
  ~ProgressLine() { finish(); }
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;
  /// Clears the line (the summary or JSON follows on a clean line).
  void finish() {
    if (drawn_) err_ << "\r\033[K" << std::flush;
    drawn_ = false;
    enabled_ = false;
  }
  void update(double sim, double limit) {
    if (!enabled_) return;
    const double wall = std::chrono::duration<double>(Clock::now() - start_).count();
    if (wall < kQuietSeconds || wall - last_ < kRedrawSeconds) return;
    last_ = wall;
    drawn_ = true;
    err_ << "\r\033[Krun: " << fixed(sim, 0) << " of " << fixed(limit, 0) << " s simulated, "
         << fixed(sim / wall, 1) << "x real time, " << fixed(wall, 0) << " s wall" << std::flush;
  }

 private:
  using Clock = std::chrono::steady_clock;
  static constexpr double kQuietSeconds = 3.0;
  static constexpr double kRedrawSeconds = 0.5;
  std::ostream& err_;
  bool enabled_;
  bool drawn_{false};
  double last_{0.0};
  Clock::time_point start_{Clock::now()};
};

}  // namespace

int runRunCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CommandLine cli("dmsnav run", "SCENARIO [options]",
                  "Runs one seeded episode of SCENARIO and prints a summary (or its JSON).");
  std::vector<std::string> scenario_file;
  std::optional<std::string> system_text, seed_text, out_dir, replay_file, wall_limit_text;
  std::vector<std::string> sets;
  bool json = false;
  cli.positionals("SCENARIO", scenario_file, 1, 1, "the scenario YAML file");
  cli.option("--system", system_text, "NAME",
             "the system: " + joined(eval::knownSystems()) + " (default std)");
  cli.option("--seed", seed_text, "N", "the episode seed, 0 to 2^53-1 (default 1)");
  cli.repeatable("--set", sets, "PATH=VALUE",
                 "change the scenario before it loads, as a suite's vary does "
                 "(pedestrians[*].speed=0.75)");
  cli.flag("--json", json, "print the episode JSON (SPEC 11.1) on one line");
  cli.option("--out", out_dir, "DIR", "also write DIR/result.json");
  cli.option("--replay", replay_file, "FILE.html", "record the episode and write an HTML replay");
  cli.option("--wall-limit", wall_limit_text, "SECONDS",
             "stop the episode after this much wall time (its outcome is then error)");
  cli.footer(
      "Exit codes: 0 the episode ran (whatever its outcome), 2 bad input, 1 internal error.\n"
      "Example: dmsnav run scenarios/dynamic_world/peds_1.0.yaml --system dms --seed 7 --json");
  if (!cli.parse(args, out)) return kExitOk;

  const std::string system = system_text.value_or(kDefaultSystem);
  const uint64_t seed = seed_text ? cli.seed("--seed", *seed_text) : kDefaultSeed;
  const double wall_limit =
      wall_limit_text ? cli.positiveSeconds("--wall-limit", *wall_limit_text) : 0.0;
#ifndef DMSNAV_HAVE_REPLAY_HTML
  if (replay_file) {
    cli.fail("--replay", "no --replay (the HTML replay writer is not part of this build yet)");
  }
#endif
  std::vector<eval::ScenarioOverride> overrides;
  for (const std::string& text : sets) overrides.push_back(eval::parseScenarioOverride(text));
  const eval::Scenario scenario = eval::loadScenarioFile(scenario_file.front(), overrides);
  const std::vector<std::string> systems = eval::knownSystems();
  if (std::find(systems.begin(), systems.end(), system) == systems.end()) {
    cli.fail("--system", "one of " + joined(systems), "'" + system + "'");
  }
  // Where the results go is checked before the episode runs, not after it.
  if (out_dir) requireWritableFolder(*out_dir, "--out");
  if (replay_file) requireWritableFile(*replay_file, "--replay");

  ProgressLine progress(err, &err == &std::cerr && ::isatty(STDERR_FILENO) == 1);
  eval::RunOptions options;
  options.record_replay = replay_file.has_value();
  options.wall_limit = wall_limit;
  options.on_progress = [&progress](double sim, double limit) { progress.update(sim, limit); };
  const eval::EpisodeRun run = eval::runEpisode(scenario, system, seed, options);
  progress.finish();
  if (json) {
    out << eval::toJson(run.result).dump() << "\n";
  } else {
    printSummary(run.result, out);
  }
  if (out_dir) writeResult(*out_dir, run.result);
#ifdef DMSNAV_HAVE_REPLAY_HTML
  if (replay_file && run.replay) {
    eval::writeReplayHtml(*run.replay, *replay_file);
    err << "replay written to " << *replay_file << "\n";
  }
#endif
  return kExitOk;
}

}  // namespace dmsnav::app
