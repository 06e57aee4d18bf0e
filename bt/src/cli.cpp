#include "dmsnav/bt/cli.hpp"

#include "dmsnav/bt/tree_nodes_model.hpp"
#include "dmsnav/core/command_line.hpp"
#include "dmsnav/core/error.hpp"
#include "xml/xml_loader.hpp"

namespace dmsnav::bt {
namespace {

constexpr int kOk = 0;
constexpr int kBadInput = 2;

void printWarnings(const BtFactory& factory, std::ostream& err) {
  for (const auto& w : factory.warnings()) err << "warning: " << w << '\n';
}

constexpr const char* kExitCodes = "Exit codes: 0 fine, 2 bad input, 1 internal error.";

int models(const std::vector<std::string>& args, BtFactory& factory, std::ostream& out) {
  CommandLine cli("dmsnav bt models", "[--all]",
                  "Prints the TreeNodesModel XML (Groot2) of the registered nodes.");
  bool all = false;
  cli.flag("--all", all, "include BT.CPP's built-in nodes");
  cli.footer(kExitCodes);
  if (!cli.parse(args, out)) return kOk;
  out << writeTreeNodesModelXml(factory, all);
  return kOk;
}

int validate(const std::vector<std::string>& args, BtFactory& factory, std::ostream& out,
             std::ostream& err) {
  CommandLine cli("dmsnav bt validate", "FILE...",
                  "Loads each tree as a run builds it: nodes, ports, required ports, subtrees.");
  std::vector<std::string> files;
  cli.positionals("FILE", files, 1, 0, "behavior-tree XML files (BT.CPP v3 or v4)");
  cli.footer(kExitCodes);
  if (!cli.parse(args, out)) return kOk;
  int bad = 0;
  for (const std::string& file : files) {
    try {
      factory.validateFile(file);
    } catch (const InputError& e) {
      printError(err, e);
      ++bad;
      continue;
    }
    printWarnings(factory, err);
    out << file << ": ok\n";
  }
  return bad == 0 ? kOk : kBadInput;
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
  CommandLine cli("dmsnav bt print", "FILE",
                  "Prints a tree's structure with the line of each node.");
  std::vector<std::string> files;
  cli.positionals("FILE", files, 1, 1, "a behavior-tree XML file");
  cli.footer(kExitCodes);
  if (!cli.parse(args, out)) return kOk;
  try {
    factory.validateFile(files.front());
    const ParsedDocument document = loadXmlFile(files.front(), factory.manifests());
    for (const auto& [id, tree] : document.trees) {
      out << "BehaviorTree " << id << (id == document.main_tree ? " (main)" : "") << "  ("
          << tree.file << ":" << tree.line << ")\n";
      printElement(tree.root, 1, out);
    }
  } catch (const InputError& e) {
    printError(err, e);
    return kBadInput;
  }
  printWarnings(factory, err);
  return kOk;
}

}  // namespace

int runBtCommand(const std::vector<std::string>& args, BtFactory& factory, std::ostream& out,
                 std::ostream& err) {
  const std::string usage =
      "Usage: dmsnav bt models [--all]\n"
      "       dmsnav bt validate FILE...\n"
      "       dmsnav bt print FILE\n"
      "Each takes --help.\n";
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    out << usage;
    return kOk;
  }
  const std::vector<std::string> rest(args.empty() ? args.end() : args.begin() + 1, args.end());
  try {
    if (args.empty()) {
      throw InputError("dmsnav bt", 0, "command", "models, validate or print (dmsnav bt --help)",
                       "nothing");
    }
    if (args[0] == "models") return models(rest, factory, out);
    if (args[0] == "validate") return validate(rest, factory, out, err);
    if (args[0] == "print") return print(rest, factory, out, err);
    throw InputError("dmsnav bt", 0, "command", "models, validate or print (dmsnav bt --help)",
                     "'" + args[0] + "'");
  } catch (const InputError& e) {
    printError(err, e);
    return kBadInput;
  }
}

}  // namespace dmsnav::bt
