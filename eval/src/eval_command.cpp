#include "dmsnav/eval/eval_command.hpp"

#include <unistd.h>

#include <charconv>
#include <cstdio>
#include <sstream>

#include "dmsnav/core/error.hpp"
#include "dmsnav/eval/merge.hpp"
#include "dmsnav/eval/runner.hpp"
#include "dmsnav/eval/suite.hpp"

namespace dmsnav::eval {
namespace {

struct EvalArgs {
  std::string suite{"thesis"};
  PlanOptions plan{};
  int jobs{0};
  std::optional<std::filesystem::path> out{};
  std::string shard{};
  bool resume{false};
  std::optional<std::string> replay{};
};

[[noreturn]] void badOption(const std::string& option, const std::string& expected,
                            const std::string& found) {
  throw InputError("command line", 0, option, expected, found);
}

/// Any uint64 (campaign seeds span the whole range).
uint64_t seedValue(const std::string& option, const std::string& text) {
  uint64_t out = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, out);
  if (text.empty() || ec != std::errc() || ptr != end) {
    badOption(option, "a non-negative integer below 2^64", text);
  }
  return out;
}

long long positive(const std::string& option, const std::string& text, long long max) {
  if (text.empty() || text.size() > 18 ||
      text.find_first_not_of("0123456789") != std::string::npos) {
    badOption(option, "a non-negative integer", text);
  }
  const long long value = std::stoll(text);
  if (value > max) badOption(option, "at most " + std::to_string(max), text);
  return value;
}

std::vector<std::string> splitList(const std::string& option, const std::string& text) {
  std::vector<std::string> out;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    if (item.empty()) badOption(option, "a comma-separated list of names", text);
    out.push_back(item);
  }
  if (out.empty()) badOption(option, "a comma-separated list of names", text);
  return out;
}

EvalArgs parseEvalArgs(const std::vector<std::string>& args) {
  EvalArgs parsed;
  bool suite_given = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) badOption(arg, "a value after " + arg, "the end of the line");
      return args[++i];
    };
    if (arg == "--runs") {
      const long long runs = positive(arg, value(), 100'000'000);
      if (runs == 0) badOption(arg, "at least 1", "0");
      parsed.plan.runs = static_cast<int>(runs);
    } else if (arg == "--systems") {
      parsed.plan.systems = splitList(arg, value());
    } else if (arg == "--jobs") {
      parsed.jobs = static_cast<int>(positive(arg, value(), 4096));
    } else if (arg == "--seed") {
      parsed.plan.seed = seedValue(arg, value());
    } else if (arg == "--out") {
      parsed.out = value();
    } else if (arg == "--shard") {
      parsed.shard = value();
    } else if (arg == "--resume") {
      parsed.resume = true;
    } else if (arg == "--replay") {
      parsed.replay = value();
    } else if (arg.rfind("--", 0) == 0) {
      badOption(arg, "one of --runs --systems --jobs --seed --out --shard --resume --replay", arg);
    } else if (suite_given) {
      badOption(arg, "one suite", "a second one: " + arg);
    } else {
      parsed.suite = arg;
      suite_given = true;
    }
  }
  return parsed;
}

std::filesystem::path suitePath(const std::string& suite, const CommandEnvironment& environment) {
  if (!isBuiltinSuite(suite)) return suite;
  std::filesystem::path dir = environment.suites_dir;
  if (dir.empty()) {
    const auto found = findSuitesDir(environment.executable, environment.env);
    if (!found) {
      throw InputError(suite, 0, "", "the shipped suites/ folder (set DMSNAV_DATA_DIR)",
                       "none beside " + environment.executable.string());
    }
    dir = *found;
  }
  return dir / (suite + ".yaml");
}

std::string fixed(double value, int digits) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

void printClosing(std::ostream& out, const CampaignPlan& plan, const CampaignRun& run,
                  const std::filesystem::path& dir,
                  const std::vector<std::filesystem::path>& replays) {
  const double rate = run.wall_time > 0.0 ? static_cast<double>(run.ran) / run.wall_time : 0.0;
  out << "dmsnav eval " << plan.suite << ": " << run.ran << " episodes run";
  if (run.resumed > 0) out << ", " << run.resumed << " kept from before";
  out << " in " << fixed(run.wall_time, 1) << " s (" << fixed(rate, 1) << " episodes/s)\n";
  for (const SkippedSystem& skipped : plan.skipped) {
    out << "  skipped system " << skipped.name << ": " << skipped.reason << "\n";
  }
  out << "  report:  " << (dir / "report.md").string() << "\n"
      << "  results: " << (dir / "results.jsonl").string() << "\n";
  if (!replays.empty()) {
    out << "  replays: " << replays.size() << " in " << (dir / "replays").string() << ", e.g. "
        << replays.front().string() << "\n";
  }
}

int evalMain(const std::vector<std::string>& args, std::ostream& out, std::ostream& err,
             const CommandEnvironment& environment) {
  EvalArgs parsed = parseEvalArgs(args);
  parsed.plan.known_systems =
      environment.known_systems.empty() ? knownSystems() : environment.known_systems;
  const Shard shard = parsed.shard.empty() ? Shard{} : parseShard(parsed.shard, environment.env);
  const ReplaySelection replay =
      parsed.replay ? parseReplaySelection(*parsed.replay) : ReplaySelection{};
  const Suite suite = loadSuiteFile(suitePath(parsed.suite, environment));
  const CampaignPlan plan = buildPlan(suite, parsed.plan);
  if (plan.tasks.empty()) {
    throw InputError(suite.file.string(), 0, "systems", "at least one system this build can run",
                     "none");
  }
  CampaignOptions options;
  options.jobs = parsed.jobs;
  options.out_dir = parsed.out.value_or(std::filesystem::path("results") / plan.suite);
  options.shard = shard;
  options.resume = parsed.resume;
  options.progress.stream = &err;
  options.progress.tty = environment.progress_tty;
  if (!parsed.resume && std::filesystem::exists(options.out_dir / "results.jsonl")) {
    err << "note: starting " << (options.out_dir / "results.jsonl").string()
        << " afresh (pass --resume to keep its episodes)\n";
  }
  const CampaignRun run = runCampaign(plan, environment.episode, options);
  const std::vector<std::filesystem::path> replays = writeReplays(
      plan, run.results, replay, environment.episode, options.out_dir, parsed.jobs, err);
  printClosing(out, plan, run, options.out_dir, replays);
  return 0;
}

int mergeMain(const std::vector<std::string>& args, std::ostream& out) {
  std::vector<std::filesystem::path> dirs;
  std::filesystem::path out_dir = "merged";
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--out") {
      if (i + 1 >= args.size()) badOption("--out", "a folder after --out", "the end of the line");
      out_dir = args[++i];
    } else if (args[i].rfind("--", 0) == 0) {
      badOption(args[i], "campaign folders and --out DIR", args[i]);
    } else {
      dirs.emplace_back(args[i]);
    }
  }
  const MergedCampaign merged = mergeCampaigns(dirs);
  writeMergedCampaign(merged, out_dir);
  out << "dmsnav merge: " << merged.results.size() << " of " << merged.plan.tasks.size()
      << " episodes from " << dirs.size() << " folders";
  if (merged.duplicates > 0) out << " (" << merged.duplicates << " duplicates dropped)";
  out << "\n  report:  " << (out_dir / "report.md").string() << "\n";
  return 0;
}

template <typename Body>
int guarded(std::ostream& err, const char* command, Body body) {
  try {
    return body();
  } catch (const InputError& e) {
    err << "dmsnav " << command << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "dmsnav " << command << ": internal error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

CommandEnvironment processCommandEnvironment() {
  CommandEnvironment environment;
  environment.progress_tty = ::isatty(STDERR_FILENO) == 1;
  std::error_code ec;
  environment.executable = std::filesystem::read_symlink("/proc/self/exe", ec);
  return environment;
}

int runEvalCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  return runEvalCommand(args, out, err, processCommandEnvironment());
}

int runEvalCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err,
                   const CommandEnvironment& environment) {
  return guarded(err, "eval", [&] { return evalMain(args, out, err, environment); });
}

int runMergeCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  return guarded(err, "merge", [&] { return mergeMain(args, out); });
}

}  // namespace dmsnav::eval
