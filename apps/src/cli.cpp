#include "cli.hpp"

#include <exception>

#include "dmsnav/core/command_line.hpp"
#include "dmsnav/core/error.hpp"

#if __has_include("dmsnav/eval/eval_command.hpp")
#include "dmsnav/eval/eval_command.hpp"
#define DMSNAV_HAVE_EVAL_COMMAND 1
#endif

namespace dmsnav::app {
namespace {

[[maybe_unused]] int notAvailable(const std::string& command, std::ostream& err) {
  err << "error: 'dmsnav " << command << "' is not available yet in this build\n";
  return kExitInternal;
}

int dispatch(const std::string& command, const std::vector<std::string>& rest, std::ostream& out,
             std::ostream& err) {
  if (command == "run") return runRunCommand(rest, out, err);
  if (command == "validate") return runValidateCommand(rest, out, err);
  if (command == "bt") return runBtSubcommand(rest, out, err);
#ifdef DMSNAV_HAVE_EVAL_COMMAND
  if (command == "eval") return eval::runEvalCommand(rest, out, err);
  if (command == "merge") return eval::runMergeCommand(rest, out, err);
#else
  if (command == "eval" || command == "merge") return notAvailable(command, err);
#endif
  printError(err,
             InputError("dmsnav", 0, "command", "run, eval, merge, validate or bt (dmsnav --help)",
                        "'" + command + "'"));
  return kExitBadInput;
}

}  // namespace

std::string usageText() {
  return "usage: dmsnav <command> [options]\n"
         "\n"
         "  run SCENARIO [--system none|std|dms] [--seed N] [--set PATH=VALUE]... [--json]\n"
         "      [--out DIR] [--replay FILE.html] [--wall-limit S]\n"
         "      run one episode; prints a summary, or the episode JSON with --json\n"
         "  eval [SUITE|thesis|table7|table9] [--runs N] [--systems std,dms] [--jobs J]\n"
         "       [--seed S] [--out DIR] [--shard I/N|auto] [--resume] [--replay failures|all|N]\n"
         "      run a campaign of seeded episodes and write results.jsonl, summary.json, "
         "report.md\n"
         "  merge DIR...          combine sharded campaign outputs into one report\n"
         "  validate FILE...      check scenario, suite, map YAML, tree XML or Nav2 params files\n"
         "  bt models|validate|print TREE.xml   inspect behavior trees\n"
         "  --help                this text (and `dmsnav <command> --help` for each command)\n"
         "  --version             the version\n"
         "\n"
         "Options take `--name value` or `--name=value`; giving one twice is an error.\n"
         "Exit codes: 0 ran (whatever the outcomes), 2 bad input, 1 internal error.\n";
}

int runCli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  if (args.empty()) {
    printError(err, InputError("dmsnav", 0, "command",
                               "run, eval, merge, validate or bt (dmsnav --help)", "nothing"));
    return kExitBadInput;
  }
  const std::string& command = args.front();
  if (command == "--help" || command == "-h" || command == "help") {
    out << usageText();
    return kExitOk;
  }
  if (command == "--version") {
    out << versionText() << "\n";
    return kExitOk;
  }
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  try {
    return dispatch(command, rest, out, err);
  } catch (const InputError& e) {
    printError(err, e);
    return kExitBadInput;
  } catch (const std::exception& e) {
    printInternalError(err, e);
    return kExitInternal;
  }
}

}  // namespace dmsnav::app
