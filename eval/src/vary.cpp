// `vary:` paths (SPEC 4): `pedestrians[*].speed` writes the value into every pedestrian.
#include <cctype>
#include <charconv>
#include <optional>
#include <string>
#include <vector>

#include "dmsnav/core/error.hpp"
#include "dmsnav/eval/suite.hpp"

namespace dmsnav::eval {
namespace {

struct Step {
  enum class Kind { kKey, kIndex, kAll };
  Kind kind{Kind::kKey};
  std::string key{};
  std::size_t index{0};
};

struct VaryContext {
  const std::string& file;
  int line;
  const std::string& field;  ///< what messages name: `vary.<path>` in a suite, the path for --set
  [[noreturn]] void fail(const std::string& expected, const std::string& found = {}) const {
    throw InputError(file, line, field, expected, found);
  }
};

std::size_t parseBracket(const std::string& path, std::size_t pos, std::vector<Step>& steps,
                         const VaryContext& context) {
  const std::size_t close = path.find(']', pos);
  if (close == std::string::npos) context.fail("a closing ']' in the field path");
  const std::string inside = path.substr(pos + 1, close - pos - 1);
  Step step;
  if (inside == "*") {
    step.kind = Step::Kind::kAll;
  } else {
    if (inside.empty() || inside.find_first_not_of("0123456789") != std::string::npos) {
      context.fail("[*] or a list index [0], [1], ... in the field path", "[" + inside + "]");
    }
    step.kind = Step::Kind::kIndex;
    // Not std::stoul: an index of 20 digits is bad input, not an out_of_range escaping the loader.
    const auto [end, error] =
        std::from_chars(inside.data(), inside.data() + inside.size(), step.index);
    if (error != std::errc() || end != inside.data() + inside.size()) {
      context.fail("[*] or a list index [0], [1], ... in the field path",
                   "[" + inside + "] (too large)");
    }
  }
  steps.push_back(step);
  return close + 1;
}

std::vector<Step> parsePath(const std::string& path, const VaryContext& context) {
  std::vector<Step> steps;
  std::size_t pos = 0;
  while (pos < path.size()) {
    const std::size_t end = path.find_first_of(".[", pos);
    const std::string key = path.substr(pos, end == std::string::npos ? end : end - pos);
    if (key.empty()) context.fail("a field name before '.' or '['");
    steps.push_back(Step{Step::Kind::kKey, key, 0});
    pos = end == std::string::npos ? path.size() : end;
    while (pos < path.size() && path[pos] == '[') pos = parseBracket(path, pos, steps, context);
    if (pos < path.size()) {
      if (path[pos] != '.') context.fail("'.' or '[' after ']' in the field path");
      ++pos;
      if (pos == path.size()) context.fail("a field name after the final '.'");
    }
  }
  return steps;
}

void applySteps(YAML::Node node, const std::vector<Step>& steps, std::size_t i,
                const YAML::Node& value, const VaryContext& context) {
  const Step& step = steps[i];
  const bool last = i + 1 == steps.size();
  if (step.kind == Step::Kind::kKey) {
    if (!node.IsMap()) context.fail("a path through mappings", "'" + step.key + "' in a non-map");
    if (last) {
      node[step.key] = value;
      return;
    }
    const YAML::Node& constant = node;
    if (!constant[step.key].IsDefined()) context.fail("an existing field", "no '" + step.key + "'");
    applySteps(node[step.key], steps, i + 1, value, context);
    return;
  }
  if (!node.IsSequence()) context.fail("a list where the path has [...]");
  if (step.kind == Step::Kind::kIndex) {
    if (step.index >= node.size()) {
      context.fail("an index below the list's " + std::to_string(node.size()) + " items",
                   std::to_string(step.index));
    }
    if (last) {
      node[step.index] = value;
    } else {
      applySteps(node[step.index], steps, i + 1, value, context);
    }
    return;
  }
  if (node.size() == 0) context.fail("[*] over a non-empty list", "an empty list");
  for (std::size_t k = 0; k < node.size(); ++k) {
    if (last) {
      node[k] = YAML::Clone(value);
    } else {
      applySteps(node[k], steps, i + 1, value, context);
    }
  }
}

void applyPath(YAML::Node document, const std::string& path, const YAML::Node& value,
               const VaryContext& context) {
  const std::vector<Step> steps = parsePath(path, context);
  if (steps.empty()) context.fail("a scenario field path such as pedestrians[*].speed");
  if (!document.IsMap()) context.fail("a scenario document (a mapping)");
  applySteps(std::move(document), steps, 0, value, context);
}

std::string fieldOf(const ScenarioOverride& o) { return o.field.empty() ? o.path : o.field; }

// Whether the loader's complaint about `field` (e.g. `pedestrians[1].speed`) is about what the
// override at `path` (e.g. `pedestrians[*].speed`) wrote: the same field or one inside it.
bool fieldIsUnder(const std::string& field, const std::string& path) {
  std::size_t f = 0;
  std::size_t p = 0;
  while (p < path.size()) {
    if (path.compare(p, 3, "[*]") == 0) {
      if (f >= field.size() || field[f] != '[') return false;
      const std::size_t close = field.find(']', f);
      if (close == std::string::npos) return false;
      f = close + 1;
      p += 3;
      continue;
    }
    if (f >= field.size() || field[f] != path[p]) return false;
    ++f;
    ++p;
  }
  return f == field.size() || field[f] == '.' || field[f] == '[';
}

}  // namespace

void applyVary(YAML::Node document, const std::string& path, const YAML::Node& value,
               const std::string& where_file, int where_line) {
  const std::string field = "vary." + path;
  applyPath(std::move(document), path, value, VaryContext{where_file, where_line, field});
}

ScenarioOverride parseScenarioOverride(const std::string& text) {
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos) {
    throw InputError("--set", 0, "", "PATH=VALUE, e.g. pedestrians[*].speed=0.75", text);
  }
  ScenarioOverride out;
  out.path = text.substr(0, equals);
  if (out.path.empty()) {
    throw InputError("--set", 0, "", "a scenario field path before '=' (PATH=VALUE)", text);
  }
  const std::string value = text.substr(equals + 1);
  try {
    // The project's loader, not YAML::Load: it refuses an alias inside its own anchor
    // (`goal=&a [*a]`), whose node contains itself and would never finish being cloned.
    out.value = loadYamlString(value, "--set").raw();
  } catch (const InputError& e) {
    throw InputError("--set", 0, out.path, "a YAML value after '='",
                     value + " (" + e.expected() + ")");
  }
  // `~` (null) is a value a suite may vary to; nothing at all is a typo.
  if (value.find_first_not_of(" \t") == std::string::npos || !out.value.IsDefined()) {
    throw InputError("--set", 0, out.path, "a value after '=' (a number, a word, [a, b] or ~)",
                     "nothing");
  }
  // The path's syntax is checked now, so `--set` complains before any file is read.
  const std::string field = fieldOf(out);
  const VaryContext context{out.origin, out.origin_line, field};
  (void)parsePath(out.path, context);
  return out;
}

std::string overrideValueText(const YAML::Node& value) {
  YAML::Emitter emitter;
  emitter << YAML::Flow << value;
  return emitter.c_str();
}

Scenario loadScenarioFile(const std::filesystem::path& file,
                          const std::vector<ScenarioOverride>& overrides) {
  if (overrides.empty()) return loadScenarioFile(file);
  // A fresh document per call: yaml-cpp nodes share data, and a fresh load keeps the line
  // numbers of everything the overrides did not touch.
  YamlNode doc = loadYamlFile(file);
  YAML::Node root = doc.raw();
  // Without a name the loader says so below; with one, it becomes the variant's name.
  std::optional<std::string> name;
  if (doc.isMap() && doc.has("name")) name = doc["name"].asString();
  for (const ScenarioOverride& o : overrides) {
    const std::string field = fieldOf(o);
    applyPath(root, o.path, YAML::Clone(o.value), VaryContext{o.origin, o.origin_line, field});
    if (name) *name += "_" + varyLabel(o.value);
  }
  if (name) root["name"] = *name;
  try {
    return loadScenarioYaml(doc, file);
  } catch (const InputError& e) {
    // The rejected value may carry the line of the suite it came from, so the scenario's own line
    // would mislead: name where the override was written and the scenario field that refused it.
    const ScenarioOverride* culprit = &overrides.front();
    for (const ScenarioOverride& o : overrides) {
      if (fieldIsUnder(e.field(), o.path)) culprit = &o;
    }
    const bool matched = fieldIsUnder(e.field(), culprit->path);
    if (!matched && e.line() > 0) {
      // The scenario's own mistake, which no override touched: its file and line, and where it
      // was loaded from.
      const std::string from =
          culprit->origin +
          (culprit->origin_line > 0 ? ":" + std::to_string(culprit->origin_line) : std::string());
      throw InputError(e.file(), e.line(), e.field(), e.expected() + " (loaded by " + from + ")",
                       e.found());
    }
    std::string where = "the scenario's " + (e.field().empty() ? "document" : e.field()) + " in " +
                        file.filename().string();
    if (!matched && e.line() > 0) where += ":" + std::to_string(e.line());
    throw InputError(culprit->origin, culprit->origin_line, fieldOf(*culprit),
                     e.expected() + " (" + where + ")", e.found());
  }
}

}  // namespace dmsnav::eval
