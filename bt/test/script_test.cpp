// The scripting language (BT.CPP 4.x script_parser_test.cpp cases).

#include "script/script.hpp"

#include <gtest/gtest.h>

#include <map>

namespace dmsnav::bt {
namespace {

struct ScriptRunner {
  Blackboard bb;
  std::map<std::string, int64_t> enums{{"RED", 1}, {"GREEN", 2}};

  ScriptValue run(const std::string& code) {
    ScriptEnv env{&bb, &enums};
    return ScriptProgram::compile(code)->execute(env);
  }
  double number(const std::string& code) { return std::get<double>(run(code)); }
  std::string text(const std::string& code) { return std::get<std::string>(run(code)); }
};

TEST(Script, ArithmeticFollowsPrecedence) {
  ScriptRunner r;
  EXPECT_DOUBLE_EQ(r.number("1 + 2 * 3"), 7);
  EXPECT_DOUBLE_EQ(r.number("(1 + 2) * 3"), 9);
  EXPECT_DOUBLE_EQ(r.number("-2 * -3"), 6);
  EXPECT_DOUBLE_EQ(r.number("7 / 2"), 3.5);
  EXPECT_DOUBLE_EQ(r.number("6 & 3 | 8"), 10);
  EXPECT_DOUBLE_EQ(r.number("0x10 ^ 1"), 17);
}

TEST(Script, ComparisonsLogicAndTernary) {
  ScriptRunner r;
  EXPECT_DOUBLE_EQ(r.number("1 < 2 && 2 <= 2"), 1);
  EXPECT_DOUBLE_EQ(r.number("1 < 3 < 2"), 0);  // chained: (1<3) && (3<2)
  EXPECT_DOUBLE_EQ(r.number("!(1 == 1) || false"), 0);
  EXPECT_EQ(r.text("2 > 1 ? 'yes' : 'no'"), "yes");
}

TEST(Script, AssignmentCreatesAndUpdatesEntries) {
  ScriptRunner r;
  r.run("x := 5; y := x * 2; x += 1");
  EXPECT_DOUBLE_EQ(r.bb.get<double>("x").value(), 6);
  EXPECT_EQ(r.bb.get<int>("y").value(), 10);
  EXPECT_THROW(r.run("z = 1"), ScriptRuntimeError);  // '=' needs an existing entry
}

TEST(Script, AssignmentKeepsTheTypeOfATypedEntry) {
  ScriptRunner r;
  r.bb.set("count", 3);
  r.run("count += 2");
  EXPECT_EQ(r.bb.get<int>("count").value(), 5);
  EXPECT_THROW(r.run("count = 2.5"), ScriptRuntimeError);
  r.bb.set("flag", false);
  r.run("flag = true");
  EXPECT_TRUE(r.bb.get<bool>("flag").value());
}

TEST(Script, StringsConcatenateAndCompare) {
  ScriptRunner r;
  EXPECT_EQ(r.text("'dock' .. '_' .. 3"), "dock_3");
  r.run("mode := 'patrol'");
  EXPECT_DOUBLE_EQ(r.number("mode == 'patrol'"), 1);
  EXPECT_THROW(r.run("mode * 2"), ScriptRuntimeError);
}

TEST(Script, EnumsAndRootKeys) {
  ScriptRunner r;
  Blackboard child(&r.bb);
  ScriptEnv env{&child, &r.enums};
  ScriptProgram::compile("@light := GREEN")->execute(env);
  EXPECT_DOUBLE_EQ(r.number("light == GREEN"), 1);
  EXPECT_DOUBLE_EQ(r.number("RED + 1"), 2);
}

TEST(Script, StringEntriesFromXmlCompareAsNumbers) {
  ScriptRunner r;
  r.bb.set<std::string>("speed", "0.5");
  EXPECT_DOUBLE_EQ(r.number("speed > 0.25"), 1);
}

TEST(Script, SyntaxErrorsNameTheColumn) {
  for (const char* bad : {"a :=", "1 +", "(1", "a b", "'open", "1 ? 2", "3 = 4", "x := $"}) {
    EXPECT_THROW(ScriptProgram::compile(bad), ScriptSyntaxError) << bad;
  }
  try {
    ScriptProgram::compile("x := 1 +* 2");
  } catch (const ScriptSyntaxError& e) {
    EXPECT_EQ(e.column(), 9U);
  }
}

TEST(Script, DeepNestingIsRejectedNotACrash) {
  EXPECT_THROW(ScriptProgram::compile(std::string(5000, '(') + "1"), ScriptSyntaxError);
  EXPECT_THROW(ScriptProgram::compile(std::string(5000, '-') + "1"), ScriptSyntaxError);
}

TEST(Script, EmptyStatementsAreAllowed) {
  ScriptRunner r;
  EXPECT_NO_THROW(r.run(";; x := 1;"));
  EXPECT_TRUE(std::holds_alternative<std::monostate>(r.run("")));
}

TEST(Script, UnknownVariableAndDivisionByZeroFailAtRunTime) {
  ScriptRunner r;
  EXPECT_THROW(r.run("missing + 1"), ScriptRuntimeError);
  EXPECT_THROW(r.run("1 / 0"), ScriptRuntimeError);
}

}  // namespace
}  // namespace dmsnav::bt
