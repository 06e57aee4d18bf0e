#pragma once
/// String conversion of port values: the customization point `convertFromString<T>`.
///
/// Built in: std::string, bool (BT.CPP's spellings: 0 1 true false TRUE FALSE True False),
/// every integer type (whole string, range checked), float and double (whole string),
/// enums (their integer value; names come from BtFactory::registerScriptingEnum),
/// std::vector<T> of any convertible T written `a;b;c`, std::chrono::milliseconds and
/// dmsnav::Duration (a number with an optional unit ns|us|ms|s; a bare number is milliseconds,
/// as Nav2's server_timeout ports read it), and dmsnav::Pose2D written `x;y;theta`.
///
/// Another layer adds a type by specializing, before the first InputPort<T> that uses it:
///
///   template <> msg::PoseStamped dmsnav::bt::convertFromString<msg::PoseStamped>(
///       std::string_view text);
///
/// A conversion that fails throws ConversionError; the XML loader turns it into an InputError
/// with file and line for constants, getInput() into an error text at tick time.

#include <charconv>
#include <chrono>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <typeinfo>
#include <vector>

#include "dmsnav/core/geometry.hpp"
#include "dmsnav/core/time.hpp"

namespace dmsnav::bt {

/// A string could not be converted to the requested type.
class ConversionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Splits at every `delimiter`; "a;b;" gives {"a", "b", ""}, "" gives {}.
std::vector<std::string_view> splitString(std::string_view text, char delimiter);
/// Removes leading and trailing blanks (space, tab, CR, LF).
std::string_view trimBlanks(std::string_view text);

namespace detail {
template <typename T>
struct IsVector : std::false_type {};
template <typename T, typename A>
struct IsVector<std::vector<T, A>> : std::true_type {};
template <typename T>
inline constexpr bool kDependentFalse = false;

[[noreturn]] void throwConversion(std::string_view text, std::string_view type_name);
long long parseSigned(std::string_view text, std::string_view type_name);
unsigned long long parseUnsigned(std::string_view text, std::string_view type_name);
double parseDouble(std::string_view text);
[[noreturn]] void throwNoConversion(std::string_view text, const char* mangled_type);
}  // namespace detail

/// Converts `text` to T; throws ConversionError. Specialize it for your own types.
template <typename T>
T convertFromString(std::string_view text) {
  if constexpr (std::is_same_v<T, bool>) {
    static_assert(detail::kDependentFalse<T>, "bool has an explicit specialization");
  } else if constexpr (std::is_integral_v<T> && std::is_signed_v<T>) {
    const long long v = detail::parseSigned(text, "integer");
    if (v < static_cast<long long>(std::numeric_limits<T>::min()) ||
        v > static_cast<long long>(std::numeric_limits<T>::max())) {
      detail::throwConversion(text, "integer in range");
    }
    return static_cast<T>(v);
  } else if constexpr (std::is_integral_v<T>) {
    const unsigned long long v = detail::parseUnsigned(text, "unsigned integer");
    if (v > static_cast<unsigned long long>(std::numeric_limits<T>::max())) {
      detail::throwConversion(text, "unsigned integer in range");
    }
    return static_cast<T>(v);
  } else if constexpr (std::is_floating_point_v<T>) {
    return static_cast<T>(detail::parseDouble(text));
  } else if constexpr (std::is_enum_v<T>) {
    return static_cast<T>(convertFromString<std::underlying_type_t<T>>(text));
  } else if constexpr (detail::IsVector<T>::value) {
    T out;
    for (std::string_view part : splitString(text, ';')) {
      out.push_back(convertFromString<typename T::value_type>(part));
    }
    return out;
  } else {
    // Like BT.CPP, a type without conversion is usable (e.g. for outputs); reading a literal
    // of it fails, at load time for constants.
    detail::throwNoConversion(text, typeid(T).name());
  }
}

template <>
bool convertFromString<bool>(std::string_view text);
template <>
std::string convertFromString<std::string>(std::string_view text);
template <>
std::chrono::milliseconds convertFromString<std::chrono::milliseconds>(std::string_view text);
template <>
Duration convertFromString<Duration>(std::string_view text);
template <>
Pose2D convertFromString<Pose2D>(std::string_view text);

/// True for the types whose values convertToString can write.
template <typename T>
inline constexpr bool kHasBuiltinToString =
    std::is_arithmetic_v<T> || std::is_enum_v<T> || std::is_same_v<T, std::string> ||
    std::is_same_v<T, std::chrono::milliseconds> || std::is_same_v<T, Duration> ||
    std::is_same_v<T, Pose2D>;

std::string convertToString(double value);
std::string convertToString(long long value);
std::string convertToString(unsigned long long value);
std::string convertToString(bool value);
std::string convertToString(const Pose2D& value);
std::string convertToString(Duration value);

/// Writes a built-in value so that convertFromString<T> reads it back (shortest round trip for
/// doubles; durations in ms when whole, else in s).
template <typename T>
std::string toPortString(const T& value) {
  if constexpr (std::is_same_v<T, std::string>) {
    return value;
  } else if constexpr (std::is_same_v<T, bool>) {
    return convertToString(value);
  } else if constexpr (std::is_enum_v<T>) {
    return convertToString(static_cast<long long>(value));
  } else if constexpr (std::is_integral_v<T> && std::is_signed_v<T>) {
    return convertToString(static_cast<long long>(value));
  } else if constexpr (std::is_integral_v<T>) {
    return convertToString(static_cast<unsigned long long>(value));
  } else if constexpr (std::is_floating_point_v<T>) {
    return convertToString(static_cast<double>(value));
  } else if constexpr (std::is_same_v<T, std::chrono::milliseconds>) {
    return convertToString(static_cast<long long>(value.count()));
  } else if constexpr (std::is_same_v<T, Duration> || std::is_same_v<T, Pose2D>) {
    return convertToString(value);
  } else {
    static_assert(detail::kDependentFalse<T>, "toPortString: not a built-in type");
  }
}

}  // namespace dmsnav::bt
