#include "dmsnav/core/command_line.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <set>

#include "dmsnav/core/error.hpp"
#include "dmsnav/core/random.hpp"

#ifndef DMSNAV_VERSION
#define DMSNAV_VERSION "unknown"
#endif

namespace dmsnav {

std::string versionText() { return std::string("dmsnav ") + DMSNAV_VERSION; }

void printError(std::ostream& err, const InputError& error) {
  err << "error: " << error.what() << "\n";
}

void printInternalError(std::ostream& err, const std::exception& error) {
  err << "internal error: " << error.what() << "\n";
}

struct CommandLine::Impl {
  std::string command;
  CLI::App app;
  std::string footer;
  // Every option's occurrences land here first; parse() checks counts, then fills the targets.
  std::map<std::string, std::vector<std::string>> values;
  std::map<std::string, std::optional<std::string>*> single;
  std::map<std::string, std::vector<std::string>*> repeated;
  std::map<std::string, int> flag_counts;
  std::map<std::string, bool*> flags;
  std::vector<std::string> positional_words;
  std::string positional_name;
  std::vector<std::string>* positional_target{nullptr};
  std::size_t positional_min{0};
  std::size_t positional_max{0};

  Impl(std::string c, const std::string& description) : command(std::move(c)), app(description) {}

  std::string knownOptions() const {
    std::string out;
    for (const auto& [name, target] : single) out += (out.empty() ? "" : ", ") + name;
    for (const auto& [name, target] : repeated) out += (out.empty() ? "" : ", ") + name;
    for (const auto& [name, target] : flags) out += (out.empty() ? "" : ", ") + name;
    return out + (out.empty() ? "" : ", ") + "--help, --version";
  }
  bool takesValue(const std::string& name) const {
    return single.count(name) != 0 || repeated.count(name) != 0;
  }
  bool isOption(const std::string& word) const {
    const std::string name = word.substr(0, word.find('='));
    return takesValue(name) || flags.count(name) != 0 || name == "--help" || name == "-h" ||
           name == "--version";
  }
};

CommandLine::CommandLine(std::string command, std::string synopsis, std::string description)
    : impl_(std::make_unique<Impl>(command, command + " " + synopsis + "\n" + description)) {
  CLI::App& app = impl_->app;
  app.name(impl_->command);  // CLI11 prints "Usage: <name> [OPTIONS] ..." under the description
  app.allow_extras(true);    // unknown words come back as remaining(): we word the error
  app.set_version_flag("--version", versionText(), "print the version and exit");
  app.set_help_flag("-h,--help", "print this help and exit");
}

CommandLine::~CommandLine() = default;

void CommandLine::option(const std::string& name, std::optional<std::string>& target,
                         const std::string& value_name, const std::string& help) {
  impl_->single[name] = &target;
  impl_->app.add_option(name, impl_->values[name], help)
      ->type_name(value_name)
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

void CommandLine::repeatable(const std::string& name, std::vector<std::string>& target,
                             const std::string& value_name, const std::string& help) {
  impl_->repeated[name] = &target;
  impl_->app.add_option(name, impl_->values[name], help + " (repeatable)")
      ->type_name(value_name)
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

void CommandLine::flag(const std::string& name, bool& target, const std::string& help) {
  impl_->flags[name] = &target;
  impl_->app.add_flag(name, impl_->flag_counts[name], help);
}

void CommandLine::positionals(const std::string& name, std::vector<std::string>& target,
                              std::size_t min, std::size_t max, const std::string& help) {
  impl_->positional_name = name;
  impl_->positional_target = &target;
  impl_->positional_min = min;
  impl_->positional_max = max;
  impl_->app.add_option(name, impl_->positional_words, help)->type_name("");
}

void CommandLine::footer(const std::string& text) {
  impl_->footer = text;
  impl_->app.footer(text);
}

std::string CommandLine::help() const { return impl_->app.help(); }

void CommandLine::fail(const std::string& field, const std::string& expected,
                       const std::string& found) const {
  throw InputError(impl_->command, 0, field, expected, found);
}

bool CommandLine::parse(const std::vector<std::string>& args, std::ostream& out) {
  Impl& d = *impl_;
  // What CLI11 would accept but we do not: `--flag=value`, an option whose value is another
  // option (`--seed --json` would read "--json" as the seed), an option at the end.
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& word = args[i];
    if (word == "--") break;
    const std::string name = word.substr(0, word.find('='));
    if (d.flags.count(name) != 0 && name != word) {
      fail(name, "no value (it is a flag)", "'" + word + "'");
    }
    if (d.takesValue(word)) {
      if (i + 1 >= args.size()) fail(word, "a value after it", "nothing");
      if (d.isOption(args[i + 1])) fail(word, "a value after it", "the option " + args[i + 1]);
      ++i;
    } else if (d.takesValue(name) && word.size() == name.size() + 1) {
      fail(name, "a value after '='", "nothing");
    }
  }
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  try {
    d.app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    out << help();
    return false;
  } catch (const CLI::CallForVersion&) {
    out << versionText() << "\n";
    return false;
  } catch (const CLI::ParseError& e) {
    // Left after the checks above: CLI11's own wording, still in our format.
    fail("arguments", "options as `" + d.command + " --help` lists them", e.what());
  }
  for (const std::string& word : d.app.remaining()) {
    if (word == "--") continue;
    if (word.size() > 1 && word[0] == '-') {
      fail(word, "a known option (" + d.knownOptions() + ")", "unknown option '" + word + "'");
    }
    d.positional_words.push_back(word);
  }
  for (const auto& [name, target] : d.single) {
    const std::vector<std::string>& seen = d.values[name];
    if (seen.size() > 1) {
      fail(name, "at most once", std::to_string(seen.size()) + " times");
    }
    if (!seen.empty()) *target = seen.front();
  }
  for (const auto& [name, target] : d.repeated) *target = d.values[name];
  for (const auto& [name, target] : d.flags) {
    const int count = d.flag_counts[name];
    if (count > 1) fail(name, "at most once", std::to_string(count) + " times");
    *target = count == 1;
  }
  const std::size_t n = d.positional_words.size();
  if (d.positional_target == nullptr && n > 0) {
    fail("'" + d.positional_words.front() + "'",
         "no positional argument (" + d.knownOptions() + ")",
         "'" + d.positional_words.front() + "'");
  }
  if (d.positional_target != nullptr) {
    const auto count_text = [](std::size_t k) {
      return k == 0 ? std::string("nothing") : std::to_string(k);
    };
    if (n < d.positional_min) {
      fail(d.positional_name,
           d.positional_min == 1 && d.positional_max == 1
               ? std::string("one")
               : "at least " + std::to_string(d.positional_min),
           count_text(n));
    }
    if (d.positional_max != 0 && n > d.positional_max) {
      fail(d.positional_name,
           d.positional_max == 1 ? std::string("one")
                                 : "at most " + std::to_string(d.positional_max),
           std::to_string(n) + ": '" + d.positional_words[d.positional_max] + "' is one too many");
    }
    *d.positional_target = d.positional_words;
  }
  return true;
}

int64_t CommandLine::integer(const std::string& option, const std::string& text, int64_t min,
                             int64_t max) const {
  int64_t value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  const std::string range = "an integer from " + std::to_string(min) + " to " + std::to_string(max);
  if (text.empty() || ec != std::errc() || ptr != end) fail(option, range, "'" + text + "'");
  if (value < min || value > max) fail(option, range, text);
  return value;
}

uint64_t CommandLine::seed(const std::string& option, const std::string& text) const {
  const std::optional<uint64_t> value = parseSeed(text);
  if (!value) fail(option, kSeedExpectation, "'" + text + "'");
  return *value;
}

double CommandLine::positiveSeconds(const std::string& option, const std::string& text) const {
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value) || value <= 0.0) {
    fail(option, "a number of seconds above 0", "'" + text + "'");
  }
  return value;
}

std::vector<std::string> CommandLine::list(const std::string& option,
                                           const std::string& text) const {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    if (item.empty()) fail(option, "a comma-separated list of names", "'" + text + "'");
    out.push_back(item);
    start = comma + 1;
  }
  return out;
}

}  // namespace dmsnav
