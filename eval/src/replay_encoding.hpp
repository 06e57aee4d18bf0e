#pragma once
// Compact encodings for the replay file: integer streams as base64 of zigzag LEB128 varints of
// successive differences (quantised coordinates change little from one value to the next, so most
// take one byte), grids as base64 of (value, run length <= 255) byte pairs.

#include <cstdint>
#include <string>
#include <vector>

namespace dmsnav::eval {

std::string base64(const std::vector<uint8_t>& bytes);
/// Delta + zigzag + varint + base64.
std::string encodeIntStream(const std::vector<int64_t>& values);
/// Run-length (value, count) pairs + base64.
std::string encodeRunLength(const std::vector<uint8_t>& cells);

}  // namespace dmsnav::eval
