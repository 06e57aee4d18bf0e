#include "dmsnav/bt/tree_node.hpp"

#include "script/script.hpp"

namespace dmsnav::bt {

std::string_view toString(PreCond cond) {
  switch (cond) {
    case PreCond::FAILURE_IF:
      return "_failureIf";
    case PreCond::SUCCESS_IF:
      return "_successIf";
    case PreCond::SKIP_IF:
      return "_skipIf";
    case PreCond::WHILE_TRUE:
      return "_while";
    case PreCond::COUNT:
      break;
  }
  return "";
}

std::string_view toString(PostCond cond) {
  switch (cond) {
    case PostCond::ON_HALTED:
      return "_onHalted";
    case PostCond::ON_FAILURE:
      return "_onFailure";
    case PostCond::ON_SUCCESS:
      return "_onSuccess";
    case PostCond::ALWAYS:
      return "_post";
    case PostCond::COUNT:
      break;
  }
  return "";
}

NodeExecutionError::NodeExecutionError(std::string node_path, const std::string& message)
    : std::runtime_error("exception in node [" + node_path + "]: " + message),
      node_path_(std::move(node_path)) {}

bool isBlackboardPointer(std::string_view text) {
  return text.size() >= 3 && text.front() == '{' && text.back() == '}';
}

std::optional<std::string> remappedKey(std::string_view port_name, std::string_view text) {
  if (text == "{=}" || text == "=") return std::string(port_name);
  if (!isBlackboardPointer(text)) return std::nullopt;
  return std::string(text.substr(1, text.size() - 2));
}

TreeNode::TreeNode(std::string name, NodeConfig config)
    : name_(std::move(name)), config_(std::move(config)) {
  if (config_.path.empty()) config_.path = name_;
}

const std::string& TreeNode::registrationName() const {
  return config_.manifest != nullptr ? config_.manifest->registration_id : name_;
}

Time TreeNode::now() const { return config_.context ? config_.context->now() : Time{}; }

void TreeNode::emitWakeUpSignal() {
  if (config_.context) config_.context->wake_up_requested = true;
}

NodeStatus TreeNode::executeTick() {
  NodeStatus new_status = status_;
  // BT.CPP 4.x TreeNode::executeTick: a pre-condition replaces the tick.
  if (auto pre = checkPreConditions()) {
    new_status = *pre;
  } else {
    try {
      new_status = tick();
    } catch (const NodeExecutionError&) {
      throw;  // the innermost node's path is the useful one
    } catch (const std::exception& e) {
      throw NodeExecutionError(fullPath(), e.what());
    }
  }
  if (isStatusCompleted(new_status)) runPostConditions(new_status);
  // A skipped node stays IDLE; only its parent learns SKIPPED.
  if (new_status != NodeStatus::SKIPPED) setStatus(new_status);
  return new_status;
}

std::optional<NodeStatus> TreeNode::checkPreConditions() {
  for (size_t index = 0; index < config_.pre_conditions.size(); ++index) {
    const ScriptProgram* program = config_.pre_conditions[index].get();
    if (program == nullptr) continue;
    const auto cond = static_cast<PreCond>(index);
    ScriptEnv env{config_.blackboard, config_.context ? &config_.context->enums : nullptr};
    if (status_ == NodeStatus::IDLE || status_ == NodeStatus::SKIPPED) {
      const bool value = program->evaluateBool(env);
      if (value && cond == PreCond::FAILURE_IF) return NodeStatus::FAILURE;
      if (value && cond == PreCond::SUCCESS_IF) return NodeStatus::SUCCESS;
      if (value && cond == PreCond::SKIP_IF) return NodeStatus::SKIPPED;
      if (!value && cond == PreCond::WHILE_TRUE) return NodeStatus::SKIPPED;
    } else if (status_ == NodeStatus::RUNNING && cond == PreCond::WHILE_TRUE) {
      if (!program->evaluateBool(env)) {
        haltNode();
        return NodeStatus::SKIPPED;
      }
    }
  }
  return std::nullopt;
}

void TreeNode::runScript(const ScriptProgram* program) {
  if (program == nullptr) return;
  ScriptEnv env{config_.blackboard, config_.context ? &config_.context->enums : nullptr};
  try {
    program->execute(env);
  } catch (const NodeExecutionError&) {
    throw;
  } catch (const std::exception& e) {
    throw NodeExecutionError(fullPath(), e.what());
  }
}

void TreeNode::runPostConditions(NodeStatus status) {
  const auto& post = config_.post_conditions;
  if (status == NodeStatus::SUCCESS) {
    runScript(post[static_cast<size_t>(PostCond::ON_SUCCESS)].get());
  } else if (status == NodeStatus::FAILURE) {
    runScript(post[static_cast<size_t>(PostCond::ON_FAILURE)].get());
  }
  runScript(post[static_cast<size_t>(PostCond::ALWAYS)].get());
}

void TreeNode::haltNode() {
  halt();
  runScript(config_.post_conditions[static_cast<size_t>(PostCond::ON_HALTED)].get());
}

void TreeNode::setStatus(NodeStatus status) {
  DMSNAV_ASSERT(status != NodeStatus::IDLE);
  const NodeStatus previous = status_;
  status_ = status;
  if (previous != status) notify(previous, status);
}

void TreeNode::resetStatus() {
  const NodeStatus previous = status_;
  status_ = NodeStatus::IDLE;
  if (previous != NodeStatus::IDLE) notify(previous, NodeStatus::IDLE);
}

void TreeNode::notify(NodeStatus previous, NodeStatus next) {
  if (!config_.context || config_.context->observers.empty()) return;
  const Time t = config_.context->now();
  for (const auto& [id, observer] : config_.context->observers) observer(t, *this, previous, next);
}

Expected<const std::any*> TreeNode::findInputValue(const std::string& key, const std::string*& text,
                                                   std::string_view& bb_key) const {
  auto it = config_.input_ports.find(key);
  if (it == config_.input_ports.end()) {
    if (config_.manifest != nullptr) {
      auto port = config_.manifest->ports.find(key);
      if (port == config_.manifest->ports.end()) {
        return Unexpected("getInput(" + key + ") of node " + fullPath() +
                          ": the node declares no port with this name");
      }
      if (port->second.default_value.has_value()) return &port->second.default_value;
    }
    return Unexpected("getInput(" + key + ") of node " + fullPath() +
                      ": the port is neither set in the XML nor has a default");
  }
  text = &it->second;
  const std::string_view value = it->second;
  if (value == "{=}" || value == "=") {
    bb_key = key;
  } else if (isBlackboardPointer(value)) {
    bb_key = value.substr(1, value.size() - 2);
  } else {
    auto parsed = config_.parsed_literals.find(key);
    if (parsed != config_.parsed_literals.end()) return &parsed->second;
    return static_cast<const std::any*>(nullptr);
  }
  if (config_.blackboard == nullptr) {
    return Unexpected("getInput(" + key + ") of node " + fullPath() + ": no blackboard");
  }
  const Blackboard::Entry* entry = config_.blackboard->getEntry(bb_key);
  if (entry == nullptr || !entry->value.has_value()) {
    return Unexpected("getInput(" + key + ") of node " + fullPath() +
                      ": the blackboard has no value for [" + std::string(bb_key) + "]");
  }
  return &entry->value;
}

}  // namespace dmsnav::bt
