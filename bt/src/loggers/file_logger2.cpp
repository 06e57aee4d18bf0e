// BT.CPP 4.10 reference: loggers/bt_file_logger_v2.cpp (same byte layout, simulated clock).

#include "dmsnav/bt/file_logger2.hpp"

#include <array>
#include <iterator>

#include "dmsnav/bt/tree_nodes_model.hpp"
#include "dmsnav/core/error.hpp"

namespace dmsnav::bt {

namespace {

constexpr std::string_view kMagic = "BTCPP4-FileLogger2";
constexpr uint8_t kProtocol = 1;
constexpr size_t kRecordSize = 9;

/// Little-endian bytes of the low `bytes` bytes of value (independent of the host order).
void writeLittleEndian(std::ostream& out, uint64_t value, size_t bytes) {
  std::array<char, 8> buffer{};
  for (size_t i = 0; i < bytes; ++i) buffer[i] = static_cast<char>((value >> (8 * i)) & 0xFF);
  out.write(buffer.data(), static_cast<std::streamsize>(bytes));
}

uint64_t readLittleEndian(const std::string& data, size_t offset, size_t bytes) {
  uint64_t value = 0;
  for (size_t i = 0; i < bytes; ++i) {
    value |= static_cast<uint64_t>(static_cast<unsigned char>(data[offset + i])) << (8 * i);
  }
  return value;
}

int64_t toMicroseconds(Time t) { return t.ns / 1000; }

}  // namespace

FileLogger2::FileLogger2(Tree& tree, const std::filesystem::path& path) : StatusChangeLogger(tree) {
  if (path.extension() != ".btlog") {
    throw InputError(path.string(), 0, "path", "a file name ending in .btlog (Groot2 needs it)",
                     path.filename().string());
  }
  file_.open(path, std::ios::binary | std::ios::out | std::ios::trunc);
  if (!file_) throw InputError(path.string(), 0, "path", "a writable file", "cannot open it");
  const std::string xml = writeTreeToXml(tree, true);
  file_.write(kMagic.data(), static_cast<std::streamsize>(kMagic.size()));
  file_.put(static_cast<char>(kProtocol));
  writeLittleEndian(file_, static_cast<uint32_t>(xml.size()), 4);
  file_.write(xml.data(), static_cast<std::streamsize>(xml.size()));
  start_us_ = toMicroseconds(tree.now());
  writeLittleEndian(file_, static_cast<uint64_t>(start_us_), 8);
}

FileLogger2::~FileLogger2() { file_.flush(); }

void FileLogger2::flush() { file_.flush(); }

void FileLogger2::callback(Time time, const TreeNode& node, NodeStatus /*previous*/,
                           NodeStatus status) {
  const int64_t since_start = toMicroseconds(time) - start_us_;
  writeLittleEndian(file_, static_cast<uint64_t>(since_start), 6);
  writeLittleEndian(file_, node.uid(), 2);
  writeLittleEndian(file_, static_cast<uint8_t>(status), 1);
}

BtlogContent readBtlog(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), 0, "file", "a readable .btlog file", "cannot open it");
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string name = path.string();
  auto fail = [&](size_t offset, const std::string& expected, const std::string& found) {
    throw InputError(name, 0, "byte " + std::to_string(offset), expected, found);
  };
  if (data.size() < kMagic.size() + 1 + 4 || data.compare(0, kMagic.size(), kMagic) != 0) {
    fail(0, "the magic \"BTCPP4-FileLogger2\"", "something else");
  }
  BtlogContent content;
  size_t offset = kMagic.size();
  content.protocol = static_cast<uint8_t>(data[offset++]);
  if (content.protocol != kProtocol)
    fail(offset - 1, "protocol 1", std::to_string(content.protocol));
  const uint64_t xml_size = readLittleEndian(data, offset, 4);
  offset += 4;
  if (data.size() < offset + xml_size + 8) {
    fail(offset, "an XML of " + std::to_string(xml_size) + " bytes and a start time",
         std::to_string(data.size() - offset) + " bytes");
  }
  content.xml = data.substr(offset, xml_size);
  offset += xml_size;
  content.start_time_us = static_cast<int64_t>(readLittleEndian(data, offset, 8));
  offset += 8;
  if ((data.size() - offset) % kRecordSize != 0) {
    fail(offset, "whole 9-byte transition records",
         std::to_string(data.size() - offset) + " bytes");
  }
  for (; offset < data.size(); offset += kRecordSize) {
    BtlogTransition t;
    t.time_us = static_cast<int64_t>(readLittleEndian(data, offset, 6));
    t.uid = static_cast<uint16_t>(readLittleEndian(data, offset + 6, 2));
    const uint64_t status = readLittleEndian(data, offset + 8, 1);
    if (status > 4) fail(offset + 8, "a status 0..4", std::to_string(status));
    t.status = static_cast<NodeStatus>(status);
    content.transitions.push_back(t);
  }
  return content;
}

}  // namespace dmsnav::bt
