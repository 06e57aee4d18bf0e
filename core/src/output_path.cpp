#include "dmsnav/core/output_path.hpp"

#include <unistd.h>

#include <fstream>

#include "dmsnav/core/error.hpp"

namespace dmsnav {
namespace fs = std::filesystem;
namespace {

std::string shown(const fs::path& path) { return path.empty() ? std::string(".") : path.string(); }

void probe(const fs::path& dir, const fs::path& named, const std::string& option,
           const std::string& expected) {
  const fs::path file = dir / (".dmsnav-write-probe-" + std::to_string(::getpid()));
  {
    std::ofstream os(file);
    if (!os) throw InputError(shown(named), 0, option, expected, "a folder it cannot write in");
  }
  std::error_code ec;
  fs::remove(file, ec);
}

void makeFolder(const fs::path& dir, const fs::path& named, const std::string& option,
                const std::string& expected) {
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) {
      throw InputError(shown(named), 0, option, expected,
                       shown(dir) + " exists and is not a folder");
    }
    return;
  }
  fs::create_directories(dir, ec);
  if (ec) {
    throw InputError(shown(named), 0, option, expected,
                     "cannot create " + shown(dir) + ": " + ec.message());
  }
}

}  // namespace

void requireWritableFolder(const fs::path& dir, const std::string& option) {
  const std::string expected = "a folder dmsnav can write";
  makeFolder(dir, dir, option, expected);
  probe(dir, dir, option, expected);
}

void requireWritableFile(const fs::path& file, const std::string& option) {
  const std::string expected = "a file dmsnav can write";
  std::error_code ec;
  if (file.empty() || fs::is_directory(file, ec)) {
    throw InputError(shown(file), 0, option, expected, file.empty() ? "nothing" : "a folder");
  }
  const fs::path parent = file.parent_path();
  const fs::path dir = parent.empty() ? fs::path(".") : parent;
  makeFolder(dir, file, option, expected);
  probe(dir, file, option, expected);
}

}  // namespace dmsnav
