// The built-in node list of BT.CPP 4.10's BehaviorTreeFactory constructor.

#include "nodes/builtin_nodes.hpp"

#include <charconv>
#include <cmath>
#include <limits>

#include "dmsnav/bt/factory.hpp"
#include "nodes/actions/blackboard_actions.hpp"
#include "nodes/actions/script_nodes.hpp"
#include "nodes/actions/simple_actions.hpp"
#include "nodes/actions/sleep_node.hpp"
#include "nodes/controls/fallback_node.hpp"
#include "nodes/controls/if_then_else_node.hpp"
#include "nodes/controls/parallel_all_node.hpp"
#include "nodes/controls/parallel_node.hpp"
#include "nodes/controls/reactive_fallback.hpp"
#include "nodes/controls/reactive_sequence.hpp"
#include "nodes/controls/sequence_node.hpp"
#include "nodes/controls/sequence_with_memory_node.hpp"
#include "nodes/controls/switch_node.hpp"
#include "nodes/controls/try_catch_node.hpp"
#include "nodes/controls/while_do_else_node.hpp"
#include "nodes/decorators/delay_node.hpp"
#include "nodes/decorators/entry_updated_decorator.hpp"
#include "nodes/decorators/loop_node.hpp"
#include "nodes/decorators/precondition_node.hpp"
#include "nodes/decorators/repeat_node.hpp"
#include "nodes/decorators/retry_node.hpp"
#include "nodes/decorators/run_once_node.hpp"
#include "nodes/decorators/simple_decorators.hpp"
#include "nodes/decorators/timeout_node.hpp"

namespace dmsnav::bt {

std::string entryKeyOf(const TreeNode& node) {
  auto it = node.config().input_ports.find("entry");
  if (it == node.config().input_ports.end() || it->second.empty()) {
    throw PortValueError("entry", "missing port [entry]");
  }
  auto key = remappedKey("entry", it->second);
  return key ? *key : it->second;
}

bool switchCaseMatches(const std::string& a, const std::string& b,
                       const std::map<std::string, int64_t>* enums) {
  if (a == b) return true;
  const auto toNumber = [enums](const std::string& text, double& out) {
    if (enums != nullptr) {
      auto it = enums->find(text);
      if (it != enums->end()) {
        out = static_cast<double>(it->second);
        return true;
      }
    }
    const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
    return !text.empty() && ec == std::errc() && p == text.data() + text.size();
  };
  double x = 0;
  double y = 0;
  // BT.CPP compares as integers, then as reals within float epsilon.
  constexpr double kEps = static_cast<double>(std::numeric_limits<float>::epsilon());
  return toNumber(a, x) && toNumber(b, y) && std::fabs(x - y) <= kEps;
}

void registerBuiltinNodes(BtFactory& f) {
  f.registerNodeType<FallbackNode>("Fallback");
  f.registerNodeType<FallbackNode>("AsyncFallback", true);
  f.registerNodeType<SequenceNode>("Sequence");
  f.registerNodeType<SequenceNode>("AsyncSequence", true);
  f.registerNodeType<SequenceWithMemoryNode>("SequenceWithMemory");
  f.registerNodeType<ParallelNode>("Parallel");
  f.registerNodeType<ParallelAllNode>("ParallelAll");
  f.registerNodeType<ReactiveSequenceNode>("ReactiveSequence");
  f.registerNodeType<ReactiveFallbackNode>("ReactiveFallback");
  f.registerNodeType<IfThenElseNode>("IfThenElse");
  f.registerNodeType<WhileDoElseNode>("WhileDoElse");
  f.registerNodeType<TryCatchNode>("TryCatch");

  f.registerNodeType<InverterNode>("Inverter");
  f.registerNodeType<RetryNode>("RetryUntilSuccessful");
  f.registerNodeType<KeepRunningUntilFailureNode>("KeepRunningUntilFailure");
  f.registerNodeType<RepeatNode>("Repeat");
  f.registerNodeType<TimeoutNode>("Timeout");
  f.registerNodeType<DelayNode>("Delay");
  f.registerNodeType<RunOnceNode>("RunOnce");
  f.registerNodeType<ForceStatusNode>("ForceSuccess", NodeStatus::SUCCESS);
  f.registerNodeType<ForceStatusNode>("ForceFailure", NodeStatus::FAILURE);

  f.registerNodeType<ConstantStatusNode>("AlwaysSuccess", NodeStatus::SUCCESS);
  f.registerNodeType<ConstantStatusNode>("AlwaysFailure", NodeStatus::FAILURE);
  f.registerNodeType<ScriptNode>("Script");
  f.registerNodeType<ScriptConditionNode>("ScriptCondition");
  f.registerNodeType<SetBlackboardNode>("SetBlackboard");
  f.registerNodeType<SleepNode>("Sleep");
  f.registerNodeType<UnsetBlackboardNode>("UnsetBlackboard");

  // SubTree is built by the loader itself; the model makes the name known and reserved.
  f.registerNodeModel(TreeNodeManifest{NodeType::SUBTREE, "SubTree", {}, {}});

  f.registerNodeType<PreconditionNode>("Precondition");
  f.registerNodeType<SwitchNode<2>>("Switch2");
  f.registerNodeType<SwitchNode<3>>("Switch3");
  f.registerNodeType<SwitchNode<4>>("Switch4");
  f.registerNodeType<SwitchNode<5>>("Switch5");
  f.registerNodeType<SwitchNode<6>>("Switch6");

  f.registerNodeType<LoopNode<int>>("LoopInt");
  f.registerNodeType<LoopNode<bool>>("LoopBool");
  f.registerNodeType<LoopNode<double>>("LoopDouble");
  f.registerNodeType<LoopNode<std::string>>("LoopString");

  f.registerNodeType<WasEntryUpdatedNode>("WasEntryUpdated");
  f.registerNodeType<EntryUpdatedDecorator>("SkipUnlessUpdated", NodeStatus::SKIPPED);
  f.registerNodeType<EntryUpdatedDecorator>("WaitValueUpdate", NodeStatus::RUNNING);
}

}  // namespace dmsnav::bt
