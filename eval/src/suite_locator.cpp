// Finding the shipped suites/ so `dmsnav eval thesis` works from anywhere with no files given.
#include "dmsnav/eval/eval_command.hpp"

namespace dmsnav::eval {
namespace {

bool holdsSuites(const std::filesystem::path& dir) {
  std::error_code ec;
  return std::filesystem::is_regular_file(dir / "thesis.yaml", ec);
}

}  // namespace

bool isBuiltinSuite(const std::string& name) {
  return name == "thesis" || name == "table7" || name == "table9";
}

std::optional<std::filesystem::path> findSuitesDir(const std::filesystem::path& executable,
                                                   const EnvLookup& env) {
  if (auto data = env("DMSNAV_DATA_DIR")) {
    if (holdsSuites(std::filesystem::path(*data) / "suites")) {
      return std::filesystem::path(*data) / "suites";
    }
  }
  if (!executable.empty()) {
    std::filesystem::path dir = executable.parent_path();
    if (holdsSuites(dir / ".." / "share" / "dmsnav" / "suites")) {
      return (dir / ".." / "share" / "dmsnav" / "suites").lexically_normal();
    }
    for (int level = 0; level <= 6 && !dir.empty(); ++level) {
      if (holdsSuites(dir / "suites")) return dir / "suites";
      if (dir == dir.parent_path()) break;
      dir = dir.parent_path();
    }
  }
#ifdef DMSNAV_EVAL_SOURCE_DIR
  if (holdsSuites(std::filesystem::path(DMSNAV_EVAL_SOURCE_DIR) / "suites")) {
    return std::filesystem::path(DMSNAV_EVAL_SOURCE_DIR) / "suites";
  }
#endif
  return std::nullopt;
}

}  // namespace dmsnav::eval
