#include "dmsnav/eval/results_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "dmsnav/core/error.hpp"
#include "dmsnav/eval/result_json.hpp"

namespace dmsnav::eval {

ResultsFileContents readResultsFile(const std::filesystem::path& file) {
  ResultsFileContents contents;
  std::ifstream in(file, std::ios::binary);
  if (!in) return contents;
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  std::size_t start = 0;
  int line_number = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) {
      contents.partial_tail = true;
      break;
    }
    ++line_number;
    std::string line = text.substr(start, end - start);
    start = end + 1;
    contents.complete_bytes = start;
    if (line.empty()) continue;
    try {
      // Order-preserving parse: `dmsnav merge` writes the episodes it read, and must write the
      // lines they came from, not their expectations and event fields sorted by key.
      contents.results.push_back(episodeFromJson(nlohmann::ordered_json::parse(line)));
    } catch (const nlohmann::json::exception& e) {
      throw InputError(file.string(), line_number, "", "one episode as JSON per line", e.what());
    } catch (const InputError& e) {
      throw InputError(file.string(), line_number, e.field(), e.expected(), e.found());
    }
    contents.lines.push_back(std::move(line));
  }
  return contents;
}

ResultsWriter::ResultsWriter(const std::filesystem::path& file, std::size_t keep_bytes)
    : file_(file) {
  fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0 || ::ftruncate(fd_, static_cast<off_t>(keep_bytes)) != 0) {
    throw InputError(file.string(), 0, "", "a writable results file", std::strerror(errno));
  }
}

ResultsWriter::~ResultsWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void ResultsWriter::append(const std::string& line) {
  const std::string text = line + "\n";
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd_, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      throw std::runtime_error("writing " + file_.string() + ": " + std::strerror(errno));
    }
    written += static_cast<std::size_t>(n);
  }
}

}  // namespace dmsnav::eval
