#pragma once
/// Helpers shared by the libFuzzer targets (docs/fuzzing.md): a per-process scratch folder for
/// loaders that only take a path, and a sandbox in which the project's data folders sit where a
/// scenario's or a suite's relative paths look for them.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace dmsnav::fuzz {

/// A folder of this process under the system's temp folder, removed at exit. Several fuzzers (or
/// libFuzzer's -jobs workers) never share one.
class ScratchDir {
 public:
  explicit ScratchDir(std::string_view target) {
    path_ = std::filesystem::temp_directory_path() /
            ("dmsnav-fuzz-" + std::string(target) + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
    registerRemoval(path_);
  }

  const std::filesystem::path& path() const { return path_; }

  /// Writes `size` bytes to `name` in the folder (replacing it) and returns its path.
  std::filesystem::path write(const std::string& name, const uint8_t* data,
                              std::size_t size) const {
    return write(name, std::string_view(reinterpret_cast<const char*>(data), size));
  }
  std::filesystem::path write(const std::string& name, std::string_view bytes) const {
    const std::filesystem::path file = path_ / name;
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) std::abort();  // the harness itself failed: not a finding in the code under test
    return file;
  }

 private:
  static void registerRemoval(const std::filesystem::path& path) {
    static std::filesystem::path to_remove;
    to_remove = path;
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(to_remove, ec);
    });
  }

  std::filesystem::path path_;
};

/// A scratch folder laid out as root/a/b/c/d, with the repository's data folders (worlds,
/// scenarios, suites, params, trees) linked at root, a, b and c, and the files of the eval tests'
/// data (eval/test/data and its suite/ folder) linked into d. A document at d/x.yaml finds `../X`
/// up to `../../../../X` and its siblings as the real ones do from scenarios/house,
/// scenarios/house/extra, suites/ and eval/test/data/suite, so real files are seeds as they are.
class Sandbox {
 public:
  explicit Sandbox(std::string_view target) : scratch_(target) {
    const std::filesystem::path source = DMSNAV_SOURCE_DIR;
    const std::filesystem::path root = scratch_.path();
    here_ = root / "a" / "b" / "c" / "d";
    std::filesystem::create_directories(here_);
    for (const auto& dir : {root, root / "a", root / "a" / "b", root / "a" / "b" / "c"}) {
      for (const char* name : {"worlds", "scenarios", "suites", "params", "trees"}) {
        if (std::filesystem::exists(source / name)) {
          std::filesystem::create_directory_symlink(source / name, dir / name);
        }
      }
    }
    for (const auto& data : {source / "eval" / "test" / "data", source / "eval/test/data/suite"}) {
      if (!std::filesystem::is_directory(data)) continue;
      for (const auto& entry : std::filesystem::directory_iterator(data)) {
        const auto link = here_ / entry.path().filename();
        if (entry.is_regular_file() && !std::filesystem::exists(link)) {
          std::filesystem::create_symlink(entry.path(), link);
        }
      }
    }
  }

  /// The folder documents are placed in (or taken to be in).
  const std::filesystem::path& here() const { return here_; }
  const ScratchDir& scratch() const { return scratch_; }

 private:
  ScratchDir scratch_;
  std::filesystem::path here_;
};

}  // namespace dmsnav::fuzz
