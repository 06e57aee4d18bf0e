#pragma once
// Compact encodings for the replay file: integer streams as base64 of zigzag LEB128 varints of
// successive differences (quantised coordinates change little from one value to the next, so most
// take one byte), grids as base64 of (value, run length <= 255) byte pairs.

#include <cstdint>
#include <string>
#include <vector>

namespace dmsnav::eval {

std::string base64(const std::vector<uint8_t>& bytes);
/// Delta + zigzag + varint + base64. With `stride` k each value is coded against the one k places
/// before it, so interleaved x, y pairs (k = 2) are coded per coordinate.
std::string encodeIntStream(const std::vector<int64_t>& values, std::size_t stride = 1);
/// Run-length (value, count) pairs + base64.
std::string encodeRunLength(const std::vector<uint8_t>& cells);

}  // namespace dmsnav::eval
