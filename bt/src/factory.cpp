#include "dmsnav/bt/factory.hpp"

#include <stdexcept>

#include "dmsnav/core/error.hpp"
#include "nodes/builtin_nodes.hpp"
#include "xml/parsed_document.hpp"
#include "xml/tree_builder.hpp"
#include "xml/xml_loader.hpp"

namespace dmsnav::bt {

namespace {
constexpr const char* kTextSource = "<xml text>";
}

BtFactory::BtFactory() : registered_trees_(std::make_unique<ParsedDocument>()) {
  registerBuiltinNodes(*this);
  for (auto& [id, reg] : registrations_) reg.builtin = true;
}

BtFactory::~BtFactory() = default;

void BtFactory::registerBuilder(TreeNodeManifest manifest, NodeBuilder builder) {
  const std::string id = manifest.registration_id;
  if (id.empty()) throw std::logic_error("registerBuilder: empty registration id");
  auto it = registrations_.find(id);
  if (it != registrations_.end() && it->second.builder) {
    throw std::logic_error("node type [" + id + "] is already registered");
  }
  manifests_[id] = manifest;
  registrations_[id] = Registration{std::move(manifest), std::move(builder), false};
}

void BtFactory::registerSimpleAction(const std::string& id, SimpleTickFunction tick,
                                     PortsList ports) {
  TreeNodeManifest manifest{NodeType::ACTION, id, std::move(ports), {}};
  registerBuilder(std::move(manifest), [tick](const std::string& name, const NodeConfig& config) {
    return std::make_unique<SimpleActionNode>(name, tick, config);
  });
}

void BtFactory::registerSimpleCondition(const std::string& id, SimpleTickFunction tick,
                                        PortsList ports) {
  TreeNodeManifest manifest{NodeType::CONDITION, id, std::move(ports), {}};
  registerBuilder(std::move(manifest), [tick](const std::string& name, const NodeConfig& config) {
    return std::make_unique<SimpleConditionNode>(name, tick, config);
  });
}

void BtFactory::registerSimpleDecorator(const std::string& id,
                                        SimpleDecoratorNode::DecoratorFunction tick,
                                        PortsList ports) {
  TreeNodeManifest manifest{NodeType::DECORATOR, id, std::move(ports), {}};
  registerBuilder(std::move(manifest), [tick](const std::string& name, const NodeConfig& config) {
    return std::make_unique<SimpleDecoratorNode>(name, tick, config);
  });
}

void BtFactory::registerNodeModel(TreeNodeManifest manifest) {
  const std::string id = manifest.registration_id;
  if (id.empty()) throw std::logic_error("registerNodeModel: empty registration id");
  auto it = registrations_.find(id);
  if (it != registrations_.end() && it->second.builder) return;  // keep the implementation
  manifests_[id] = manifest;
  registrations_[id] = Registration{std::move(manifest), {}, false};
}

bool BtFactory::unregisterNode(const std::string& id) {
  auto it = registrations_.find(id);
  if (it == registrations_.end()) return false;
  if (it->second.builtin) throw std::logic_error("cannot unregister built-in node [" + id + "]");
  registrations_.erase(it);
  manifests_.erase(id);
  return true;
}

const std::map<std::string, TreeNodeManifest>& BtFactory::manifests() const { return manifests_; }

bool BtFactory::hasImplementation(const std::string& id) const {
  auto it = registrations_.find(id);
  return it != registrations_.end() && static_cast<bool>(it->second.builder);
}

bool BtFactory::isBuiltin(const std::string& id) const {
  auto it = registrations_.find(id);
  return it != registrations_.end() && it->second.builtin;
}

void BtFactory::registerScriptingEnum(const std::string& name, int64_t value) {
  enums_[name] = value;
}

const std::map<std::string, int64_t>& BtFactory::scriptingEnums() const { return enums_; }

void BtFactory::setClock(ClockFn clock) { clock_ = std::move(clock); }

void BtFactory::mergeDocument(ParsedDocument&& document) {
  warnings_ = document.warnings;
  for (auto& [id, tree] : document.trees) registered_trees_->trees[id] = std::move(tree);
  for (auto& [id, model] : document.file_models) {
    registered_trees_->file_models[id] = std::move(model);
  }
  if (!document.main_tree.empty()) registered_trees_->main_tree = document.main_tree;
}

void BtFactory::registerBehaviorTreeFromFile(const std::filesystem::path& path) {
  mergeDocument(loadXmlFile(path, manifests_));
}

void BtFactory::registerBehaviorTreeFromText(const std::string& xml_text) {
  mergeDocument(loadXmlText(xml_text, kTextSource, manifests_));
}

std::vector<std::string> BtFactory::registeredBehaviorTrees() const {
  std::vector<std::string> ids;
  for (const auto& [id, tree] : registered_trees_->trees) ids.push_back(id);
  return ids;
}

void BtFactory::clearRegisteredBehaviorTrees() {
  registered_trees_ = std::make_unique<ParsedDocument>();
}

Tree BtFactory::instantiate(const ParsedDocument& document, const std::string& tree_id) {
  if (document.trees.count(tree_id) == 0) {
    std::string known;
    for (const auto& [id, t] : document.trees) known += (known.empty() ? "" : ", ") + id;
    throw InputError("", 0, "tree", "a loaded BehaviorTree ID (" + known + ")", tree_id);
  }
  BuildSettings settings;
  settings.manifests = &manifests_;
  settings.builder_for = [this](const std::string& id) -> const NodeBuilder* {
    auto it = registrations_.find(id);
    if (it == registrations_.end() || !it->second.builder) return nullptr;
    return &it->second.builder;
  };
  settings.enums = &enums_;
  settings.clock = clock_;
  return TreeBuilder(document, std::move(settings)).build(tree_id);
}

Tree BtFactory::createTree(const std::string& tree_id) {
  return instantiate(*registered_trees_, tree_id);
}

namespace {
std::string mainTreeOf(const ParsedDocument& document, const std::string& source) {
  std::string ids;
  for (const auto& [id, tree] : document.trees) ids += (ids.empty() ? "" : ", ") + id;
  if (!document.main_tree.empty()) {
    if (document.trees.count(document.main_tree) != 0) return document.main_tree;
    throw InputError(source, document.root_line, "root.main_tree_to_execute",
                     "the ID of a BehaviorTree in the file (" + ids + ")",
                     "'" + document.main_tree + "'");
  }
  if (document.trees.size() == 1) return document.trees.begin()->first;
  throw InputError(source, document.root_line, "root.main_tree_to_execute",
                   "main_tree_to_execute when the file defines several trees",
                   document.trees.empty() ? std::string("no tree")
                                          : std::to_string(document.trees.size()) + " trees (" +
                                                ids + ") and none named");
}
}  // namespace

Tree BtFactory::createTreeFromText(const std::string& xml_text) {
  ParsedDocument document = loadXmlText(xml_text, kTextSource, manifests_);
  warnings_ = document.warnings;
  return instantiate(document, mainTreeOf(document, kTextSource));
}

Tree BtFactory::createTreeFromFile(const std::filesystem::path& path) {
  ParsedDocument document = loadXmlFile(path, manifests_);
  warnings_ = document.warnings;
  return instantiate(document, mainTreeOf(document, path.string()));
}

namespace {
void validateDocument(const ParsedDocument& document,
                      const std::map<std::string, TreeNodeManifest>& manifests,
                      const std::map<std::string, int64_t>& enums,
                      const std::function<const NodeBuilder*(const std::string&)>& builder_for) {
  // Every tree is instantiated once as a root (with placeholders for models), so validation
  // runs exactly the checks creation runs, and unused trees are checked too.
  for (const auto& [id, tree] : document.trees) {
    BuildSettings settings;
    settings.manifests = &manifests;
    settings.builder_for = builder_for;
    settings.enums = &enums;
    settings.allow_models_only = true;
    Tree built = TreeBuilder(document, std::move(settings)).build(id);
  }
}
}  // namespace

void BtFactory::validateFile(const std::filesystem::path& path) const {
  ParsedDocument document = loadXmlFile(path, manifests_);
  warnings_ = document.warnings;
  mainTreeOf(document, path.string());  // a run starts the main tree: it must be known
  validateDocument(document, manifests_, enums_, [this](const std::string& id) {
    // Only built-ins are constructed (they have no side effects and check their own ports,
    // e.g. scripts); other nodes become placeholders so validation never runs user code.
    auto it = registrations_.find(id);
    const bool usable = it != registrations_.end() && it->second.builder && it->second.builtin;
    return usable ? &it->second.builder : nullptr;
  });
}

void BtFactory::validateText(const std::string& xml_text) const {
  ParsedDocument document = loadXmlText(xml_text, kTextSource, manifests_);
  warnings_ = document.warnings;
  mainTreeOf(document, kTextSource);
  validateDocument(document, manifests_, enums_, [this](const std::string& id) {
    // Only built-ins are constructed (they have no side effects and check their own ports,
    // e.g. scripts); other nodes become placeholders so validation never runs user code.
    auto it = registrations_.find(id);
    const bool usable = it != registrations_.end() && it->second.builder && it->second.builtin;
    return usable ? &it->second.builder : nullptr;
  });
}

}  // namespace dmsnav::bt
