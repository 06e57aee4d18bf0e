#pragma once
/// BehaviorTree.CPP's `.btlog` format (FileLogger2, protocol 1), which Groot2 replays:
///
///   "BTCPP4-FileLogger2"            18 bytes, no terminator
///   protocol                        1 byte, = 1
///   xml_size                        int32, little endian
///   xml                             xml_size bytes: the tree (writeTreeToXml, with _uid)
///   start_time_us                   int64, little endian
///   transitions                     9 bytes each:
///     time_us since start_time_us   6 bytes, little endian
///     node uid                      2 bytes, little endian
///     new status                    1 byte (NodeStatus value)
///
/// BT.CPP stamps with the wall clock; dmsnav writes the tick clock (simulated time) in
/// microseconds, so a log is reproducible.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "dmsnav/bt/loggers.hpp"

namespace dmsnav::bt {

/// Writes a .btlog while the tree runs. The path must end in ".btlog" (as in BT.CPP; Groot2
/// needs it); throws InputError otherwise or when the file cannot be written.
class FileLogger2 : public StatusChangeLogger {
 public:
  FileLogger2(Tree& tree, const std::filesystem::path& path);
  ~FileLogger2() override;
  void flush();

 protected:
  void callback(Time time, const TreeNode& node, NodeStatus previous, NodeStatus status) override;

 private:
  std::ofstream file_;
  int64_t start_us_{0};
};

struct BtlogTransition {
  /// Microseconds since BtlogContent::start_time_us.
  int64_t time_us{0};
  uint16_t uid{0};
  NodeStatus status{NodeStatus::IDLE};
  bool operator==(const BtlogTransition&) const = default;
};

struct BtlogContent {
  uint8_t protocol{0};
  std::string xml{};
  int64_t start_time_us{0};
  std::vector<BtlogTransition> transitions{};
};

/// Decodes a .btlog; throws InputError naming the byte offset of a malformed part.
BtlogContent readBtlog(const std::filesystem::path& path);

}  // namespace dmsnav::bt
