// `vary:` paths (SPEC 4): `pedestrians[*].speed` writes the value into every pedestrian.
#include <cctype>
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
  const std::string& path;
  [[noreturn]] void fail(const std::string& expected, const std::string& found = {}) const {
    throw InputError(file, line, "vary." + path, expected, found);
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
    step.index = std::stoul(inside);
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

}  // namespace

void applyVary(YAML::Node document, const std::string& path, const YAML::Node& value,
               const std::string& where_file, int where_line) {
  const VaryContext context{where_file, where_line, path};
  const std::vector<Step> steps = parsePath(path, context);
  if (steps.empty()) context.fail("a scenario field path such as pedestrians[*].speed");
  if (!document.IsMap()) context.fail("a scenario document (a mapping)");
  applySteps(std::move(document), steps, 0, value, context);
}

}  // namespace dmsnav::eval
