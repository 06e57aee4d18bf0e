#pragma once
// Expression tree of a compiled script (private to the script implementation).

#include <memory>
#include <string>
#include <vector>

#include "script/script.hpp"

namespace dmsnav::bt::script {

enum class Op {
  ADD,
  SUB,
  MUL,
  DIV,
  CONCAT,
  AND,
  OR,
  BIT_AND,
  BIT_OR,
  BIT_XOR,
  EQ,
  NE,
  LT,
  LE,
  GT,
  GE,
  NEG,
  NOT,
  BIT_NOT
};

enum class AssignOp { CREATE, EXISTING, ADD, SUB, MUL, DIV };

struct Expr {
  virtual ~Expr() = default;
  virtual ScriptValue evaluate(ScriptEnv& env) const = 0;
};

using ExprPtr = std::unique_ptr<Expr>;

struct LiteralExpr final : Expr {
  ScriptValue value;
  explicit LiteralExpr(ScriptValue v) : value(std::move(v)) {}
  ScriptValue evaluate(ScriptEnv&) const override { return value; }
};

struct NameExpr final : Expr {
  std::string name;  // may start with '@' (root blackboard)
  explicit NameExpr(std::string n) : name(std::move(n)) {}
  ScriptValue evaluate(ScriptEnv& env) const override;
};

struct UnaryExpr final : Expr {
  Op op;
  ExprPtr operand;
  UnaryExpr(Op o, ExprPtr e) : op(o), operand(std::move(e)) {}
  ScriptValue evaluate(ScriptEnv& env) const override;
};

struct BinaryExpr final : Expr {
  Op op;
  ExprPtr lhs;
  ExprPtr rhs;
  BinaryExpr(Op o, ExprPtr l, ExprPtr r) : op(o), lhs(std::move(l)), rhs(std::move(r)) {}
  ScriptValue evaluate(ScriptEnv& env) const override;
};

/// a < b < c is (a < b) && (b < c), each operand evaluated once (BT.CPP's ExprComparison).
struct CompareChainExpr final : Expr {
  std::vector<Op> ops;
  std::vector<ExprPtr> operands;
  ScriptValue evaluate(ScriptEnv& env) const override;
};

struct TernaryExpr final : Expr {
  ExprPtr condition;
  ExprPtr then_expr;
  ExprPtr else_expr;
  ScriptValue evaluate(ScriptEnv& env) const override;
};

struct AssignExpr final : Expr {
  AssignOp op;
  std::string name;
  ExprPtr value;
  AssignExpr(AssignOp o, std::string n, ExprPtr v)
      : op(o), name(std::move(n)), value(std::move(v)) {}
  ScriptValue evaluate(ScriptEnv& env) const override;
};

/// Statements in parentheses: the value of the last one.
struct SequenceExpr final : Expr {
  std::vector<ExprPtr> statements;
  ScriptValue evaluate(ScriptEnv& env) const override;
};

/// Reads a value as a condition (see ScriptProgram::evaluateBool).
bool truthy(const ScriptValue& value);
/// "number" or "string" or "empty".
std::string valueTypeName(const ScriptValue& value);

}  // namespace dmsnav::bt::script
