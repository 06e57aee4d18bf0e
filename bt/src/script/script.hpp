#pragma once
// The scripting language of BT.CPP 4.x (Script, ScriptCondition, pre/post conditions),
// compiled once at load time into an expression tree and evaluated against a blackboard.
//
// Grammar, lowest precedence first:
//   program    := statement (';' statement)*        empty statements are allowed
//   statement  := name (':=' | '=' | '+=' | '-=' | '*=' | '/=') statement | ternary
//   ternary    := or ('?' ternary ':' ternary)?
//   or         := and ('||' and)*          and := bitor ('&&' bitor)*
//   bitor      := bitxor ('|' bitxor)*     bitxor := bitand ('^' bitand)*
//   bitand     := compare ('&' compare)*
//   compare    := sum (('=='|'!='|'<'|'<='|'>'|'>=') sum)*     chained: a < b < c
//   sum        := product (('+'|'-'|'..') product)*              '..' joins strings
//   product    := unary (('*'|'/') unary)*
//   unary      := ('-'|'!'|'~') unary | primary
//   primary    := number | 'text' | "text" | true | false | name | '@'name | '(' program ')'
// Values are numbers (double) or strings; true/false are 1 and 0. `:=` creates an entry,
// `=` requires it to exist (BT.CPP). A name is an enum (BtFactory::registerScriptingEnum)
// or a blackboard key.

#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "dmsnav/bt/blackboard.hpp"

namespace dmsnav::bt {

/// A script that does not parse; `column` is 1-based within the script text.
class ScriptSyntaxError : public std::runtime_error {
 public:
  ScriptSyntaxError(const std::string& message, size_t column)
      : std::runtime_error(message + " at column " + std::to_string(column)), column_(column) {}
  size_t column() const { return column_; }

 private:
  size_t column_;
};

/// A script that fails while running (unknown variable, type mismatch).
class ScriptRuntimeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A script value: empty, number or string.
using ScriptValue = std::variant<std::monostate, double, std::string>;

struct ScriptEnv {
  Blackboard* blackboard{nullptr};
  const std::map<std::string, int64_t>* enums{nullptr};
};

namespace script {
struct Expr;
}

class ScriptProgram {
 public:
  /// Parses `source`; throws ScriptSyntaxError.
  static std::shared_ptr<const ScriptProgram> compile(std::string_view source);
  ~ScriptProgram();
  ScriptProgram(const ScriptProgram&) = delete;
  ScriptProgram& operator=(const ScriptProgram&) = delete;

  /// Runs every statement; the value of the last one. Throws ScriptRuntimeError.
  ScriptValue execute(ScriptEnv& env) const;
  /// Runs and reads the result as a condition: a number is true when non-zero, a string when
  /// it reads true/1 or is a non-empty other text (BT.CPP's Any::cast<bool>).
  bool evaluateBool(ScriptEnv& env) const;
  const std::string& source() const { return source_; }

 private:
  ScriptProgram() = default;
  std::string source_;
  std::vector<std::unique_ptr<script::Expr>> statements_;
};

}  // namespace dmsnav::bt
