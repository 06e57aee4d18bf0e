#include "dmsnav/core/file_check.hpp"

namespace dmsnav {

std::optional<std::string> regularFileProblem(const std::filesystem::path& file) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(file, ec);
  switch (status.type()) {
    case fs::file_type::regular:
      return std::nullopt;
    case fs::file_type::directory:
      return std::string("a folder");
    case fs::file_type::not_found: {
      const fs::file_status link = fs::symlink_status(file, ec);
      if (link.type() == fs::file_type::symlink) return std::string("a symbolic link to nothing");
      return std::string("no such file");
    }
    case fs::file_type::character:
    case fs::file_type::block:
      return std::string("a device (") + file.string() + ")";
    case fs::file_type::fifo:
      return std::string("a pipe");
    case fs::file_type::socket:
      return std::string("a socket");
    default:
      return ec ? "a path it cannot read (" + ec.message() + ")"
                : std::string("not a regular file");
  }
}

}  // namespace dmsnav
