#pragma once
// Reads BehaviorTree.CPP XML files (v4, and v3 as Nav2 Humble writes them) into a
// ParsedDocument: includes resolved (cycles are an error), v3 names normalised with warnings,
// and BT.CPP 4.10's structural checks (known node names, children counts) applied.

#include <filesystem>
#include <map>
#include <string>

#include "dmsnav/bt/tree_node.hpp"
#include "xml/parsed_document.hpp"

namespace dmsnav::bt {

/// Loads a file and its includes; `models` are the registered node types. Throws InputError.
ParsedDocument loadXmlFile(const std::filesystem::path& path,
                           const std::map<std::string, TreeNodeManifest>& models);
/// Loads XML text; includes are relative to the working directory. `source_name` names the
/// text in errors.
ParsedDocument loadXmlText(const std::string& text, const std::string& source_name,
                           const std::map<std::string, TreeNodeManifest>& models);

}  // namespace dmsnav::bt
