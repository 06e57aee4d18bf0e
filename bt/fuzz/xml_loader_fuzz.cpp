// libFuzzer target: XML text through the loader, instantiation and a few ticks. Bad input must
// come out as InputError (or a node's runtime error), never as a crash, hang or leak.

#include <cstddef>
#include <cstdint>
#include <string>

#include "dmsnav/bt/factory.hpp"

namespace {

dmsnav::bt::NodeStatus succeed(dmsnav::bt::TreeNode&) { return dmsnav::bt::NodeStatus::SUCCESS; }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace dmsnav::bt;
  const std::string text(reinterpret_cast<const char*>(data), size);
  BtFactory factory;
  factory.registerSimpleAction("SaySomething", succeed, {InputPort<std::string>("message")});
  factory.registerSimpleCondition("CheckBattery", succeed);
  factory.registerScriptingEnum("RED", 1);
  registerNav2NodeModels(factory);
  try {
    factory.validateText(text);
  } catch (const std::exception&) {
  }
  try {
    factory.registerBehaviorTreeFromText(text);
    for (const std::string& id : factory.registeredBehaviorTrees()) {
      try {
        Tree tree = factory.createTree(id);
        // Bounded: tickWhileRunning could legitimately run forever (KeepRunningUntilFailure).
        for (int i = 0; i < 8; ++i) {
          if (tree.tickOnce() != NodeStatus::RUNNING) break;
          tree.manualClock()->advance(dmsnav::Duration::fromMilliseconds(100));
        }
        tree.haltTree();
      } catch (const std::exception&) {
      }
    }
  } catch (const std::exception&) {
  }
  return 0;
}
