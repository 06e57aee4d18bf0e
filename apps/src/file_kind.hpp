#pragma once
// What kind of dmsnav input a file is, from its extension and top-level YAML keys.

#include <filesystem>
#include <string>

namespace dmsnav::app {

enum class FileKind { kScenario, kSuite, kMap, kTree, kParams };

const char* fileKindName(FileKind kind);
/// `.xml` is a tree; a YAML file is a map (`image`), a suite (`scenarios`), a scenario (`robot`)
/// or Nav2 parameters (a Nav2 server section such as `controller_server`). InputError when the
/// file is missing, unreadable, not YAML, or none of these.
FileKind detectFileKind(const std::filesystem::path& file);

}  // namespace dmsnav::app
