#include "dmsnav/core/yaml.hpp"

#include <yaml-cpp/eventhandler.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

#include "dmsnav/core/file_check.hpp"

namespace dmsnav {
namespace {

std::string joinChoices(std::initializer_list<std::string_view> choices) {
  std::string out;
  for (auto c : choices) {
    if (!out.empty()) out += ", ";
    out += c;
  }
  return out;
}

std::string childPath(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

// At most one short line of what was found: a message never pastes a file (a binary file read
// as YAML is one long scalar). Control bytes are shown escaped.
std::string shortText(const std::string& text) {
  constexpr std::size_t kMax = 60;
  std::string out;
  for (const char c : text) {
    if (out.size() >= kMax) {
      out += "...";
      break;
    }
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (u < 0x20 || u == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", u);
      out += hex;
    } else {
      out += c;
    }
  }
  return out;
}

std::string formatNumber(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

YamlNode::YamlNode(YAML::Node node, std::shared_ptr<const std::string> file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

int YamlNode::line() const {
  if (!node_) return 0;
  const YAML::Mark mark = node_.Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

int YamlNode::keyLine(std::string_view key) const {
  if (!node_ || !node_.IsMap()) return 0;
  for (const auto& kv : node_) {
    if (kv.first.IsScalar() && kv.first.Scalar() == key) {
      const YAML::Mark mark = kv.first.Mark();
      return mark.line >= 0 ? mark.line + 1 : 0;
    }
  }
  return 0;
}

std::string YamlNode::text() const {
  if (!node_ || node_.IsNull()) return "nothing";
  if (node_.IsScalar()) return "\"" + shortText(node_.Scalar()) + "\"";
  YAML::Emitter out;
  out << YAML::Flow << node_;
  return shortText(out.c_str());
}

void YamlNode::fail(const std::string& expected) const { fail(expected, text()); }

void YamlNode::fail(const std::string& expected, const std::string& found) const {
  throw InputError(*file_, line(), path_, expected, found);
}

bool YamlNode::has(std::string_view key) const {
  return node_.IsMap() && node_[std::string(key)].IsDefined();
}

YamlNode YamlNode::operator[](std::string_view key) const {
  if (!node_.IsMap()) fail("a mapping with key '" + std::string(key) + "'");
  YAML::Node child = node_[std::string(key)];
  if (!child.IsDefined()) {
    throw InputError(*file_, line(), childPath(path_, key), "a value (the key is required)",
                     "nothing");
  }
  return YamlNode(child, file_, childPath(path_, key));
}

std::optional<YamlNode> YamlNode::get(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return (*this)[key];
}

std::vector<YamlNode> YamlNode::items() const {
  if (!node_.IsSequence()) fail("a list");
  std::vector<YamlNode> out;
  for (std::size_t i = 0; i < node_.size(); ++i) {
    out.emplace_back(node_[i], file_, path_ + "[" + std::to_string(i) + "]");
  }
  return out;
}

std::vector<std::pair<std::string, YamlNode>> YamlNode::entries() const {
  if (!node_.IsMap()) fail("a mapping");
  std::vector<std::pair<std::string, YamlNode>> out;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) {
      YamlNode(kv.first, file_, path_).fail("a plain key");
    }
    const std::string key = kv.first.Scalar();
    out.emplace_back(key, YamlNode(kv.second, file_, childPath(path_, key)));
  }
  return out;
}

void YamlNode::expectKeys(std::initializer_list<std::string_view> known) const {
  std::vector<std::string> v(known.begin(), known.end());
  expectKeys(v);
}

void YamlNode::expectKeys(const std::vector<std::string>& known) const {
  if (!node_.IsMap()) fail("a mapping");
  for (const auto& kv : node_) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string{};
    bool ok = false;
    for (const auto& k : known) ok = ok || k == key;
    if (!ok) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      YamlNode at(kv.first, file_, childPath(path_, key));
      throw InputError(*file_, at.line(), at.path(), "a known key (one of: " + list + ")",
                       "unknown key '" + key + "'");
    }
  }
}

double YamlNode::asDouble() const {
  if (!node_.IsScalar()) fail("a number");
  double v = 0.0;
  if (!YAML::convert<double>::decode(node_, v)) fail("a number");
  if (!std::isfinite(v)) fail("a finite number");
  return v;
}

double YamlNode::asDoubleIn(double lo, double hi, std::string_view unit) const {
  const double v = asDouble();
  if (v < lo || v > hi) {
    std::string range = "a number in [" + formatNumber(lo) + ", " +
                        (std::isinf(hi) ? std::string("inf)") : formatNumber(hi) + "]");
    if (!unit.empty()) range += " " + std::string(unit);
    fail(range, formatNumber(v));
  }
  return v;
}

int64_t YamlNode::asInt() const {
  if (!node_.IsScalar()) fail("an integer");
  int64_t v = 0;
  if (!YAML::convert<int64_t>::decode(node_, v)) fail("an integer");
  return v;
}

int64_t YamlNode::asIntIn(int64_t lo, int64_t hi) const {
  const int64_t v = asInt();
  if (v < lo || v > hi) {
    fail("an integer in [" + std::to_string(lo) + ", " +
             (hi == std::numeric_limits<int64_t>::max() ? std::string("inf)")
                                                        : std::to_string(hi) + "]"),
         std::to_string(v));
  }
  return v;
}

bool YamlNode::asBool() const {
  if (!node_.IsScalar()) fail("true or false");
  bool v = false;
  if (!YAML::convert<bool>::decode(node_, v)) fail("true or false");
  return v;
}

std::string YamlNode::asString() const {
  if (!node_.IsScalar()) fail("a string");
  return node_.Scalar();
}

std::string YamlNode::asEnum(std::initializer_list<std::string_view> choices) const {
  const std::string v = node_.IsScalar() ? node_.Scalar() : std::string{};
  for (auto c : choices) {
    if (c == v) return v;
  }
  fail("one of: " + joinChoices(choices));
}

std::vector<double> YamlNode::asDoubles(std::size_t n) const {
  if (!node_.IsSequence() || (n != 0 && node_.size() != n)) {
    fail(n == 0 ? std::string("a list of numbers") : "a list of " + std::to_string(n) + " numbers");
  }
  std::vector<double> out;
  for (const auto& item : items()) out.push_back(item.asDouble());
  return out;
}

namespace {

int lineOf(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

// yaml-cpp keeps both pairs of a repeated key and a lookup finds the first: the second would be
// silently ignored. Walked with a stack, so a deeply nested document cannot overflow ours.
void rejectDuplicateKeys(const YAML::Node& root, const std::string& name) {
  // Aliases make a small text a huge tree ("billion laughs"); no file of ours comes near this.
  constexpr std::size_t kMaxNodes = 1'000'000;
  std::size_t visited = 0;
  std::vector<std::pair<YAML::Node, std::string>> stack{{root, ""}};
  while (!stack.empty()) {
    if (++visited > kMaxNodes) {
      throw InputError(name, 0, "", "a YAML document of at most 1000000 nodes", "more");
    }
    const auto [node, path] = stack.back();
    stack.pop_back();
    if (node.IsMap()) {
      std::map<std::string, int> seen;
      for (const auto& kv : node) {
        const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string();
        const std::string field = childPath(path, key);
        if (kv.first.IsScalar()) {
          const auto [it, fresh] = seen.emplace(key, lineOf(kv.first));
          if (!fresh) {
            throw InputError(
                name, lineOf(kv.first), field,
                "each key once in a mapping (first at line " + std::to_string(it->second) + ")",
                "'" + key + "' again");
          }
        }
        stack.emplace_back(kv.second, field);
      }
    } else if (node.IsSequence()) {
      for (std::size_t i = 0; i < node.size(); ++i) {
        stack.emplace_back(node[i], path + "[" + std::to_string(i) + "]");
      }
    }
  }
}

// yaml-cpp registers an anchor when its collection opens, so an alias inside the collection it
// names (`map: &a [*a]`) builds a node that contains itself, and every walk over it (the check
// above, yaml-cpp's emitter in text(), YAML::Clone) never ends: the scenario loader hung on that
// 13-byte line (found while writing the fuzz targets, docs/fuzzing.md). The parser's events show
// it exactly: an alias to an anchor whose collection is still open.
class AliasCycleCheck : public YAML::EventHandler {
 public:
  explicit AliasCycleCheck(const std::string& name) : name_(name) {}
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    for (const YAML::anchor_t open : open_) {
      if (open == anchor) {
        throw InputError(name_, mark.line >= 0 ? mark.line + 1 : 0, "",
                         "an alias outside the collection its anchor names",
                         "an alias inside it (a node that contains itself)");
      }
    }
  }
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open_.push_back(anchor);
  }
  void OnSequenceEnd() override { open_.pop_back(); }
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open_.push_back(anchor);
  }
  void OnMapEnd() override { open_.pop_back(); }

 private:
  const std::string& name_;
  std::vector<YAML::anchor_t> open_;  ///< the anchors of the open collections (0: none)
};

}  // namespace

YamlNode loadYamlString(const std::string& text, const std::string& name) {
  auto file = std::make_shared<const std::string>(name);
  YAML::Node root;
  try {
    std::istringstream events(text);
    YAML::Parser parser(events);
    AliasCycleCheck check(name);
    parser.HandleNextDocument(check);  // the document YAML::Load reads: the first
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(name, e.mark.line >= 0 ? e.mark.line + 1 : 0, "",
                     "valid YAML (" + e.msg + ")");
  }
  rejectDuplicateKeys(root, name);
  return YamlNode(root, file, "");
}

YamlNode loadYamlFile(const std::filesystem::path& file) {
  if (const auto problem = regularFileProblem(file)) {
    throw InputError(file.string(), 0, "", "an existing, readable file", *problem);
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), 0, "", "a readable file", "cannot open it");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return loadYamlString(buffer.str(), file.string());
}

}  // namespace dmsnav
