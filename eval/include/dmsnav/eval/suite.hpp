#pragma once
/// Suite files (SPEC 4): which scenarios to run, how often, with which systems and seeds, and the
/// sweeps (`vary:`) that turn one scenario file into one variant per value.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "dmsnav/core/yaml.hpp"
#include "dmsnav/eval/scenario.hpp"

namespace dmsnav::eval {

/// One `vary:` key and its values, e.g. `pedestrians[*].speed: [0.5, 0.75, 1.0]`.
struct VaryAxis {
  std::string path{};                 ///< a scenario field path; `[*]` means every item
  std::vector<YAML::Node> values{};   ///< the values as written in the suite
  std::vector<std::string> labels{};  ///< each value's text as used in variant names ("0.75")
  int line{0};                        ///< the key's line in the suite file
};

/// One variant of an entry: the scenario file with the chosen value of every axis applied.
struct SuiteVariant {
  std::string name{};                 ///< `<scenario name>_<label>[_<label>...]`
  std::vector<std::size_t> choice{};  ///< per axis, the index of its value
  Scenario scenario{};
};

struct SuiteEntry {
  std::filesystem::path file{};  ///< absolute scenario file
  int line{0};                   ///< the entry's line in the suite file
  int runs{0};                   ///< per variant and system
  std::vector<VaryAxis> vary{};  ///< empty: one variant, the scenario as written
  std::string base_name{};       ///< the scenario's own `name`
  std::vector<SuiteVariant> variants{};
};

struct Suite {
  std::string name{};
  std::filesystem::path file{};
  /// Systems as the suite names them (`systems:`), or empty when the suite leaves it to the
  /// default (every system this build knows except `none`).
  std::vector<std::string> systems{};
  int systems_line{0};
  uint64_t seed{1};
  std::vector<SuiteEntry> entries{};
};

/// Loads a suite and every scenario it names (each variant through loadScenarioFile(file,
/// overrides), the loader of `dmsnav run --set`, with its `vary` values). InputError with file,
/// line and field on bad input: unknown keys, a missing scenario file (the line of its `file:`),
/// a `vary` path that names nothing or a value the scenario rejects (the line of the `vary` key,
/// and the scenario field), two variants with the same name, a `seed` of 2^53 or more.
/// The file may write `vary: {pedestrians[*].speed: [...]}` as SPEC 4 does (strictly YAML needs
/// the bracketed key quoted inside braces; the loader quotes it).
Suite loadSuiteFile(const std::filesystem::path& file);
Suite loadSuiteYaml(const YamlNode& root, const std::filesystem::path& file);

/// Writes `value` at `path` (e.g. `pedestrians[*].speed`, `robot.start`, `faults[0].at.time`) in a
/// scenario document. Intermediate fields must exist; the last key may be new (the scenario
/// loader then judges it). InputError naming `where` (the suite's file and line) and the path
/// when it names nothing.
void applyVary(YAML::Node document, const std::string& path, const YAML::Node& value,
               const std::string& where_file, int where_line);

/// Quotes bracketed keys in flow mappings on `vary` lines (see loadSuiteFile).
std::string quoteFlowVaryKeys(const std::string& text);

/// The label of a vary value in variant names: a scalar's text as written ("0.75"), a sequence's
/// items joined by '_'.
std::string varyLabel(const YAML::Node& value);

/// The seed of run `run` of variant `variant` of entry `entry`: the same for every system, so
/// systems meet identical situations (SPEC 4).
uint64_t episodeSeed(uint64_t base, std::size_t entry, std::size_t variant, std::size_t run);

}  // namespace dmsnav::eval
