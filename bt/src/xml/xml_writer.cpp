// BT.CPP 4.10 reference: xml_parsing.cpp (writeTreeNodesModelXML, WriteTreeToXML).

#include <tinyxml2.h>

#include <set>

#include "dmsnav/bt/subtree_node.hpp"
#include "dmsnav/bt/tree_nodes_model.hpp"

namespace dmsnav::bt {
namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

std::string printed(XMLDocument& doc) {
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return std::string(printer.CStr(), static_cast<size_t>(printer.CStrSize() - 1));
}

XMLElement* newRoot(XMLDocument& doc) {
  XMLElement* root = doc.NewElement("root");
  root->SetAttribute("BTCPP_format", "4");
  doc.InsertFirstChild(root);
  return root;
}

void addModel(XMLDocument& doc, XMLElement* models, const TreeNodeManifest& manifest) {
  XMLElement* element = doc.NewElement(std::string(toString(manifest.type)).c_str());
  element->SetAttribute("ID", manifest.registration_id.c_str());
  for (const auto& [name, info] : manifest.ports) {
    XMLElement* port = doc.NewElement(std::string(toString(info.direction)).c_str());
    port->SetAttribute("name", name.c_str());
    if (!info.type_name.empty()) port->SetAttribute("type", info.type_name.c_str());
    if (info.default_string) port->SetAttribute("default", info.default_string->c_str());
    if (!info.description.empty()) port->SetText(info.description.c_str());
    element->InsertEndChild(port);
  }
  models->InsertEndChild(element);
}

void addNode(XMLDocument& doc, XMLElement* parent, const TreeNode& node, bool metadata) {
  const auto* subtree = dynamic_cast<const SubTreeNode*>(&node);
  XMLElement* element = doc.NewElement(subtree ? "SubTree" : node.registrationName().c_str());
  if (subtree) element->SetAttribute("ID", subtree->subtreeId().c_str());
  if (node.name() != node.registrationName()) element->SetAttribute("name", node.name().c_str());
  if (metadata) {
    element->SetAttribute("_uid", node.uid());
    element->SetAttribute("_fullpath", node.fullPath().c_str());
  }
  for (const auto& [port, value] : node.config().input_ports) {
    element->SetAttribute(port.c_str(), value.c_str());
  }
  for (const auto& [port, value] : node.config().output_ports) {
    element->SetAttribute(port.c_str(), value.c_str());
  }
  parent->InsertEndChild(element);
  if (subtree) return;  // its content is its own <BehaviorTree>
  if (const auto* control = dynamic_cast<const ControlNode*>(&node)) {
    for (const TreeNode* child : control->children()) addNode(doc, element, *child, metadata);
  } else if (const auto* decorator = dynamic_cast<const DecoratorNode*>(&node)) {
    if (decorator->child() != nullptr) addNode(doc, element, *decorator->child(), metadata);
  }
}

}  // namespace

std::string writeTreeNodesModelXml(const BtFactory& factory, bool include_builtin) {
  XMLDocument doc;
  XMLElement* models = doc.NewElement("TreeNodesModel");
  newRoot(doc)->InsertEndChild(models);
  for (const auto& [id, manifest] : factory.manifests()) {
    if (manifest.type == NodeType::SUBTREE) continue;
    if (!include_builtin && factory.isBuiltin(id)) continue;
    addModel(doc, models, manifest);
  }
  return printed(doc);
}

std::string writeTreeToXml(const Tree& tree, bool add_metadata) {
  XMLDocument doc;
  XMLElement* root = newRoot(doc);
  for (const SubtreeInfo& info : tree.subtrees()) {
    XMLElement* bt = doc.NewElement("BehaviorTree");
    bt->SetAttribute("ID", info.tree_id.c_str());
    if (add_metadata) bt->SetAttribute("_fullpath", info.instance_name.c_str());
    root->InsertEndChild(bt);
    const TreeNode* top = tree.rootNode();
    if (!info.instance_name.empty()) {
      // The subtree's root is the child of the SubTree node with this path.
      top = nullptr;
      tree.applyVisitor([&](const TreeNode& node) {
        const auto* sub = dynamic_cast<const SubTreeNode*>(&node);
        if (sub != nullptr && sub->fullPath() == info.instance_name) top = sub->child();
      });
    }
    if (top != nullptr) addNode(doc, bt, *top, add_metadata);
  }
  XMLElement* models = doc.NewElement("TreeNodesModel");
  root->InsertEndChild(models);
  std::set<std::string> written;
  tree.applyVisitor([&](const TreeNode& node) {
    const TreeNodeManifest* manifest = node.config().manifest;
    if (manifest == nullptr || manifest->type == NodeType::SUBTREE) return;
    if (written.insert(manifest->registration_id).second) addModel(doc, models, *manifest);
  });
  return printed(doc);
}

}  // namespace dmsnav::bt
