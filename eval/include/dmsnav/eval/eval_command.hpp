#pragma once
/// The `dmsnav eval` and `dmsnav merge` commands (SPEC 11); apps/ dispatches to these.
///
///   dmsnav eval [SUITE|thesis|table7|table9] [--runs N] [--systems std,dms] [--jobs J]
///               [--seed S] [--out DIR] [--shard I/N|auto] [--resume] [--replay failures|all|N]
///   dmsnav merge DIR... [--out DIR]
///
/// Exit codes: 0 ran (whatever the outcomes), 2 bad input (the message names the file, line or
/// option), 1 internal error.

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "dmsnav/eval/campaign.hpp"
#include "dmsnav/eval/shard.hpp"

namespace dmsnav::eval {

/// What the commands take from the process; tests replace parts of it.
struct CommandEnvironment {
  EnvLookup env{processEnvironment()};
  bool progress_tty{false};            ///< stderr is a terminal
  std::filesystem::path executable{};  ///< the running dmsnav (finds the built-in suites)
  EpisodeFunction episode{defaultEpisodeFunction()};
  std::vector<std::string> known_systems{};  ///< empty: knownSystems()
  /// Built-in suites folder; empty: found by findSuitesDir.
  std::filesystem::path suites_dir{};
};

/// The process's environment: isatty(stderr), /proc/self/exe, runEpisode, knownSystems().
CommandEnvironment processCommandEnvironment();

/// `args` are the words after `eval` / `merge`. Progress goes to `err`, the closing summary
/// (where the report and replays are) to `out`.
int runEvalCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int runEvalCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err,
                   const CommandEnvironment& environment);
int runMergeCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// The project's suites/ folder for `thesis`, `table7`, `table9`, in order:
/// $DMSNAV_DATA_DIR/suites; <exe dir>/../share/dmsnav/suites (an install); suites/ in the
/// executable's folder or any of its parents up to six levels (a build tree inside the source tree,
/// e.g. build/release/apps/); the source tree compiled in as DMSNAV_EVAL_SOURCE_DIR. Nothing when
/// none holds thesis.yaml.
std::optional<std::filesystem::path> findSuitesDir(const std::filesystem::path& executable,
                                                   const EnvLookup& env);

/// The built-in suite names.
bool isBuiltinSuite(const std::string& name);

}  // namespace dmsnav::eval
