#include "replay_encoding.hpp"

namespace dmsnav::eval {

std::string base64(const std::vector<uint8_t>& bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const uint32_t a = bytes[i];
    const uint32_t b = i + 1 < bytes.size() ? bytes[i + 1] : 0;
    const uint32_t c = i + 2 < bytes.size() ? bytes[i + 2] : 0;
    const uint32_t triple = (a << 16) | (b << 8) | c;
    out += kAlphabet[(triple >> 18) & 63];
    out += kAlphabet[(triple >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(triple >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[triple & 63] : '=';
  }
  return out;
}

std::string encodeIntStream(const std::vector<int64_t>& values, std::size_t stride) {
  std::vector<uint8_t> bytes;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const int64_t delta = values[i] - (i >= stride ? values[i - stride] : 0);
    uint64_t zigzag = (static_cast<uint64_t>(delta) << 1) ^ static_cast<uint64_t>(delta >> 63);
    do {
      uint8_t byte = zigzag & 0x7F;
      zigzag >>= 7;
      if (zigzag != 0) byte |= 0x80;
      bytes.push_back(byte);
    } while (zigzag != 0);
  }
  return base64(bytes);
}

std::string encodeRunLength(const std::vector<uint8_t>& cells) {
  std::vector<uint8_t> bytes;
  std::size_t i = 0;
  while (i < cells.size()) {
    std::size_t run = 1;
    while (i + run < cells.size() && run < 255 && cells[i + run] == cells[i]) ++run;
    bytes.push_back(cells[i]);
    bytes.push_back(static_cast<uint8_t>(run));
    i += run;
  }
  return base64(bytes);
}

}  // namespace dmsnav::eval
