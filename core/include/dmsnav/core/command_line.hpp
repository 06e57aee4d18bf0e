#pragma once
/// One subcommand's command line, parsed by CLI11 (Debian's libcli11-dev) and reported in the
/// project's one error format: every mistake is an InputError whose "file" is the command
/// (`dmsnav run: --seed: expected ..., got ...`), so `run`, `eval`, `merge`, `validate` and `bt`
/// cannot differ. Every command gets `--help`, `--version` and `--name=value`; an option or flag
/// given twice is an error (a script that sets `--seed` twice has a bug, and "the last one wins"
/// would hide it); a flag takes no `=value`.
///
/// Options are read as text and converted by the typed helpers below, so a bad value says what
/// was expected in words. CLI11 stays behind this header (it is heavy to compile).

#include <cstdint>
#include <exception>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace dmsnav {

class InputError;

/// The project's version, as `dmsnav --version` prints it.
std::string versionText();

/// The one way every command prints a failure, whatever the subcommand: `error: <message>` for
/// bad input (exit 2) and `internal error: <message>` for anything else (exit 1).
void printError(std::ostream& err, const InputError& error);
void printInternalError(std::ostream& err, const std::exception& error);

class CommandLine {
 public:
  /// `command` is how errors and help name it ("dmsnav run"); `synopsis` is the usage line's
  /// tail ("SCENARIO [options]"); `description` opens the help.
  CommandLine(std::string command, std::string synopsis, std::string description);
  ~CommandLine();
  CommandLine(const CommandLine&) = delete;
  CommandLine& operator=(const CommandLine&) = delete;

  /// `--name VALUE` (or `--name=VALUE`), at most once.
  void option(const std::string& name, std::optional<std::string>& target,
              const std::string& value_name, const std::string& help);
  /// `--name VALUE`, any number of times, in order.
  void repeatable(const std::string& name, std::vector<std::string>& target,
                  const std::string& value_name, const std::string& help);
  /// `--name`, at most once, no value.
  void flag(const std::string& name, bool& target, const std::string& help);
  /// Positional words: between `min` and `max` of them (`max` 0: no limit).
  void positionals(const std::string& name, std::vector<std::string>& target, std::size_t min,
                   std::size_t max, const std::string& help);
  /// Text appended to the help (examples, defaults, exit codes).
  void footer(const std::string& text);

  /// Parses `args` (the words after the command). Returns false when it printed the help or
  /// the version to `out` (the caller exits 0); throws InputError on a mistake.
  bool parse(const std::vector<std::string>& args, std::ostream& out);

  std::string help() const;

  /// InputError("dmsnav <command>", 0, field, expected, found).
  [[noreturn]] void fail(const std::string& field, const std::string& expected,
                         const std::string& found = {}) const;

  // Typed values of an option's text; a bad one fails naming the option.
  /// An integer in [min, max].
  int64_t integer(const std::string& option, const std::string& text, int64_t min,
                  int64_t max) const;
  /// A seed: an integer in [0, kMaxSeed] (core/random.hpp: exact in every JSON reader).
  uint64_t seed(const std::string& option, const std::string& text) const;
  /// A finite number of seconds > 0.
  double positiveSeconds(const std::string& option, const std::string& text) const;
  /// `a,b,c` with no empty item.
  std::vector<std::string> list(const std::string& option, const std::string& text) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dmsnav
