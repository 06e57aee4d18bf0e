#pragma once
// The loader's view of BehaviorTree.CPP XML after v3 -> v4 normalisation: plain data with file
// and line for every element and attribute, so checks and instantiation never touch tinyxml2.

#include <map>
#include <string>
#include <vector>

#include "dmsnav/bt/tree_node.hpp"

namespace dmsnav::bt {

struct XmlAttribute {
  std::string name;
  std::string value;
  int line{0};
};

struct XmlElement {
  /// The tag as written ("Action", "Sequence", "SubTree", "MyNode").
  std::string tag{};
  /// The node's registration ID: the ID attribute for explicit syntax and <SubTree>, else tag.
  std::string id{};
  bool is_subtree{false};
  /// Attributes in XML order, without ID.
  std::vector<XmlAttribute> attributes{};
  std::vector<XmlElement> children{};
  std::string file{};
  int line{0};

  const XmlAttribute* attribute(const std::string& attr_name) const {
    for (const auto& a : attributes) {
      if (a.name == attr_name) return &a;
    }
    return nullptr;
  }
};

struct ParsedTree {
  std::string id{};
  std::string file{};
  int line{0};
  XmlElement root{};
};

struct ParsedDocument {
  std::map<std::string, ParsedTree> trees{};
  /// The line of the top file's <root> element (where main_tree_to_execute belongs).
  int root_line{0};
  /// From `main_tree_to_execute` of the top file (includes do not override it).
  std::string main_tree{};
  /// <TreeNodesModel> entries of the loaded files (also SubTree models).
  std::map<std::string, TreeNodeManifest> file_models{};
  std::vector<std::string> warnings{};
};

}  // namespace dmsnav::bt
