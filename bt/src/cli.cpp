#include "dmsnav/bt/cli.hpp"

#include "dmsnav/bt/tree_nodes_model.hpp"
#include "xml/xml_loader.hpp"

namespace dmsnav::bt {
namespace {

constexpr int kOk = 0;
constexpr int kBadInput = 2;

void usage(std::ostream& err) {
  err << "usage: dmsnav bt models [--all]\n"
         "       dmsnav bt validate FILE...\n"
         "       dmsnav bt print FILE\n";
}

void printWarnings(const BtFactory& factory, std::ostream& err) {
  for (const auto& w : factory.warnings()) err << "warning: " << w << '\n';
}

int models(const std::vector<std::string>& args, BtFactory& factory, std::ostream& out,
           std::ostream& err) {
  if (args.size() > 2 || (args.size() == 2 && args[1] != "--all")) {
    usage(err);
    return kBadInput;
  }
  out << writeTreeNodesModelXml(factory, args.size() == 2);
  return kOk;
}

int validate(const std::vector<std::string>& args, BtFactory& factory, std::ostream& out,
             std::ostream& err) {
  if (args.size() < 2) {
    usage(err);
    return kBadInput;
  }
  for (size_t i = 1; i < args.size(); ++i) {
    try {
      factory.validateFile(args[i]);
    } catch (const InputError& e) {
      err << e.what() << '\n';
      return kBadInput;
    }
    printWarnings(factory, err);
    out << args[i] << ": ok\n";
  }
  return kOk;
}

void printElement(const XmlElement& e, int depth, std::ostream& out) {
  out << std::string(2 * static_cast<size_t>(depth), ' ') << (e.is_subtree ? "SubTree " : "")
      << e.id;
  for (const auto& a : e.attributes) {
    if (a.name == "name") {
      out << " \"" << a.value << '"';
    } else {
      out << ' ' << a.name << '=' << a.value;
    }
  }
  out << "  (line " << e.line << ")\n";
  for (const auto& child : e.children) printElement(child, depth + 1, out);
}

int print(const std::vector<std::string>& args, BtFactory& factory, std::ostream& out,
          std::ostream& err) {
  if (args.size() != 2) {
    usage(err);
    return kBadInput;
  }
  try {
    factory.validateFile(args[1]);
    const ParsedDocument document = loadXmlFile(args[1], factory.manifests());
    for (const auto& [id, tree] : document.trees) {
      out << "BehaviorTree " << id << (id == document.main_tree ? " (main)" : "") << "  ("
          << tree.file << ":" << tree.line << ")\n";
      printElement(tree.root, 1, out);
    }
  } catch (const InputError& e) {
    err << e.what() << '\n';
    return kBadInput;
  }
  printWarnings(factory, err);
  return kOk;
}

}  // namespace

int runBtCommand(const std::vector<std::string>& args, BtFactory& factory, std::ostream& out,
                 std::ostream& err) {
  if (args.empty()) {
    usage(err);
    return kBadInput;
  }
  if (args[0] == "models") return models(args, factory, out, err);
  if (args[0] == "validate") return validate(args, factory, out, err);
  if (args[0] == "print") return print(args, factory, out, err);
  err << "dmsnav bt: unknown command '" << args[0] << "'\n";
  usage(err);
  return kBadInput;
}

}  // namespace dmsnav::bt
