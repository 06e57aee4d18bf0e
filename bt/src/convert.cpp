#include "dmsnav/bt/convert.hpp"

#include <cxxabi.h>

#include <cmath>
#include <cstdlib>
#include <memory>

#include "dmsnav/bt/ports.hpp"

namespace dmsnav::bt {

std::vector<std::string_view> splitString(std::string_view text, char delimiter) {
  std::vector<std::string_view> parts;
  if (text.empty()) return parts;
  size_t start = 0;
  while (true) {
    const size_t pos = text.find(delimiter, start);
    if (pos == std::string_view::npos) {
      parts.push_back(text.substr(start));
      return parts;
    }
    parts.push_back(text.substr(start, pos - start));
    start = pos + 1;
  }
}

std::string_view trimBlanks(std::string_view text) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!text.empty() && blank(text.front())) text.remove_prefix(1);
  while (!text.empty() && blank(text.back())) text.remove_suffix(1);
  return text;
}

namespace detail {

void throwConversion(std::string_view text, std::string_view type_name) {
  throw ConversionError("cannot convert '" + std::string(text) + "' to " + std::string(type_name));
}

void throwNoConversion(std::string_view text, const char* mangled_type) {
  throw ConversionError("no string conversion for type " + demangle(mangled_type) +
                        " (specialize dmsnav::bt::convertFromString), cannot read '" +
                        std::string(text) + "'");
}

namespace {
std::string_view stripPlus(std::string_view text) {
  text = trimBlanks(text);
  if (text.size() > 1 && text.front() == '+') text.remove_prefix(1);
  return text;
}
}  // namespace

long long parseSigned(std::string_view text, std::string_view type_name) {
  const std::string_view t = stripPlus(text);
  long long value = 0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (t.empty() || ec != std::errc() || ptr != t.data() + t.size()) {
    throwConversion(text, type_name);
  }
  return value;
}

unsigned long long parseUnsigned(std::string_view text, std::string_view type_name) {
  const std::string_view t = stripPlus(text);
  unsigned long long value = 0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (t.empty() || t.front() == '-' || ec != std::errc() || ptr != t.data() + t.size()) {
    throwConversion(text, type_name);
  }
  return value;
}

double parseDouble(std::string_view text) {
  const std::string_view t = stripPlus(text);
  double value = 0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  // Unlike BT.CPP's std::stod, trailing characters are an error: "1.5m" is a typo.
  if (t.empty() || ec != std::errc() || ptr != t.data() + t.size() || !std::isfinite(value)) {
    throwConversion(text, "a finite number");
  }
  return value;
}

std::string demangle(const char* mangled) {
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> out(
      abi::__cxa_demangle(mangled, nullptr, nullptr, &status), std::free);
  if (status != 0 || !out) return mangled;
  std::string name = out.get();
  if (name == "std::__cxx11::basic_string<char, std::char_traits<char>, std::allocator<char> >") {
    return "std::string";
  }
  return name;
}

}  // namespace detail

template <>
bool convertFromString<bool>(std::string_view text) {
  // BT.CPP 4.x accepts exactly these spellings.
  if (text == "1" || text == "true" || text == "TRUE" || text == "True") return true;
  if (text == "0" || text == "false" || text == "FALSE" || text == "False") return false;
  detail::throwConversion(text, "bool (true/false/1/0)");
}

template <>
std::string convertFromString<std::string>(std::string_view text) {
  return std::string(text);
}

namespace {
/// Splits a number and its unit suffix; the unit defaults to "ms".
int64_t parseDurationNs(std::string_view text) {
  std::string_view t = trimBlanks(text);
  size_t end = t.size();
  while (end > 0 && std::isalpha(static_cast<unsigned char>(t[end - 1]))) --end;
  const std::string_view unit = t.substr(end);
  const double number = detail::parseDouble(t.substr(0, end));
  double scale = 1e6;
  if (unit == "ns") {
    scale = 1.0;
  } else if (unit == "us") {
    scale = 1e3;
  } else if (unit == "ms" || unit.empty()) {
    scale = 1e6;
  } else if (unit == "s") {
    scale = 1e9;
  } else {
    detail::throwConversion(text, "a duration (number with unit ns, us, ms or s)");
  }
  return static_cast<int64_t>(std::llround(number * scale));
}
}  // namespace

template <>
std::chrono::milliseconds convertFromString<std::chrono::milliseconds>(std::string_view text) {
  return std::chrono::milliseconds(parseDurationNs(text) / 1'000'000);
}

template <>
Duration convertFromString<Duration>(std::string_view text) {
  return Duration{parseDurationNs(text)};
}

template <>
Pose2D convertFromString<Pose2D>(std::string_view text) {
  const auto parts = splitString(text, ';');
  if (parts.size() != 3) detail::throwConversion(text, "a pose x;y;theta");
  return Pose2D{detail::parseDouble(parts[0]), detail::parseDouble(parts[1]),
                detail::parseDouble(parts[2])};
}

std::string convertToString(double value) {
  char buffer[64];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return ec == std::errc() ? std::string(buffer, ptr) : std::string("nan");
}

std::string convertToString(long long value) { return std::to_string(value); }
std::string convertToString(unsigned long long value) { return std::to_string(value); }
std::string convertToString(bool value) { return value ? "true" : "false"; }

std::string convertToString(const Pose2D& value) {
  return convertToString(value.x) + ";" + convertToString(value.y) + ";" +
         convertToString(value.theta);
}

std::string convertToString(Duration value) {
  if (value.ns % 1'000'000 == 0) return std::to_string(value.ns / 1'000'000) + "ms";
  return convertToString(value.seconds()) + "s";
}

std::string_view toString(PortDirection direction) {
  switch (direction) {
    case PortDirection::INPUT:
      return "input_port";
    case PortDirection::OUTPUT:
      return "output_port";
    case PortDirection::INOUT:
      return "inout_port";
  }
  return "input_port";
}

}  // namespace dmsnav::bt
