// `dmsnav run SCENARIO [--system S] [--seed N] [--json] [--out DIR] [--replay FILE.html]`.
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "arguments.hpp"
#include "cli.hpp"
#include "dmsnav/core/error.hpp"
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
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const auto file = dir / "result.json";
  std::ofstream os(file);
  if (ec || !os) throw InputError(dir.string(), 0, "--out", "a writable folder", "cannot write");
  os << eval::toJson(result).dump() << "\n";
}

}  // namespace

int runRunCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const Arguments a("run", args, {"--system", "--seed", "--out", "--replay"}, {"--json", "--help"});
  if (a.flag("--help")) {
    out << usageText();
    return kExitOk;
  }
  if (a.positionals().size() != 1) {
    a.fail("SCENARIO", "exactly one scenario file", std::to_string(a.positionals().size()));
  }
  const std::string system = a.value("--system").value_or(kDefaultSystem);
  const uint64_t seed = a.unsignedValue("--seed").value_or(kDefaultSeed);
  const auto replay_file = a.value("--replay");
#ifndef DMSNAV_HAVE_REPLAY_HTML
  if (replay_file) {
    a.fail("--replay", "no --replay (the HTML replay writer is not part of this build yet)");
  }
#endif
  const eval::Scenario scenario = eval::loadScenarioFile(a.positionals().front());
  eval::RunOptions options;
  options.record_replay = replay_file.has_value();
  const eval::EpisodeRun run = eval::runEpisode(scenario, system, seed, options);
  if (a.flag("--json")) {
    out << eval::toJson(run.result).dump() << "\n";
  } else {
    printSummary(run.result, out);
  }
  if (const auto dir = a.value("--out")) writeResult(*dir, run.result);
#ifdef DMSNAV_HAVE_REPLAY_HTML
  if (replay_file && run.replay) {
    eval::writeReplayHtml(*run.replay, *replay_file);
    err << "replay written to " << *replay_file << "\n";
  }
#else
  (void)err;
#endif
  return kExitOk;
}

}  // namespace dmsnav::app
