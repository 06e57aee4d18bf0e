#pragma once
// A script read from a port, compiled once per distinct text: a literal is compiled when the
// node is built (load time, so errors point at the attribute), a `{key}` script when first
// ticked (BT.CPP's loadExecutor).

#include <memory>
#include <string>

#include "dmsnav/bt/tree_node.hpp"
#include "script/script.hpp"

namespace dmsnav::bt {

class ScriptCache {
 public:
  /// Compiles the port's literal now, if it has one; throws PortValueError.
  ScriptCache(const TreeNode& node, std::string port) : port_(std::move(port)) {
    auto it = node.config().input_ports.find(port_);
    if (it != node.config().input_ports.end() && !remappedKey(port_, it->second)) {
      compile(it->second);
    }
  }

  /// The program for the port's current text; throws std::runtime_error.
  const ScriptProgram& get(const TreeNode& node) {
    auto text = node.getInput<std::string>(port_);
    if (!text) throw std::runtime_error(text.error());
    if (!program_ || *text != program_->source()) compile(*text);
    return *program_;
  }

  ScriptEnv env(const TreeNode& node) const {
    return ScriptEnv{node.config().blackboard,
                     node.config().context ? &node.config().context->enums : nullptr};
  }

 private:
  void compile(const std::string& text) {
    try {
      program_ = ScriptProgram::compile(text);
    } catch (const ScriptSyntaxError& e) {
      throw PortValueError(port_, "invalid script '" + text + "': " + e.what());
    }
  }

  std::string port_;
  std::shared_ptr<const ScriptProgram> program_;
};

}  // namespace dmsnav::bt
