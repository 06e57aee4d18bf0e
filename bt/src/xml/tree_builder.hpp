#pragma once
// Instantiates a ParsedDocument into a Tree, checking every attribute against the node's model
// (ports, constants, scripts, blackboard types, subtree remapping) with file and line.

#include <functional>
#include <map>
#include <string>

#include "dmsnav/bt/factory.hpp"
#include "xml/parsed_document.hpp"

namespace dmsnav::bt {

struct BuildSettings {
  const std::map<std::string, TreeNodeManifest>* manifests{nullptr};
  /// The builder of an id, or null for a model without implementation.
  std::function<const NodeBuilder*(const std::string&)> builder_for{};
  const std::map<std::string, int64_t>* enums{nullptr};
  /// Empty: the tree keeps its own ManualClock.
  ClockFn clock{};
  /// Validation: models without implementation become placeholders that fail when ticked.
  bool allow_models_only{false};
};

class TreeBuilder {
 public:
  TreeBuilder(const ParsedDocument& document, BuildSettings settings);
  /// Throws InputError naming the file, line and attribute at fault.
  Tree build(const std::string& tree_id);

 private:
  void buildSubtree(const std::string& tree_id, Blackboard* blackboard, TreeNode* parent,
                    const std::string& prefix, std::vector<std::string>& ancestors);
  TreeNode* createNode(const XmlElement& element, Blackboard* blackboard, TreeNode* parent,
                       const std::string& prefix, std::vector<std::string>& ancestors, int depth);
  void createChildren(const XmlElement& element, Blackboard* blackboard, TreeNode* node,
                      const std::string& prefix, std::vector<std::string>& ancestors, int depth);
  TreeNode* createSubtreeNode(const XmlElement& element, Blackboard* blackboard, TreeNode* parent,
                              const std::string& prefix, std::vector<std::string>& ancestors);
  NodeConfig baseConfig(const XmlElement& element, Blackboard* blackboard,
                        const std::string& instance_name, const std::string& prefix);
  void readConditions(const XmlElement& element, NodeConfig& config);
  void readPorts(const XmlElement& element, const TreeNodeManifest& manifest, NodeConfig& config);
  TreeNode* adopt(std::unique_ptr<TreeNode> node, TreeNode* parent, const XmlElement& element);
  std::unique_ptr<TreeNode> instantiate(const XmlElement& element, const TreeNodeManifest& manifest,
                                        const std::string& name, const NodeConfig& config);

  const ParsedDocument& document_;
  BuildSettings settings_;
  Tree tree_;
};

}  // namespace dmsnav::bt
