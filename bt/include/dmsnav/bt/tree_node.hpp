#pragma once
/// TreeNode: the base of every node (BT.CPP 4.x TreeNode), with ports, status and the tick
/// protocol including pre/post conditions.

#include <any>
#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "dmsnav/bt/blackboard.hpp"
#include "dmsnav/bt/clock.hpp"
#include "dmsnav/bt/expected.hpp"
#include "dmsnav/bt/node_status.hpp"
#include "dmsnav/bt/ports.hpp"

namespace dmsnav::bt {

class TreeNode;

/// What the factory knows about a registered node type: kind, XML name and ports.
struct TreeNodeManifest {
  NodeType type{NodeType::UNDEFINED};
  std::string registration_id{};
  PortsList ports{};
  std::string description{};
};

/// Called on every status change: (tick-clock time, node, previous status, new status).
using StatusObserver = std::function<void(Time, const TreeNode&, NodeStatus, NodeStatus)>;

/// State shared by all nodes of one tree: clock, wake-up flag, observers, scripting enums.
/// Held by shared_ptr because loggers may outlive the tree; they keep a weak_ptr.
struct TreeContext {
  ClockFn clock{};
  bool wake_up_requested{false};
  std::map<int, StatusObserver> observers{};
  int next_observer_id{1};
  std::map<std::string, int64_t> enums{};

  Time now() const { return clock ? clock() : Time{}; }
};

/// Pre-conditions in the order BT.CPP evaluates them.
enum class PreCond { FAILURE_IF = 0, SUCCESS_IF, SKIP_IF, WHILE_TRUE, COUNT };
/// Post-conditions (scripts run after the node completes or is halted).
enum class PostCond { ON_HALTED = 0, ON_FAILURE, ON_SUCCESS, ALWAYS, COUNT };

/// "_failureIf", "_successIf", "_skipIf", "_while".
std::string_view toString(PreCond cond);
/// "_onHalted", "_onFailure", "_onSuccess", "_post".
std::string_view toString(PostCond cond);

/// A script compiled at load time (defined in the implementation).
class ScriptProgram;

/// What a node is built with. Filled by the XML loader; tests may fill it by hand.
struct NodeConfig {
  Blackboard* blackboard{nullptr};
  /// Port name -> text from XML (a literal, `{key}`, `{=}` or `{@key}`); defaults included.
  std::map<std::string, std::string> input_ports{};
  std::map<std::string, std::string> output_ports{};
  const TreeNodeManifest* manifest{nullptr};
  /// Unique id within the tree, 1-based in creation (depth-first) order.
  uint16_t uid{0};
  /// Unique path, e.g. "NavigateRecovery/ComputePathToPose" or "Sequence::3".
  std::string path{};
  /// Literals converted once at load time, by port name.
  std::map<std::string, std::any> parsed_literals{};
  /// Compiled condition scripts (shared: immutable after load, copied with the config).
  std::array<std::shared_ptr<const ScriptProgram>, static_cast<size_t>(PreCond::COUNT)>
      pre_conditions{};
  std::array<std::shared_ptr<const ScriptProgram>, static_cast<size_t>(PostCond::COUNT)>
      post_conditions{};
  /// The tree's shared state; null for a node built outside a tree (then now() is Time{}).
  std::shared_ptr<TreeContext> context{};
  /// XML file and line the node came from (0 when unknown), for error messages.
  std::string file{};
  int line{0};
};

/// A node's exception, wrapped with the node's full path (BT.CPP's NodeExecutionError).
class NodeExecutionError : public std::runtime_error {
 public:
  NodeExecutionError(std::string node_path, const std::string& message);
  const std::string& nodePath() const { return node_path_; }

 private:
  std::string node_path_;
};

/// Thrown by a node constructor to reject the value of one of its ports; the loader reports
/// it at that attribute's file and line.
class PortValueError : public std::runtime_error {
 public:
  PortValueError(std::string port, const std::string& message)
      : std::runtime_error(message), port_(std::move(port)) {}
  const std::string& port() const { return port_; }

 private:
  std::string port_;
};

/// True for "{key}" (at least one character between the braces).
bool isBlackboardPointer(std::string_view text);
/// The key of a port value: `{key}` -> key, `{=}` -> port_name, `{@key}` -> "@key"; nullopt
/// for a literal.
std::optional<std::string> remappedKey(std::string_view port_name, std::string_view text);

class TreeNode {
 public:
  TreeNode(std::string name, NodeConfig config);
  virtual ~TreeNode() = default;
  TreeNode(const TreeNode&) = delete;
  TreeNode& operator=(const TreeNode&) = delete;

  /// Runs pre-conditions, tick(), post-conditions and records the status; a node exception
  /// comes out as NodeExecutionError naming this node's path.
  virtual NodeStatus executeTick();
  /// Halts the node (halt()) and runs `_onHalted`.
  void haltNode();
  /// Stops a RUNNING node; leaves reset to IDLE. Controls and decorators halt their children.
  virtual void halt() = 0;
  virtual NodeType type() const = 0;

  NodeStatus status() const { return status_; }
  /// Back to IDLE (reported to observers like any change).
  void resetStatus();

  const std::string& name() const { return name_; }
  const std::string& fullPath() const { return config_.path; }
  /// The XML/registration ID ("Sequence", "ComputePathToPose").
  const std::string& registrationName() const;
  uint16_t uid() const { return config_.uid; }
  const NodeConfig& config() const { return config_; }
  NodeConfig& config() { return config_; }
  Blackboard* blackboard() const { return config_.blackboard; }

  /// Reads an input port: the XML literal (parsed at load), a blackboard entry (strings
  /// converted to T), or the declared default. An error text when none applies.
  template <typename T>
  Expected<T> getInput(const std::string& key) const;
  template <typename T>
  Result getInput(const std::string& key, T& destination) const;
  /// Writes an output port to the blackboard entry it is remapped to.
  template <typename T>
  Result setOutput(const std::string& key, const T& value);

  /// The tick clock's time (simulated); Time{} outside a tree.
  Time now() const;
  /// Asks the tree to tick again at once (tickOnce re-ticks while RUNNING).
  void emitWakeUpSignal();

 protected:
  virtual NodeStatus tick() = 0;
  /// Records a new status (not IDLE: use resetStatus) and notifies observers on change.
  void setStatus(NodeStatus status);

 private:
  std::optional<NodeStatus> checkPreConditions();
  void runPostConditions(NodeStatus status);
  void runScript(const ScriptProgram* program);
  void notify(NodeStatus previous, NodeStatus next);
  /// The stored value for an input port; null for a literal that was not parsed at load.
  /// `text` is the port's XML text (null for a typed default), `bb_key` the blackboard key it
  /// refers to (empty for a literal).
  Expected<const std::any*> findInputValue(const std::string& key, const std::string*& text,
                                           std::string_view& bb_key) const;

  std::string name_;
  NodeConfig config_;
  NodeStatus status_{NodeStatus::IDLE};
};

// ---- implementation ----

template <typename T>
Expected<T> TreeNode::getInput(const std::string& key) const {
  const std::string* text = nullptr;
  std::string_view bb_key;
  auto found = findInputValue(key, text, bb_key);
  if (!found) return Unexpected(found.error());
  const bool literal = text != nullptr && bb_key.empty();
  if constexpr (std::is_same_v<T, std::string>) {
    if (literal) return *text;  // the XML text itself, not a re-formatted parsed value
  }
  const std::any* value = *found;
  if (value == nullptr) {
    // A literal that was not parsed at load (the port has no converter for its type).
    try {
      return convertFromString<T>(*text);
    } catch (const std::exception& e) {
      return Unexpected("getInput(" + key + ") of node " + fullPath() + ": " + e.what());
    }
  }
  if constexpr (std::is_enum_v<T>) {
    // Enum names registered for scripts are also valid port values (BT.CPP 4.x).
    if (const auto* name = std::any_cast<std::string>(value); name && config_.context) {
      auto it = config_.context->enums.find(*name);
      if (it != config_.context->enums.end()) return static_cast<T>(it->second);
    }
  }
  auto result = anyCast<T>(*value);
  if (!result) {
    return Unexpected(
        "getInput(" + key + ") of node " + fullPath() +
        (bb_key.empty() ? std::string{} : " (blackboard [" + std::string(bb_key) + "])") + ": " +
        result.error());
  }
  return result;
}

template <typename T>
Result TreeNode::getInput(const std::string& key, T& destination) const {
  auto result = getInput<T>(key);
  if (!result) return Unexpected(result.error());
  destination = std::move(result.value());
  return std::monostate{};
}

template <typename T>
Result TreeNode::setOutput(const std::string& key, const T& value) {
  auto it = config_.output_ports.find(key);
  if (it == config_.output_ports.end()) {
    return Unexpected("setOutput(" + key + ") of node " + fullPath() +
                      ": the port is not connected (no output port with this name)");
  }
  auto bb_key = remappedKey(key, it->second);
  if (!bb_key) {
    return Unexpected("setOutput(" + key + ") of node " + fullPath() +
                      ": requires a blackboard reference {key}, got '" + it->second + "'");
  }
  if (config_.blackboard == nullptr) return Unexpected("setOutput: node has no blackboard");
  try {
    config_.blackboard->set<T>(*bb_key, value);
  } catch (const std::exception& e) {
    return Unexpected(e.what());
  }
  return std::monostate{};
}

}  // namespace dmsnav::bt
