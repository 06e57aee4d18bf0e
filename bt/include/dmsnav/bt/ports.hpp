#pragma once
/// Port declarations (BT.CPP's InputPort / OutputPort / BidirectionalPort and PortsList).

#include <any>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <typeindex>
#include <utility>

#include "dmsnav/bt/convert.hpp"
#include "dmsnav/bt/node_status.hpp"

namespace dmsnav::bt {

enum class PortDirection { INPUT, OUTPUT, INOUT };

/// "input_port", "output_port", "inout_port" (the TreeNodesModel tags).
std::string_view toString(PortDirection direction);

/// Converts a string to a std::any holding the port's type; throws ConversionError.
using StringToAny = std::function<std::any(std::string_view)>;

/// Everything known about one port of a node model.
struct PortInfo {
  PortDirection direction{PortDirection::INPUT};
  /// The C++ type; typeid(void) means "any type" (a model without implementation, or a port
  /// declared without a type).
  std::type_index type{typeid(void)};
  /// Readable type name for TreeNodesModel ("double", "std::string", "dmsnav::msg::Path").
  std::string type_name{};
  std::string description{};
  /// The default as written in XML (a literal or a `{key}` reference), when there is one.
  std::optional<std::string> default_string{};
  /// The default as a typed value, when it was given as a T rather than a string.
  std::any default_value{};
  /// Converts a literal for this port; empty for types without a string conversion.
  StringToAny converter{};
  /// The type is an enum, so scripting-enum names are accepted as literals.
  bool is_enum{false};
  /// The node cannot run without a value here (dmsnav's addition to BT.CPP's model, see
  /// Required()): a tree that gives none and has no default is rejected when it is built, so
  /// `bt validate` refuses what would fail at the first tick.
  bool required{false};

  bool hasDefault() const { return default_string.has_value() || default_value.has_value(); }
};

/// Ports by name; ordered so that exports and error messages are deterministic.
using PortsList = std::map<std::string, PortInfo>;

/// A readable name of T: built-ins by their usual names, others demangled.
template <typename T>
std::string typeName();

namespace detail {
std::string demangle(const char* mangled);

template <typename T>
std::any convertToAny(std::string_view text) {
  return std::any(convertFromString<T>(text));
}

template <typename T>
PortInfo makePortInfo(PortDirection direction, std::string_view description) {
  PortInfo info;
  info.direction = direction;
  info.description = std::string(description);
  if constexpr (!std::is_void_v<T>) {
    info.type = std::type_index(typeid(T));
    info.type_name = typeName<T>();
    info.converter = &convertToAny<T>;
    info.is_enum = std::is_enum_v<T>;
  }
  return info;
}

template <typename T, typename D>
void setDefault(PortInfo& info, D&& value) {
  using Given = std::decay_t<D>;
  if constexpr (std::is_convertible_v<Given, std::string_view> && !std::is_same_v<T, bool>) {
    // A string default is kept as text and converted like an XML attribute, so a default
    // can also be a blackboard reference such as "{goal}" (BT.CPP does the same).
    info.default_string = std::string(std::string_view(value));
  } else {
    const T typed = static_cast<T>(std::forward<D>(value));
    if constexpr (std::is_same_v<T, NodeStatus>) {
      info.default_string = std::string(toString(typed));
    } else if constexpr (kHasBuiltinToString<T>) {
      info.default_string = toPortString<T>(typed);
    }
    info.default_value = std::any(typed);
  }
}
}  // namespace detail

template <typename T>
std::string typeName() {
  if constexpr (std::is_same_v<T, std::string>) {
    return "std::string";
  } else if constexpr (std::is_same_v<T, std::chrono::milliseconds>) {
    return "std::chrono::milliseconds";
  } else if constexpr (std::is_same_v<T, NodeStatus>) {
    return "BT::NodeStatus";
  } else {
    return detail::demangle(typeid(T).name());
  }
}

/// An input port without default. T = void accepts any type (no conversion check).
template <typename T = void>
std::pair<std::string, PortInfo> InputPort(std::string_view name,
                                           std::string_view description = {}) {
  return {std::string(name), detail::makePortInfo<T>(PortDirection::INPUT, description)};
}

/// An input port with a default: a T, or a string converted like an XML attribute.
template <typename T, typename D>
std::pair<std::string, PortInfo> InputPort(std::string_view name, D&& default_value,
                                           std::string_view description) {
  auto port = InputPort<T>(name, description);
  detail::setDefault<T>(port.second, std::forward<D>(default_value));
  return port;
}

/// Marks a port without default as one the node cannot run without, e.g.
/// `Required(InputPort<int>("num_cycles", ...))` (BT.CPP's Repeat throws at its first tick when
/// num_cycles is missing; here the tree is refused when built, with its file and line).
inline std::pair<std::string, PortInfo> Required(std::pair<std::string, PortInfo> port) {
  port.second.required = true;
  return port;
}

template <typename T = void>
std::pair<std::string, PortInfo> OutputPort(std::string_view name,
                                            std::string_view description = {}) {
  return {std::string(name), detail::makePortInfo<T>(PortDirection::OUTPUT, description)};
}

/// An output port whose default is the blackboard key it writes, e.g. "{path}".
template <typename T>
std::pair<std::string, PortInfo> OutputPort(std::string_view name, std::string_view default_key,
                                            std::string_view description) {
  auto port = OutputPort<T>(name, description);
  port.second.default_string = std::string(default_key);
  return port;
}

template <typename T = void>
std::pair<std::string, PortInfo> BidirectionalPort(std::string_view name,
                                                   std::string_view description = {}) {
  return {std::string(name), detail::makePortInfo<T>(PortDirection::INOUT, description)};
}

template <typename T, typename D>
std::pair<std::string, PortInfo> BidirectionalPort(std::string_view name, D&& default_value,
                                                   std::string_view description) {
  auto port = BidirectionalPort<T>(name, description);
  detail::setDefault<T>(port.second, std::forward<D>(default_value));
  return port;
}

}  // namespace dmsnav::bt
