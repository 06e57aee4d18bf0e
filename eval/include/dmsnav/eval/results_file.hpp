#pragma once
/// results.jsonl: one episode per line (SPEC 11.1), appended and flushed as episodes finish so a
/// killed campaign keeps every finished episode.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "dmsnav/eval/episode.hpp"

namespace dmsnav::eval {

struct ResultsFileContents {
  std::vector<EpisodeResult> results{};
  std::vector<std::string> lines{};  ///< the raw lines, parallel to results
  /// Bytes up to the end of the last complete line; a campaign killed mid-write leaves a partial
  /// last line, which resuming cuts off here.
  std::size_t complete_bytes{0};
  bool partial_tail{false};
};

/// Reads a results file (a missing file reads as empty). A complete line that is not an episode
/// is InputError with the file and line: the file was edited or mixed up, not cut short.
ResultsFileContents readResultsFile(const std::filesystem::path& file);

/// Appends whole lines with one write(2) each (no stdio buffer to lose when killed).
class ResultsWriter {
 public:
  /// Opens `file` for appending after cutting it to `keep_bytes` (0: start empty).
  ResultsWriter(const std::filesystem::path& file, std::size_t keep_bytes);
  ~ResultsWriter();
  ResultsWriter(const ResultsWriter&) = delete;
  ResultsWriter& operator=(const ResultsWriter&) = delete;

  /// Writes `line` and a newline.
  void append(const std::string& line);

 private:
  int fd_{-1};
  std::filesystem::path file_;
};

}  // namespace dmsnav::eval
