// BT.CPP 4.10 reference: xml_parsing.cpp (loadDocImpl, VerifyXML). Differences, all stricter,
// are listed in docs/bt.md.

#include "xml/xml_loader.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <set>
#include <vector>

#include "dmsnav/core/error.hpp"
#include "dmsnav/core/file_check.hpp"

namespace dmsnav::bt {
namespace {

constexpr int kMaxDepth = 256;  // BT.CPP's kMaxNestingDepth

bool isExplicitTag(const std::string& tag) {
  return tag == "Action" || tag == "Condition" || tag == "Control" || tag == "Decorator" ||
         tag == "SubTree";
}

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

/// "did you mean X?" for a name that differs from a registered one only in case.
std::string suggestion(const std::string& name,
                       const std::map<std::string, TreeNodeManifest>& models) {
  for (const auto& [id, manifest] : models) {
    if (lowercase(id) == lowercase(name))
      return " (did you mean <" + id + ">? names are case-sensitive)";
  }
  return {};
}

/// TinyXML's error in words: its ErrorStr() is "Error=XML_ERROR_MISMATCHED_ELEMENT ErrorID=14
/// (0xe) Line number=5: XMLElement name=Sequence", which a user should not have to decode.
std::string xmlErrorWords(const tinyxml2::XMLDocument& doc) {
  std::string words;
  switch (doc.ErrorID()) {
    case tinyxml2::XML_ERROR_FILE_NOT_FOUND:
      words = "no such file";
      break;
    case tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED:
      words = "a file it cannot open";
      break;
    case tinyxml2::XML_ERROR_FILE_READ_ERROR:
      words = "a file it cannot read";
      break;
    case tinyxml2::XML_ERROR_PARSING_ELEMENT:
      words = "a malformed element";
      break;
    case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE:
      words = "a malformed attribute (name=\"value\", quoted)";
      break;
    case tinyxml2::XML_ERROR_PARSING_TEXT:
      words = "malformed text between elements";
      break;
    case tinyxml2::XML_ERROR_PARSING_CDATA:
      words = "a malformed CDATA section";
      break;
    case tinyxml2::XML_ERROR_PARSING_COMMENT:
      words = "a malformed comment";
      break;
    case tinyxml2::XML_ERROR_PARSING_DECLARATION:
      words = "a malformed <?xml ... ?>";
      break;
    case tinyxml2::XML_ERROR_PARSING_UNKNOWN:
      words = "an unknown <! ... > construct";
      break;
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT:
      words = "an empty document";
      break;
    case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT:
      words = "a closing tag that does not match the open element";
      break;
    case tinyxml2::XML_ERROR_PARSING:
      words = "malformed XML";
      break;
    case tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED:
      words = "elements nested too deeply";
      break;
    default:
      words = "malformed XML";
      break;
  }
  // The detail after "Line number=N: " names the element, e.g. "XMLElement name=Sequence".
  const std::string raw = doc.ErrorStr() != nullptr ? doc.ErrorStr() : "";
  const std::string marker = "XMLElement name=";
  const std::size_t at = raw.find(marker);
  if (at != std::string::npos) {
    std::string name = raw.substr(at + marker.size());
    name = name.substr(0, name.find_first_of(" \n"));
    if (!name.empty() && name.size() <= 64) words += " (in <" + name + ">)";
  }
  return words;
}

class Loader {
 public:
  explicit Loader(const std::map<std::string, TreeNodeManifest>& models) : models_(models) {}

  void loadFile(const std::filesystem::path& path, const std::string& included_from, int line) {
    std::error_code ec;
    std::filesystem::path canonical = std::filesystem::weakly_canonical(path, ec);
    if (ec) canonical = path;
    const std::string name = path.string();
    if (const auto problem = regularFileProblem(canonical)) {
      if (included_from.empty())
        throw InputError(name, 0, "file", "an existing XML file", *problem);
      throw InputError(included_from, line, "include.path", "an existing file",
                       *problem + ": " + name);
    }
    if (std::find(stack_.begin(), stack_.end(), canonical) != stack_.end()) {
      std::string chain;
      for (const auto& p : stack_) chain += p.filename().string() + " -> ";
      throw InputError(included_from, line, "include.path", "no include cycle",
                       chain + canonical.filename().string());
    }
    if (loaded_.count(canonical) != 0) return;  // included twice (diamond): load once
    loaded_.insert(canonical);
    tinyxml2::XMLDocument doc;
    doc.LoadFile(canonical.string().c_str());
    stack_.push_back(canonical);
    loadDocument(doc, name, canonical.parent_path());
    stack_.pop_back();
  }

  void loadText(const std::string& text, const std::string& source_name) {
    tinyxml2::XMLDocument doc;
    doc.Parse(text.c_str(), text.size());
    loadDocument(doc, source_name, std::filesystem::current_path());
  }

  ParsedDocument take() { return std::move(document_); }

 private:
  void loadDocument(tinyxml2::XMLDocument& doc, const std::string& file,
                    const std::filesystem::path& dir) {
    if (doc.Error()) {
      throw InputError(file, doc.ErrorLineNum(), "xml", "well-formed XML", xmlErrorWords(doc));
    }
    const tinyxml2::XMLElement* root = doc.RootElement();
    if (root == nullptr || std::string(root->Name()) != "root") {
      throw InputError(file, root != nullptr ? root->GetLineNum() : 0, "root",
                       "the top element <root>", root != nullptr ? root->Name() : "nothing");
    }
    const bool top = depth_files_++ == 0;
    const bool v3 = readFormat(*root, file);
    for (auto* inc = root->FirstChildElement("include"); inc != nullptr;
         inc = inc->NextSiblingElement("include")) {
      loadInclude(*inc, file, dir);
    }
    if (top) {
      document_.root_line = root->GetLineNum();
      if (const char* main = root->Attribute("main_tree_to_execute")) document_.main_tree = main;
    }
    readModels(*root, file);
    int child_count = 0;
    for (auto* c = root->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
      ++child_count;
    }
    int unnamed = 0;
    for (auto* c = root->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
      const std::string tag = c->Name();
      if (tag == "include" || tag == "TreeNodesModel") continue;
      if (tag != "BehaviorTree") {
        throw InputError(file, c->GetLineNum(), "<" + tag + ">",
                         "<BehaviorTree>, <include> or <TreeNodesModel> under <root>", tag);
      }
      readTree(*c, file, v3, child_count, unnamed);
    }
  }

  bool readFormat(const tinyxml2::XMLElement& root, const std::string& file) {
    const char* format = root.Attribute("BTCPP_format");
    if (format == nullptr) {
      document_.warnings.push_back(file +
                                   ": <root> has no BTCPP_format; read as version 3 (Nav2 "
                                   "Humble), v3-only names are translated");
      return true;
    }
    const std::string f = format;
    if (f == "3") return true;
    if (f == "4") return false;
    throw InputError(file, root.GetLineNum(), "root.BTCPP_format", "3 or 4", f);
  }

  void loadInclude(const tinyxml2::XMLElement& inc, const std::string& file,
                   const std::filesystem::path& dir) {
    const char* path = inc.Attribute("path");
    if (path == nullptr) {
      throw InputError(file, inc.GetLineNum(), "include.path", "a path attribute", "none");
    }
    if (inc.Attribute("ros_pkg") != nullptr) {
      throw InputError(file, inc.GetLineNum(), "include.ros_pkg",
                       "a plain path (there is no ROS package index here)",
                       inc.Attribute("ros_pkg"));
    }
    std::filesystem::path target(path);
    if (target.is_relative()) target = dir / target;
    loadFile(target, file, inc.GetLineNum());
  }

  void readModels(const tinyxml2::XMLElement& root, const std::string& file) {
    const tinyxml2::XMLElement* models = nullptr;
    for (auto* c = root.FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
      const std::string tag = c->Name();
      if (tag != "TreeNodesModel" && tag != "TreeNodeModel") continue;
      if (models != nullptr) {
        throw InputError(file, c->GetLineNum(), "<TreeNodesModel>", "only one per file",
                         "a second one");
      }
      models = c;
    }
    if (models == nullptr) return;
    for (auto* m = models->FirstChildElement(); m != nullptr; m = m->NextSiblingElement()) {
      readModel(*m, file);
    }
  }

  void readModel(const tinyxml2::XMLElement& m, const std::string& file) {
    const std::string tag = m.Name();
    static constexpr std::pair<std::string_view, NodeType> kKinds[] = {
        {"Action", NodeType::ACTION},
        {"Condition", NodeType::CONDITION},
        {"Control", NodeType::CONTROL},
        {"Decorator", NodeType::DECORATOR},
        {"SubTree", NodeType::SUBTREE}};
    NodeType type = NodeType::UNDEFINED;
    for (const auto& [name, kind] : kKinds) {
      if (tag == name) type = kind;
    }
    if (type == NodeType::UNDEFINED) {
      throw InputError(file, m.GetLineNum(), "TreeNodesModel.<" + tag + ">",
                       "Action, Condition, Control, Decorator or SubTree", tag);
    }
    const char* id = m.Attribute("ID");
    if (id == nullptr) throw InputError(file, m.GetLineNum(), "<" + tag + ">.ID", "an ID", "none");
    TreeNodeManifest manifest;
    manifest.type = type;
    manifest.registration_id = id;
    for (auto* p = m.FirstChildElement(); p != nullptr; p = p->NextSiblingElement()) {
      const std::string ptag = p->Name();
      PortInfo info;
      if (ptag == "input_port") {
        info.direction = PortDirection::INPUT;
      } else if (ptag == "output_port") {
        info.direction = PortDirection::OUTPUT;
      } else if (ptag == "inout_port") {
        info.direction = PortDirection::INOUT;
      } else if (ptag == "MetadataFields") {
        continue;
      } else {
        throw InputError(file, p->GetLineNum(), std::string(id) + ".<" + ptag + ">",
                         "input_port, output_port or inout_port", ptag);
      }
      const char* name = p->Attribute("name");
      if (name == nullptr) {
        throw InputError(file, p->GetLineNum(), std::string(id) + ".<" + ptag + ">.name",
                         "a port name", "none");
      }
      if (const char* t = p->Attribute("type")) info.type_name = t;
      if (const char* d = p->Attribute("default")) info.default_string = std::string(d);
      if (const char* d = p->Attribute("description")) info.description = d;
      if (p->GetText() != nullptr) info.description = p->GetText();
      manifest.ports[name] = std::move(info);
    }
    document_.file_models[id] = std::move(manifest);
  }

  void readTree(const tinyxml2::XMLElement& bt, const std::string& file, bool v3, int root_children,
                int& unnamed) {
    std::string id;
    if (const char* attr = bt.Attribute("ID")) {
      id = attr;
    } else if (root_children > 1) {
      throw InputError(file, bt.GetLineNum(), "BehaviorTree.ID",
                       "an ID when <root> has several children", "none");
    } else {
      id = "BehaviorTree_" + std::to_string(unnamed++);
    }
    if (models_.count(id) != 0) {
      throw InputError(file, bt.GetLineNum(), "BehaviorTree.ID",
                       "a tree name that is not a registered node", id);
    }
    int children = 0;
    for (auto* c = bt.FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) ++children;
    if (children != 1) {
      throw InputError(file, bt.GetLineNum(), "BehaviorTree[" + id + "]", "exactly 1 child",
                       std::to_string(children));
    }
    if (document_.trees.count(id) != 0) {
      const ParsedTree& other = document_.trees.at(id);
      throw InputError(file, bt.GetLineNum(), "BehaviorTree.ID", "a unique tree ID",
                       id + " (also at " + other.file + ":" + std::to_string(other.line) + ")");
    }
    ParsedTree tree;
    tree.id = id;
    tree.file = file;
    tree.line = bt.GetLineNum();
    tree.root = readElement(*bt.FirstChildElement(), file, v3, 0);
    document_.trees.emplace(id, std::move(tree));
  }

  void warn(const std::string& file, int line, const std::string& text) {
    document_.warnings.push_back(file + ":" + std::to_string(line) + ": " + text);
  }

  /// v3 (Nav2 Humble) spellings rewritten to v4.
  void normaliseV3(XmlElement& e) {
    if (e.tag == "SubTreePlus") {
      e.tag = "SubTree";
      e.is_subtree = true;
      warn(e.file, e.line, "v3 <SubTreePlus> read as <SubTree>");
    }
    if (e.id == "SequenceStar") {
      e.id = "SequenceWithMemory";
      if (e.tag == "SequenceStar") e.tag = e.id;
    } else if (e.id == "RetryUntilSuccesful") {
      e.id = "RetryUntilSuccessful";
      if (e.tag == "RetryUntilSuccesful") e.tag = e.id;
    }
    for (auto it = e.attributes.begin(); it != e.attributes.end();) {
      if (e.is_subtree && it->name == "__autoremap") {
        it->name = "_autoremap";
      } else if (e.is_subtree && it->name == "__shared_blackboard") {
        const bool shared = it->value == "true" || it->value == "1";
        if (!shared) {
          it = e.attributes.erase(it);
          continue;
        }
        it->name = "_autoremap";
        warn(e.file, it->line,
             "v3 __shared_blackboard=\"true\" read as _autoremap=\"true\": keys starting with "
             "'_' stay private to the subtree in v4");
      } else if (e.id == "Parallel" && it->name == "success_threshold") {
        it->name = "success_count";
      } else if (e.id == "Parallel" && it->name == "failure_threshold") {
        it->name = "failure_count";
      }
      ++it;
    }
  }

  XmlElement readElement(const tinyxml2::XMLElement& x, const std::string& file, bool v3,
                         int depth) {
    if (depth > kMaxDepth) {
      throw InputError(file, x.GetLineNum(), "xml", "at most 256 nested elements", "deeper");
    }
    XmlElement e;
    e.tag = x.Name();
    e.file = file;
    e.line = x.GetLineNum();
    const char* id_attr = x.Attribute("ID");
    for (auto* a = x.FirstAttribute(); a != nullptr; a = a->Next()) {
      if (std::string(a->Name()) == "ID") continue;
      e.attributes.push_back({a->Name(), a->Value(), a->GetLineNum()});
    }
    if (isExplicitTag(e.tag) || (v3 && e.tag == "SubTreePlus")) {
      if (id_attr == nullptr) {
        throw InputError(file, e.line, "<" + e.tag + ">.ID", "the attribute ID", "none");
      }
      e.id = id_attr;
      e.is_subtree = e.tag == "SubTree" || e.tag == "SubTreePlus";
    } else {
      if (id_attr != nullptr) {
        throw InputError(file, e.line, "<" + e.tag + ">.ID",
                         "no ID in compact syntax (only <Action ID=...> and the like take one)",
                         id_attr);
      }
      e.id = e.tag;
    }
    if (v3) normaliseV3(e);
    for (auto* c = x.FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
      e.children.push_back(readElement(*c, file, v3, depth + 1));
    }
    verify(e);
    return e;
  }

  /// BT.CPP's VerifyXML: the node is registered and has the right number of children.
  void verify(const XmlElement& e) const {
    const std::string where = "<" + e.tag + ">";
    const size_t n = e.children.size();
    if (e.is_subtree) {
      if (n != 0)
        throw InputError(e.file, e.line, where, "no children in a SubTree", std::to_string(n));
      if (models_.count(e.id) != 0) {
        throw InputError(e.file, e.line, where + ".ID",
                         "a tree ID, not the name of a registered node", e.id);
      }
      return;
    }
    auto it = models_.find(e.id);
    if (it == models_.end()) {
      throw InputError(e.file, e.line, where, "a registered node" + suggestion(e.id, models_),
                       e.id);
    }
    const NodeType type = it->second.type;
    if (type == NodeType::DECORATOR && n != 1) {
      throw InputError(e.file, e.line, where, "exactly 1 child", std::to_string(n));
    }
    if (type == NodeType::CONTROL && n == 0) {
      throw InputError(e.file, e.line, where, "1 or more children", "0");
    }
    if (type == NodeType::CONTROL && e.id == "TryCatch" && n < 2) {
      throw InputError(e.file, e.line, where, "at least 2 children", std::to_string(n));
    }
    if ((type == NodeType::ACTION || type == NodeType::CONDITION) && n != 0) {
      throw InputError(e.file, e.line, where, "no children (it is a leaf)", std::to_string(n));
    }
  }

  const std::map<std::string, TreeNodeManifest>& models_;
  ParsedDocument document_;
  std::vector<std::filesystem::path> stack_;
  std::set<std::filesystem::path> loaded_;
  int depth_files_{0};
};

}  // namespace

ParsedDocument loadXmlFile(const std::filesystem::path& path,
                           const std::map<std::string, TreeNodeManifest>& models) {
  Loader loader(models);
  loader.loadFile(path, "", 0);
  return loader.take();
}

ParsedDocument loadXmlText(const std::string& text, const std::string& source_name,
                           const std::map<std::string, TreeNodeManifest>& models) {
  Loader loader(models);
  loader.loadText(text, source_name);
  return loader.take();
}

}  // namespace dmsnav::bt
