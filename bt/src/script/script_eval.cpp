// Evaluation of compiled scripts against a blackboard (BT.CPP 4.x scripting semantics).

#include <cmath>
#include <cstdint>

#include "script/script.hpp"
#include "script/script_ast.hpp"

namespace dmsnav::bt {
namespace script {

std::string valueTypeName(const ScriptValue& value) {
  if (std::holds_alternative<double>(value)) return "number";
  if (std::holds_alternative<std::string>(value)) return "string";
  return "empty";
}

bool truthy(const ScriptValue& value) {
  if (const auto* d = std::get_if<double>(&value)) return *d != 0.0;
  if (const auto* s = std::get_if<std::string>(&value)) {
    if (*s == "false" || *s == "FALSE" || *s == "False" || *s == "0") return false;
    return !s->empty();
  }
  return false;
}

namespace {

/// A string that reads as a number, for comparisons such as `x == 3` where x came from XML.
bool numberFromString(const std::string& text, double& out) {
  try {
    out = convertFromString<double>(text);
    return true;
  } catch (const ConversionError&) {
    return false;
  }
}

double asNumber(const ScriptValue& v, const char* what) {
  if (const auto* d = std::get_if<double>(&v)) return *d;
  if (const auto* s = std::get_if<std::string>(&v)) {
    double out = 0;
    if (numberFromString(*s, out)) return out;
  }
  throw ScriptRuntimeError(std::string(what) + " needs a number, got " + valueTypeName(v));
}

int64_t asInteger(const ScriptValue& v, const char* what) {
  const double d = asNumber(v, what);
  if (std::floor(d) != d || std::fabs(d) > 9.0e15) {
    throw ScriptRuntimeError(std::string(what) + " needs an integer");
  }
  return static_cast<int64_t>(d);
}

std::string asText(const ScriptValue& v) {
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  if (const auto* d = std::get_if<double>(&v)) return convertToString(*d);
  return "";
}

ScriptValue fromAny(const std::any& value, const std::string& name) {
  if (const auto* s = std::any_cast<std::string>(&value)) return *s;
  long double number = 0;
  bool integral = false;
  if (detail::anyAsNumber(value, number, integral)) return static_cast<double>(number);
  throw ScriptRuntimeError("blackboard entry [" + name + "] of type " + detail::anyTypeName(value) +
                           " cannot be used in a script");
}

bool compare(Op op, const ScriptValue& a, const ScriptValue& b) {
  const auto* sa = std::get_if<std::string>(&a);
  const auto* sb = std::get_if<std::string>(&b);
  if (sa != nullptr && sb != nullptr) {
    switch (op) {
      case Op::EQ:
        return *sa == *sb;
      case Op::NE:
        return *sa != *sb;
      case Op::LT:
        return *sa < *sb;
      case Op::LE:
        return *sa <= *sb;
      case Op::GT:
        return *sa > *sb;
      case Op::GE:
        return *sa >= *sb;
      default:
        break;
    }
  }
  if (std::holds_alternative<std::monostate>(a) || std::holds_alternative<std::monostate>(b)) {
    throw ScriptRuntimeError("comparison with an empty value");
  }
  const double x = asNumber(a, "comparison");
  const double y = asNumber(b, "comparison");
  switch (op) {
    case Op::EQ:
      return x == y;
    case Op::NE:
      return x != y;
    case Op::LT:
      return x < y;
    case Op::LE:
      return x <= y;
    case Op::GT:
      return x > y;
    case Op::GE:
      return x >= y;
    default:
      break;
  }
  return false;
}

ScriptValue arithmetic(Op op, const ScriptValue& a, const ScriptValue& b) {
  if (op == Op::CONCAT) return asText(a) + asText(b);
  if (op == Op::ADD && std::holds_alternative<std::string>(a) &&
      std::holds_alternative<std::string>(b)) {
    return std::get<std::string>(a) + std::get<std::string>(b);  // BT.CPP allows 'a' + 'b'
  }
  switch (op) {
    case Op::ADD:
      return asNumber(a, "'+'") + asNumber(b, "'+'");
    case Op::SUB:
      return asNumber(a, "'-'") - asNumber(b, "'-'");
    case Op::MUL:
      return asNumber(a, "'*'") * asNumber(b, "'*'");
    case Op::DIV: {
      const double d = asNumber(b, "'/'");
      if (d == 0.0) throw ScriptRuntimeError("division by zero");
      return asNumber(a, "'/'") / d;
    }
    case Op::BIT_AND:
      return static_cast<double>(asInteger(a, "'&'") & asInteger(b, "'&'"));
    case Op::BIT_OR:
      return static_cast<double>(asInteger(a, "'|'") | asInteger(b, "'|'"));
    case Op::BIT_XOR:
      return static_cast<double>(asInteger(a, "'^'") ^ asInteger(b, "'^'"));
    default:
      break;
  }
  throw ScriptRuntimeError("unknown operator");
}

/// Stores a script value into a blackboard entry, converting to the entry's type.
void store(Blackboard& bb, const std::string& name, const ScriptValue& value) {
  Blackboard::Entry* entry = bb.getEntry(name);
  const bool typed = entry != nullptr && entry->type != std::type_index(typeid(void));
  if (typed && entry->type == std::type_index(typeid(double))) {
    bb.setAny(name, std::any(asNumber(value, "assignment")));
  } else if (typed && entry->type != std::type_index(typeid(std::string))) {
    // Typed entries (int, bool, enums, ...) parse the text like a port literal, so 2.5 into an
    // int is an error rather than a silent truncation.
    if (!entry->converter) throw ScriptRuntimeError("entry [" + name + "] cannot be assigned");
    try {
      bb.setAny(name, entry->converter(asText(value)));
    } catch (const std::exception& e) {
      throw ScriptRuntimeError("assignment to [" + name + "]: " + e.what());
    }
  } else if (typed) {
    bb.setAny(name, std::any(asText(value)));
  } else if (const auto* d = std::get_if<double>(&value)) {
    bb.setAny(name, std::any(*d));
  } else if (const auto* s = std::get_if<std::string>(&value)) {
    bb.setAny(name, std::any(*s));
  } else {
    throw ScriptRuntimeError("cannot assign an empty value to [" + name + "]");
  }
}

}  // namespace

ScriptValue NameExpr::evaluate(ScriptEnv& env) const {
  if (env.enums != nullptr) {
    auto it = env.enums->find(name);
    if (it != env.enums->end()) return static_cast<double>(it->second);
  }
  if (env.blackboard == nullptr) throw ScriptRuntimeError("no blackboard for [" + name + "]");
  const Blackboard::Entry* entry = env.blackboard->getEntry(name);
  if (entry == nullptr || !entry->value.has_value()) {
    throw ScriptRuntimeError("variable [" + name + "] is not on the blackboard");
  }
  return fromAny(entry->value, name);
}

ScriptValue UnaryExpr::evaluate(ScriptEnv& env) const {
  const ScriptValue v = operand->evaluate(env);
  switch (op) {
    case Op::NEG:
      return -asNumber(v, "unary '-'");
    case Op::NOT:
      return truthy(v) ? 0.0 : 1.0;
    case Op::BIT_NOT:
      return static_cast<double>(~asInteger(v, "'~'"));
    default:
      break;
  }
  throw ScriptRuntimeError("unknown unary operator");
}

ScriptValue BinaryExpr::evaluate(ScriptEnv& env) const {
  if (op == Op::AND) return truthy(lhs->evaluate(env)) && truthy(rhs->evaluate(env)) ? 1.0 : 0.0;
  if (op == Op::OR) return truthy(lhs->evaluate(env)) || truthy(rhs->evaluate(env)) ? 1.0 : 0.0;
  const ScriptValue a = lhs->evaluate(env);
  const ScriptValue b = rhs->evaluate(env);
  return arithmetic(op, a, b);
}

ScriptValue CompareChainExpr::evaluate(ScriptEnv& env) const {
  ScriptValue left = operands[0]->evaluate(env);
  for (size_t i = 0; i < ops.size(); ++i) {
    ScriptValue right = operands[i + 1]->evaluate(env);
    if (!compare(ops[i], left, right)) return 0.0;
    left = std::move(right);
  }
  return 1.0;
}

ScriptValue TernaryExpr::evaluate(ScriptEnv& env) const {
  return truthy(condition->evaluate(env)) ? then_expr->evaluate(env) : else_expr->evaluate(env);
}

ScriptValue AssignExpr::evaluate(ScriptEnv& env) const {
  if (env.blackboard == nullptr) throw ScriptRuntimeError("no blackboard to assign [" + name + "]");
  Blackboard& bb = *env.blackboard;
  const Blackboard::Entry* entry = bb.getEntry(name);
  if (op != AssignOp::CREATE && entry == nullptr) {
    throw ScriptRuntimeError("the blackboard entry [" + name +
                             "] does not exist; use ':=' to create it");
  }
  ScriptValue result = value->evaluate(env);
  if (op != AssignOp::CREATE && op != AssignOp::EXISTING) {
    const ScriptValue current = fromAny(entry->value, name);
    static constexpr Op kOps[] = {Op::ADD, Op::ADD, Op::ADD, Op::SUB, Op::MUL, Op::DIV};
    result = arithmetic(kOps[static_cast<int>(op)], current, result);
  }
  store(bb, name, result);
  return result;
}

ScriptValue SequenceExpr::evaluate(ScriptEnv& env) const {
  ScriptValue last;
  for (const auto& s : statements) last = s->evaluate(env);
  return last;
}

}  // namespace script

ScriptValue ScriptProgram::execute(ScriptEnv& env) const {
  ScriptValue last;
  for (const auto& s : statements_) last = s->evaluate(env);
  return last;
}

bool ScriptProgram::evaluateBool(ScriptEnv& env) const { return script::truthy(execute(env)); }

}  // namespace dmsnav::bt
