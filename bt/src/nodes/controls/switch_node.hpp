#pragma once
// Switch2..Switch6 (BT.CPP 4.x switch_node.h): compares `variable` with case_1..case_N (as
// strings, then as integers or enum names, then as reals) and ticks the matching child, or
// the last (default) child. A change of case halts the child that was running.

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "dmsnav/bt/control_node.hpp"

namespace dmsnav::bt {

/// BT.CPP's CheckStringEquality.
bool switchCaseMatches(const std::string& a, const std::string& b,
                       const std::map<std::string, int64_t>* enums);

template <size_t NumCases>
class SwitchNode : public ControlNode {
 public:
  SwitchNode(const std::string& name, const NodeConfig& config) : ControlNode(name, config) {}
  static PortsList providedPorts() {
    PortsList ports;
    ports.insert(InputPort<std::string>("variable"));
    for (size_t i = 1; i <= NumCases; ++i) {
      ports.insert(InputPort<std::string>("case_" + std::to_string(i)));
    }
    return ports;
  }

  void halt() override {
    running_ = -1;
    ControlNode::halt();
  }

 protected:
  NodeStatus tick() override {
    if (childrenCount() != NumCases + 1) {
      throw std::logic_error("Switch" + std::to_string(NumCases) + " needs " +
                             std::to_string(NumCases + 1) + " children (cases + default)");
    }
    int match = static_cast<int>(NumCases);
    const auto* enums = config().context ? &config().context->enums : nullptr;
    if (auto variable = getInput<std::string>("variable")) {
      for (size_t i = 0; i < NumCases; ++i) {
        auto value = getInput<std::string>("case_" + std::to_string(i + 1));
        if (value && switchCaseMatches(*variable, *value, enums)) {
          match = static_cast<int>(i);
          break;
        }
      }
    }
    if (running_ != -1 && running_ != match) haltChild(static_cast<size_t>(running_));
    const NodeStatus result = child(static_cast<size_t>(match))->executeTick();
    if (result == NodeStatus::SKIPPED) {
      running_ = -1;
      return NodeStatus::SKIPPED;
    }
    if (result == NodeStatus::RUNNING) {
      running_ = match;
    } else {
      resetChildren();
      running_ = -1;
    }
    return result;
  }

 private:
  int running_{-1};
};

}  // namespace dmsnav::bt
