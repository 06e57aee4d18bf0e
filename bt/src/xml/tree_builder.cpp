// BT.CPP 4.10 reference: xml_parsing.cpp (createNodeFromXML, recursivelyCreateSubtree).

#include "xml/tree_builder.hpp"

#include <cctype>
#include <charconv>
#include <limits>

#include "dmsnav/bt/subtree_node.hpp"
#include "dmsnav/core/error.hpp"
#include "script/script.hpp"

namespace dmsnav::bt {
namespace {

constexpr int kMaxDepth = 256;

bool isConditionAttribute(const std::string& name) {
  for (size_t i = 0; i < static_cast<size_t>(PreCond::COUNT); ++i) {
    if (name == toString(static_cast<PreCond>(i))) return true;
  }
  for (size_t i = 0; i < static_cast<size_t>(PostCond::COUNT); ++i) {
    if (name == toString(static_cast<PostCond>(i))) return true;
  }
  return false;
}

std::string portList(const PortsList& ports) {
  if (ports.empty()) return "none";
  std::string out;
  for (const auto& [name, info] : ports) out += (out.empty() ? "" : ", ") + name;
  return out;
}

/// Placeholders for models without implementation (validation only): ticking one fails.
[[noreturn]] void throwNoImplementation(const TreeNode& node) {
  throw std::logic_error("node type " + node.registrationName() +
                         " has a model but no implementation registered");
}

class ModelOnlyLeaf final : public TreeNode {
 public:
  ModelOnlyLeaf(const std::string& name, const NodeConfig& config, NodeType kind)
      : TreeNode(name, config), kind_(kind) {}
  NodeType type() const override { return kind_; }
  void halt() override { resetStatus(); }

 protected:
  NodeStatus tick() override { throwNoImplementation(*this); }

 private:
  NodeType kind_;
};

class ModelOnlyControl final : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  NodeStatus tick() override { throwNoImplementation(*this); }
};

class ModelOnlyDecorator final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  NodeStatus tick() override { throwNoImplementation(*this); }
};

/// A SubTree literal keeps a number's type so scripts can compute with it (BT.CPP 4.10).
std::any subtreeLiteral(const std::string& text) {
  if (!text.empty() && text.find_first_of(".eE") == std::string::npos) {
    int64_t v = 0;
    const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec == std::errc() && p == text.data() + text.size()) {
      if (v >= std::numeric_limits<int>::min() && v <= std::numeric_limits<int>::max()) {
        return std::any(static_cast<int>(v));
      }
      return std::any(v);
    }
  }
  double d = 0;
  const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), d);
  if (!text.empty() && ec == std::errc() && p == text.data() + text.size()) return std::any(d);
  return std::any(text);
}

}  // namespace

TreeBuilder::TreeBuilder(const ParsedDocument& document, BuildSettings settings)
    : document_(document), settings_(std::move(settings)) {}

Tree TreeBuilder::build(const std::string& tree_id) {
  if (settings_.clock) {
    tree_.manual_clock_.reset();
    tree_.context_->clock = settings_.clock;
  }
  if (settings_.enums != nullptr) tree_.context_->enums = *settings_.enums;
  tree_.blackboards_.push_back(std::make_unique<Blackboard>());
  tree_.blackboards_.back()->setClock(&tree_.context_->clock);
  std::vector<std::string> ancestors;
  tree_.subtrees_.push_back({tree_id, "", tree_.blackboards_.back().get()});
  buildSubtree(tree_id, tree_.blackboards_.back().get(), nullptr, "", ancestors);
  return std::move(tree_);
}

void TreeBuilder::buildSubtree(const std::string& tree_id, Blackboard* blackboard, TreeNode* parent,
                               const std::string& prefix, std::vector<std::string>& ancestors) {
  const ParsedTree& tree = document_.trees.at(tree_id);
  ancestors.push_back(tree_id);
  createNode(tree.root, blackboard, parent, prefix, ancestors, 0);
  ancestors.pop_back();
}

NodeConfig TreeBuilder::baseConfig(const XmlElement& element, Blackboard* blackboard,
                                   const std::string& instance_name, const std::string& prefix) {
  NodeConfig config;
  config.blackboard = blackboard;
  config.context = tree_.context_;
  config.file = element.file;
  config.line = element.line;
  if (tree_.nodes_.size() >= std::numeric_limits<uint16_t>::max()) {
    throw InputError(element.file, element.line, "<" + element.tag + ">",
                     "at most 65535 nodes in a tree", "more");
  }
  config.uid = static_cast<uint16_t>(tree_.nodes_.size() + 1);
  config.path = prefix + instance_name;
  // BT.CPP 4.x: a node without its own name gets "::uid" so every path is unique.
  if (instance_name == element.id) config.path += "::" + std::to_string(config.uid);
  readConditions(element, config);
  return config;
}

void TreeBuilder::readConditions(const XmlElement& element, NodeConfig& config) {
  for (const XmlAttribute& a : element.attributes) {
    if (!isConditionAttribute(a.name)) continue;
    std::shared_ptr<const ScriptProgram> program;
    try {
      program = ScriptProgram::compile(a.value);
    } catch (const ScriptSyntaxError& e) {
      throw InputError(element.file, a.line, "<" + element.tag + ">." + a.name, "a valid script",
                       "'" + a.value + "': " + e.what());
    }
    for (size_t i = 0; i < static_cast<size_t>(PreCond::COUNT); ++i) {
      if (a.name == toString(static_cast<PreCond>(i))) config.pre_conditions[i] = program;
    }
    for (size_t i = 0; i < static_cast<size_t>(PostCond::COUNT); ++i) {
      if (a.name == toString(static_cast<PostCond>(i))) config.post_conditions[i] = program;
    }
  }
}

void TreeBuilder::readPorts(const XmlElement& element, const TreeNodeManifest& manifest,
                            NodeConfig& config) {
  const std::string node = "<" + element.tag + ">";
  for (const XmlAttribute& a : element.attributes) {
    if (a.name == "name" || isConditionAttribute(a.name)) continue;
    auto port_it = manifest.ports.find(a.name);
    if (port_it == manifest.ports.end()) {
      throw InputError(element.file, a.line, node + "." + a.name,
                       "a port of " + element.id + " (" + portList(manifest.ports) + ")", a.name);
    }
    const PortInfo& info = port_it->second;
    const std::string field = node + "." + a.name;
    auto key = remappedKey(a.name, a.value);
    if (key) {
      try {
        config.blackboard->createEntry(*key, info);
      } catch (const std::logic_error& e) {
        throw InputError(element.file, a.line, field, "one type per blackboard entry", e.what());
      }
    } else if (info.direction == PortDirection::OUTPUT) {
      throw InputError(element.file, a.line, field,
                       "a blackboard reference {key} for an output port", a.value);
    } else if (info.converter) {
      try {
        config.parsed_literals[a.name] = info.converter(a.value);
      } catch (const std::exception& e) {
        const bool enum_name =
            info.is_enum && settings_.enums != nullptr && settings_.enums->count(a.value) != 0;
        if (!enum_name) {
          throw InputError(element.file, a.line, field, "a value of type " + info.type_name,
                           "'" + a.value + "' (" + e.what() + ")");
        }
        config.parsed_literals[a.name] = std::any(a.value);
      }
    }
    if (info.direction != PortDirection::OUTPUT) config.input_ports[a.name] = a.value;
    if (info.direction != PortDirection::INPUT) config.output_ports[a.name] = a.value;
  }
  // Defaults fill the ports the XML leaves out (BT.CPP 4.x createNodeFromXML).
  for (const auto& [name, info] : manifest.ports) {
    if (info.required && !info.hasDefault() && config.input_ports.count(name) == 0 &&
        config.output_ports.count(name) == 0) {
      throw InputError(element.file, element.line, node + "." + name,
                       "a value (" + element.id + " cannot run without it and it has no default)",
                       "nothing");
    }
    if (!info.default_string) continue;
    const std::string& text = *info.default_string;
    if (info.direction != PortDirection::OUTPUT && config.input_ports.count(name) == 0) {
      config.input_ports[name] = text;
      if (!remappedKey(name, text) && info.converter) {
        try {
          config.parsed_literals[name] = info.converter(text);
        } catch (const std::exception& e) {
          if (!info.is_enum) {
            throw InputError(element.file, element.line, node + "." + name + " (default)",
                             "a default of type " + info.type_name, "'" + text + "'");
          }
          config.parsed_literals[name] = std::any(text);
        }
      }
    }
    if (info.direction != PortDirection::INPUT && config.output_ports.count(name) == 0 &&
        isBlackboardPointer(text)) {
      config.output_ports[name] = text;
    }
  }
}

std::unique_ptr<TreeNode> TreeBuilder::instantiate(const XmlElement& element,
                                                   const TreeNodeManifest& manifest,
                                                   const std::string& name,
                                                   const NodeConfig& config) {
  const NodeBuilder* builder = settings_.builder_for(element.id);
  if (builder == nullptr) {
    if (!settings_.allow_models_only) {
      throw InputError(element.file, element.line, "<" + element.tag + ">",
                       "a node with an implementation (" + element.id +
                           " is only a model; register it with registerNodeType)",
                       element.id);
    }
    if (manifest.type == NodeType::CONTROL) return std::make_unique<ModelOnlyControl>(name, config);
    if (manifest.type == NodeType::DECORATOR) {
      return std::make_unique<ModelOnlyDecorator>(name, config);
    }
    return std::make_unique<ModelOnlyLeaf>(name, config, manifest.type);
  }
  try {
    return (*builder)(name, config);
  } catch (const PortValueError& e) {
    const XmlAttribute* a = element.attribute(e.port());
    throw InputError(element.file, a != nullptr ? a->line : element.line,
                     "<" + element.tag + ">." + e.port(), "a valid value", e.what());
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(element.file, element.line, "<" + element.tag + ">",
                     "a node its constructor accepts", e.what());
  }
}

TreeNode* TreeBuilder::adopt(std::unique_ptr<TreeNode> node, TreeNode* parent,
                             const XmlElement& element) {
  TreeNode* raw = node.get();
  tree_.nodes_.push_back(std::move(node));
  if (parent == nullptr) return raw;
  if (auto* control = dynamic_cast<ControlNode*>(parent)) {
    control->addChild(raw);
  } else if (auto* decorator = dynamic_cast<DecoratorNode*>(parent)) {
    decorator->setChild(raw);
  } else {
    throw InputError(element.file, element.line, "<" + element.tag + ">",
                     "a parent that takes children", parent->registrationName());
  }
  return raw;
}

TreeNode* TreeBuilder::createNode(const XmlElement& element, Blackboard* blackboard,
                                  TreeNode* parent, const std::string& prefix,
                                  std::vector<std::string>& ancestors, int depth) {
  if (depth > kMaxDepth) {
    throw InputError(element.file, element.line, "xml", "at most 256 nested elements", "deeper");
  }
  if (element.is_subtree) {
    return createSubtreeNode(element, blackboard, parent, prefix, ancestors);
  }
  auto manifest_it = settings_.manifests->find(element.id);
  if (manifest_it == settings_.manifests->end()) {
    throw InputError(element.file, element.line, "<" + element.tag + ">", "a registered node",
                     element.id);
  }
  const TreeNodeManifest& manifest = manifest_it->second;
  const XmlAttribute* name_attr = element.attribute("name");
  const std::string name = name_attr != nullptr ? name_attr->value : element.id;
  NodeConfig config = baseConfig(element, blackboard, name, prefix);
  config.manifest = &manifest;
  readPorts(element, manifest, config);
  TreeNode* node = adopt(instantiate(element, manifest, name, config), parent, element);
  createChildren(element, blackboard, node, prefix, ancestors, depth);
  return node;
}

void TreeBuilder::createChildren(const XmlElement& element, Blackboard* blackboard, TreeNode* node,
                                 const std::string& prefix, std::vector<std::string>& ancestors,
                                 int depth) {
  for (const XmlElement& child : element.children) {
    createNode(child, blackboard, node, prefix, ancestors, depth + 1);
  }
}

TreeNode* TreeBuilder::createSubtreeNode(const XmlElement& element, Blackboard* blackboard,
                                         TreeNode* parent, const std::string& prefix,
                                         std::vector<std::string>& ancestors) {
  const std::string where = "<" + element.tag + ">";
  if (document_.trees.count(element.id) == 0) {
    std::string known;
    for (const auto& [id, t] : document_.trees) known += (known.empty() ? "" : ", ") + id;
    throw InputError(element.file, element.line, where + ".ID",
                     "the ID of a loaded BehaviorTree (" + known + ")", element.id);
  }
  for (const auto& a : ancestors) {
    if (a != element.id) continue;
    std::string chain;
    for (const auto& x : ancestors) chain += x + " -> ";
    throw InputError(element.file, element.line, where + ".ID", "no recursive subtree",
                     chain + element.id);
  }
  const XmlAttribute* name_attr = element.attribute("name");
  const std::string name = name_attr != nullptr ? name_attr->value : element.id;
  NodeConfig config = baseConfig(element, blackboard, name, prefix);
  auto subtree_manifest = settings_.manifests->find("SubTree");
  if (subtree_manifest != settings_.manifests->end()) config.manifest = &subtree_manifest->second;
  auto child_bb = std::make_unique<Blackboard>(blackboard);
  child_bb->setClock(&tree_.context_->clock);
  bool autoremap = false;
  std::map<std::string, std::string> remapping;
  for (const XmlAttribute& a : element.attributes) {
    if (a.name == "name" || isConditionAttribute(a.name)) continue;
    if (a.name == "_autoremap") {
      try {
        autoremap = convertFromString<bool>(a.value);
      } catch (const ConversionError& e) {
        throw InputError(element.file, a.line, where + "._autoremap", "true or false", a.value);
      }
      continue;
    }
    if (a.name.empty() || !std::isalpha(static_cast<unsigned char>(a.name.front()))) {
      throw InputError(element.file, a.line, where + "." + a.name,
                       "a port name starting with a letter, or a reserved attribute", a.name);
    }
    remapping[a.name] = a.value == "{=}" ? "{" + a.name + "}" : a.value;
  }
  auto model = document_.file_models.find(element.id);
  if (model != document_.file_models.end() && model->second.type == NodeType::SUBTREE) {
    for (const auto& [port, info] : model->second.ports) {
      if (remapping.count(port) != 0 || autoremap) continue;
      if (!info.default_string) {
        throw InputError(element.file, element.line, where + "." + port,
                         "a remapping of the mandatory subtree port (TreeNodesModel)", "none");
      }
      remapping[port] = *info.default_string;
    }
  }
  for (const auto& [port, value] : remapping) {
    if (auto key = remappedKey(port, value)) {
      child_bb->addSubtreeRemapping(port, *key);
    } else {
      child_bb->setAny(port, subtreeLiteral(value));
    }
  }
  child_bb->enableAutoRemapping(autoremap);
  Blackboard* child_raw = child_bb.get();
  tree_.blackboards_.push_back(std::move(child_bb));
  TreeNode* node = adopt(std::make_unique<SubTreeNode>(name, config, element.id), parent, element);
  tree_.subtrees_.push_back({element.id, node->fullPath(), child_raw});
  buildSubtree(element.id, child_raw, node, node->fullPath() + "/", ancestors);
  return node;
}

}  // namespace dmsnav::bt
