#include "dmsnav/eval/suite.hpp"

#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "dmsnav/core/random.hpp"

namespace dmsnav::eval {
namespace {

std::filesystem::path resolveBeside(const std::filesystem::path& suite_file,
                                    const std::string& relative) {
  std::filesystem::path path(relative);
  if (path.is_relative()) path = suite_file.parent_path() / path;
  return path.lexically_normal();
}

VaryAxis loadAxis(const std::string& key, const YamlNode& values) {
  VaryAxis axis;
  axis.path = key;
  axis.line = values.line();
  if (key.empty()) values.fail("a scenario field path such as pedestrians[*].speed");
  const std::vector<YamlNode> items = values.items();
  if (items.empty()) values.fail("a non-empty list of values");
  std::set<std::string> seen;
  for (const YamlNode& item : items) {
    std::string label = varyLabel(item.raw());
    if (!seen.insert(label).second) item.fail("distinct values (each names a variant)");
    axis.values.push_back(item.raw());
    axis.labels.push_back(std::move(label));
  }
  return axis;
}

std::vector<std::vector<std::size_t>> cartesianChoices(const std::vector<VaryAxis>& axes) {
  std::vector<std::vector<std::size_t>> out{{}};
  for (const VaryAxis& axis : axes) {
    std::vector<std::vector<std::size_t>> next;
    for (const auto& prefix : out) {
      for (std::size_t i = 0; i < axis.values.size(); ++i) {
        next.push_back(prefix);
        next.back().push_back(i);
      }
    }
    out = std::move(next);
  }
  return out;
}

SuiteVariant loadVariant(const SuiteEntry& entry, const std::vector<std::size_t>& choice,
                         const std::string& suite_file) {
  // The same loader as `dmsnav run --set`, so the report's rerun command is this variant.
  std::vector<ScenarioOverride> overrides;
  for (std::size_t a = 0; a < entry.vary.size(); ++a) {
    const VaryAxis& axis = entry.vary[a];
    overrides.push_back(
        {axis.path, axis.values[choice[a]], suite_file, axis.line, "vary." + axis.path});
  }
  SuiteVariant variant;
  variant.choice = choice;
  variant.scenario = loadScenarioFile(entry.file, overrides);
  variant.name = variant.scenario.name;
  return variant;
}

SuiteEntry loadEntry(const YamlNode& node, const std::filesystem::path& suite_file,
                     std::optional<int> default_runs) {
  node.expectKeys({"file", "runs", "vary"});
  SuiteEntry entry;
  entry.line = node.line();
  const YamlNode file = node["file"];
  entry.file = resolveBeside(suite_file, file.asString());
  if (!std::filesystem::is_regular_file(entry.file)) {
    file.fail("an existing scenario file", entry.file.string() + " (not found)");
  }
  if (auto runs = node.get("runs")) {
    entry.runs = static_cast<int>(runs->asIntIn(1, 100'000'000));
  } else if (default_runs) {
    entry.runs = *default_runs;
  } else {
    node.fail("a `runs` count (the suite has no top-level runs)", "an entry without runs");
  }
  if (auto vary = node.get("vary")) {
    for (const auto& [key, values] : vary->entries()) entry.vary.push_back(loadAxis(key, values));
  }
  YamlNode doc = loadYamlFile(entry.file);
  entry.base_name = doc["name"].asString();
  for (const auto& choice : cartesianChoices(entry.vary)) {
    entry.variants.push_back(loadVariant(entry, choice, suite_file.string()));
  }
  return entry;
}

// Seeds above 2^53 lose digits in JSON readers that hold numbers as doubles (random.hpp).
uint64_t seedOf(const YamlNode& node) {
  const std::optional<uint64_t> seed =
      node.isScalar() ? parseSeed(node.raw().Scalar()) : std::nullopt;
  if (!seed) node.fail(kSeedExpectation, node.isScalar() ? node.raw().Scalar() : node.text());
  return *seed;
}

void checkUniqueNames(const Suite& suite, const YamlNode& scenarios) {
  std::set<std::string> names;
  const std::vector<YamlNode> items = scenarios.items();
  for (std::size_t e = 0; e < suite.entries.size(); ++e) {
    for (const SuiteVariant& variant : suite.entries[e].variants) {
      if (!names.insert(variant.name).second) {
        items[e].fail("scenario names unique within the suite (results are keyed by name)",
                      "a second '" + variant.name + "'");
      }
    }
  }
}

}  // namespace

std::string varyLabel(const YAML::Node& value) {
  if (value.IsScalar()) return value.Scalar();
  if (value.IsSequence()) {
    std::string out;
    for (std::size_t i = 0; i < value.size(); ++i) {
      if (i > 0) out += "_";
      out += varyLabel(value[i]);
    }
    return out;
  }
  YAML::Emitter emitter;
  emitter << YAML::Flow << value;
  return emitter.c_str();
}

uint64_t episodeSeed(uint64_t base, std::size_t entry, std::size_t variant, std::size_t run) {
  return deriveSeed(base, entry, variant, run);
}

std::string quoteFlowVaryKeys(const std::string& text) {
  // SPEC 4 writes `vary: {pedestrians[*].speed: [...]}`; in a YAML flow mapping '[' starts a
  // sequence, so such a key must be quoted. Quote unquoted bracketed keys on `vary` lines (line
  // numbers are kept) so the SPEC's spelling works as written.
  const std::regex key(R"(([{,]\s*)([A-Za-z_][A-Za-z0-9_.]*(\[[0-9*]+\][A-Za-z0-9_.]*)+)(\s*:))");
  std::string out;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    if (line.find("vary") != std::string::npos) line = std::regex_replace(line, key, "$1\"$2\"$4");
    out += line;
    if (end < text.size()) out += '\n';
    start = end + 1;
  }
  return out;
}

Suite loadSuiteFile(const std::filesystem::path& file) {
  const std::filesystem::path absolute = std::filesystem::absolute(file).lexically_normal();
  std::ifstream in(absolute, std::ios::binary);
  if (!in) throw InputError(absolute.string(), 0, "", "a readable suite file", "cannot open it");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return loadSuiteYaml(loadYamlString(quoteFlowVaryKeys(buffer.str()), absolute.string()),
                       absolute);
}

Suite loadSuiteYaml(const YamlNode& root, const std::filesystem::path& file) {
  if (!root.isMap()) root.fail("a suite: a mapping with name, runs and scenarios");
  root.expectKeys({"name", "systems", "runs", "seed", "scenarios"});
  Suite suite;
  suite.file = file;
  suite.name = root.has("name") ? root["name"].asString() : file.stem().string();
  if (suite.name.empty()) root["name"].fail("a non-empty name");
  if (auto systems = root.get("systems")) {
    suite.systems_line = systems->line();
    for (const YamlNode& item : systems->items()) suite.systems.push_back(item.asString());
    if (suite.systems.empty()) systems->fail("a non-empty list of systems");
  }
  std::optional<int> runs;
  if (auto r = root.get("runs")) runs = static_cast<int>(r->asIntIn(1, 100'000'000));
  if (auto s = root.get("seed")) suite.seed = seedOf(*s);
  const YamlNode scenarios = root["scenarios"];
  if (scenarios.items().empty()) scenarios.fail("a non-empty list of scenarios");
  for (const YamlNode& item : scenarios.items()) {
    suite.entries.push_back(loadEntry(item, file, runs));
  }
  checkUniqueNames(suite, scenarios);
  return suite;
}

}  // namespace dmsnav::eval
