// libFuzzer target: the script parser and evaluator against a small blackboard.

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>

#include "script/script.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace dmsnav::bt;
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::shared_ptr<const ScriptProgram> program;
  try {
    program = ScriptProgram::compile(text);
  } catch (const ScriptSyntaxError&) {
    return 0;
  }
  Blackboard root;
  Blackboard bb(&root);
  bb.enableAutoRemapping(true);
  bb.set("count", 3);
  bb.set("speed", 0.5);
  bb.set<std::string>("mode", "patrol");
  bb.set("flag", true);
  const std::map<std::string, int64_t> enums{{"RED", 1}, {"GREEN", 2}};
  ScriptEnv env{&bb, &enums};
  for (int i = 0; i < 2; ++i) {
    try {
      program->execute(env);
      (void)program->evaluateBool(env);
    } catch (const std::exception&) {
    }
  }
  return 0;
}
