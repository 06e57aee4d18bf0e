#include "file_kind.hpp"

#include <array>
#include <fstream>
#include <sstream>
#include <string_view>

#include "dmsnav/core/error.hpp"
#include "dmsnav/core/yaml.hpp"
#include "dmsnav/eval/suite.hpp"

namespace dmsnav::app {
namespace {

// Top-level sections of a Nav2 parameter file (nav2_bringup's nav2_params.yaml).
constexpr std::array<std::string_view, 12> kNav2Sections{"controller_server",
                                                         "planner_server",
                                                         "local_costmap",
                                                         "global_costmap",
                                                         "behavior_server",
                                                         "bt_navigator",
                                                         "amcl",
                                                         "map_server",
                                                         "velocity_smoother",
                                                         "waypoint_follower",
                                                         "smoother_server",
                                                         "collision_monitor"};

}  // namespace

const char* fileKindName(FileKind kind) {
  switch (kind) {
    case FileKind::kScenario:
      return "scenario";
    case FileKind::kSuite:
      return "suite";
    case FileKind::kMap:
      return "map";
    case FileKind::kTree:
      return "behavior tree";
    case FileKind::kParams:
      return "Nav2 parameters";
  }
  return "unknown";
}

FileKind detectFileKind(const std::filesystem::path& file) {
  if (file.extension() == ".xml") return FileKind::kTree;
  std::ifstream in(file);
  if (!in) loadYamlFile(file);  // throws the loader's missing / unreadable file error
  std::ostringstream text;
  text << in.rdbuf();
  // Suites may spell vary keys as SPEC 4 does (`{pedestrians[*].speed: ...}`), which plain YAML
  // reads as an alias; the suite loader's quoting is harmless for every other kind.
  const YamlNode root = loadYamlString(eval::quoteFlowVaryKeys(text.str()), file.string());
  if (!root.isMap()) root.fail("a YAML mapping (scenario, suite, map or Nav2 parameters)");
  if (root.has("image")) return FileKind::kMap;
  if (root.has("scenarios")) return FileKind::kSuite;
  if (root.has("robot")) return FileKind::kScenario;
  for (auto section : kNav2Sections) {
    if (root.has(section)) return FileKind::kParams;
  }
  throw InputError(file.string(), root.line(), "",
                   "a scenario (with 'robot'), a suite (with 'scenarios'), a map (with 'image') "
                   "or Nav2 parameters (with e.g. 'controller_server')",
                   "none of these keys");
}

}  // namespace dmsnav::app
