// `dmsnav validate FILE...`: every file is checked by the loader its layer uses.
#include <exception>

#include "bt_support.hpp"
#include "cli.hpp"
#include "dmsnav/core/command_line.hpp"
#include "dmsnav/core/error.hpp"
#include "dmsnav/core/map_io.hpp"
#include "dmsnav/eval/runner.hpp"
#include "dmsnav/eval/scenario.hpp"
#include "dmsnav/eval/system_registry.hpp"
#include "file_kind.hpp"

#if __has_include("dmsnav/eval/suite.hpp")
#include "dmsnav/eval/campaign_plan.hpp"
#include "dmsnav/eval/suite.hpp"
#define DMSNAV_HAVE_SUITE 1
#endif
#if __has_include("dmsnav/nav/nav_params.hpp")
#include "dmsnav/nav/nav_params.hpp"
#define DMSNAV_HAVE_NAV_PARAMS 1
#endif

namespace dmsnav::app {
namespace {

// What a run builds, short of stepping time: params and tree files as every system loads them,
// then the episode itself (random poses, simulator, each system with its plugins and trees).
void checkScenario(const eval::Scenario& s) {
#ifdef DMSNAV_HAVE_NAV_PARAMS
  if (!s.params_file.empty()) eval::SystemRegistry::withBuiltins().checkParamsFile(s.params_file);
#endif
  if (!s.tree_file.empty()) validateTreeFile(s.tree_file);
  eval::checkEpisodeBuilds(s);
}

// Returns a note for the "ok" line (e.g. unsupported keys), or throws InputError.
std::string validateOne(const std::filesystem::path& file, FileKind kind) {
  switch (kind) {
    case FileKind::kScenario: {
      const eval::Scenario s = eval::loadScenarioFile(file);
      checkScenario(s);
      return "'" + s.name + "'";
    }
    case FileKind::kSuite:
#ifdef DMSNAV_HAVE_SUITE
    {
      const eval::Suite suite = eval::loadSuiteFile(file);
      eval::PlanOptions plan_options;  // systems are checked as `eval` checks them
      plan_options.known_systems = eval::knownSystems();
      eval::buildPlan(suite, plan_options);
      std::size_t cells = 0;
      for (const eval::SuiteEntry& entry : suite.entries) {
        for (const eval::SuiteVariant& variant : entry.variants) {
          try {
            checkScenario(variant.scenario);
          } catch (const InputError& e) {
            // The scenario's own message, and the suite line that asked for it.
            throw InputError(e.file(), e.line(), e.field(),
                             e.expected() + " (suite " + file.string() + ":" +
                                 std::to_string(entry.line) + ", cell " + variant.name + ")",
                             e.found());
          }
          ++cells;
        }
      }
      return "'" + suite.name + "', " + std::to_string(cells) + " cells";
    }
#else
      throw InputError(file.string(), 0, "", "a file kind this build can validate",
                       "a suite (suite files are not supported by this build yet)");
#endif
    case FileKind::kMap: {
      const auto map = loadMap(file);
      return std::to_string(map.info.width) + " x " + std::to_string(map.info.height) + " cells";
    }
    case FileKind::kTree:
      validateTreeFile(file);
      return {};
    case FileKind::kParams: {
#ifdef DMSNAV_HAVE_NAV_PARAMS
      // Loaded as every system loads it: Nav2's keys, each system's plugins and sections.
      const std::vector<std::string> unsupported =
          eval::SystemRegistry::withBuiltins().checkParamsFile(file);
      if (unsupported.empty()) return {};
      std::string note = std::to_string(unsupported.size()) + " key(s) not supported:";
      for (const auto& key : unsupported) note += " " + key;
      return note;
#else
      throw InputError(file.string(), 0, "", "a file kind this build can validate",
                       "Nav2 parameters (the nav layer's loader is not part of this build yet)");
#endif
    }
  }
  return {};
}

}  // namespace

int runValidateCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CommandLine cli("dmsnav validate", "FILE...",
                  "Checks each file as a run loads it: scenario (with its map, params and tree), "
                  "suite (with its scenarios), map YAML, tree XML, Nav2 params YAML.");
  std::vector<std::string> files;
  cli.positionals("FILE", files, 1, 0, "files to check; every file is checked");
  cli.footer("Exit codes: 0 every file is fine, 2 one or more is not.");
  if (!cli.parse(args, out)) return kExitOk;
  int bad = 0;
  for (const auto& arg : files) {
    try {
      const FileKind kind = detectFileKind(arg);
      const std::string note = validateOne(arg, kind);
      out << arg << ": ok (" << fileKindName(kind) << (note.empty() ? "" : ", " + note) << ")\n";
    } catch (const InputError& e) {
      printError(err, e);
      ++bad;
    }
  }
  return bad == 0 ? kExitOk : kExitBadInput;
}

}  // namespace dmsnav::app
