#pragma once
// A tiny strict option parser for the subcommands: `--name value`, `--flag`, positionals.
// Unknown options and missing values are InputError naming the command and the option.

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace dmsnav::app {

class Arguments {
 public:
  /// `with_value` options take the next word; `flags` take none.
  Arguments(std::string command, const std::vector<std::string>& args,
            std::set<std::string> with_value, std::set<std::string> flags);

  bool flag(const std::string& name) const { return flags_seen_.count(name) != 0; }
  std::optional<std::string> value(const std::string& name) const;
  /// A non-negative integer option.
  std::optional<uint64_t> unsignedValue(const std::string& name) const;
  const std::vector<std::string>& positionals() const { return positionals_; }
  /// InputError "dmsnav <command>: <field>: expected ..., got ...".
  [[noreturn]] void fail(const std::string& field, const std::string& expected,
                         const std::string& found = {}) const;

 private:
  std::string command_;
  std::vector<std::pair<std::string, std::string>> values_;
  std::set<std::string> flags_seen_;
  std::vector<std::string> positionals_;
};

}  // namespace dmsnav::app
