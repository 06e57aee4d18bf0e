// Recursive-descent parser for the scripting language (grammar in script.hpp).

#include <array>
#include <cctype>
#include <charconv>

#include "script/script.hpp"
#include "script/script_ast.hpp"

namespace dmsnav::bt {
namespace script {
namespace {

enum class Tok { NUMBER, STRING, NAME, OP, END };

struct Token {
  Tok kind{Tok::END};
  std::string text{};
  double number{0.0};
  size_t column{1};
};

// Longest operators first so that ":=" is not read as ":" then "=".
constexpr std::string_view kOperators[] = {
    ":=", "+=", "-=", "*=", "/=", "==", "!=", "<=", ">=", "&&", "||", "..", "+", "-", "*",
    "/",  "<",  ">",  "=",  "!",  "~",  "&",  "|",  "^",  "?",  ":",  "(",  ")", ";", "@"};

class Lexer {
 public:
  explicit Lexer(std::string_view source) : src_(source) {}

  std::vector<Token> run() {
    std::vector<Token> tokens;
    while (true) {
      skipBlanks();
      if (pos_ >= src_.size()) break;
      tokens.push_back(next());
    }
    tokens.push_back(Token{Tok::END, "", 0.0, pos_ + 1});
    return tokens;
  }

 private:
  void skipBlanks() {
    while (pos_ < src_.size() && std::isspace(static_cast<unsigned char>(src_[pos_]))) ++pos_;
  }

  Token next() {
    const char c = src_[pos_];
    const size_t column = pos_ + 1;
    if (std::isdigit(static_cast<unsigned char>(c)) ||
        (c == '.' && pos_ + 1 < src_.size() &&
         std::isdigit(static_cast<unsigned char>(src_[pos_ + 1])))) {
      return number(column);
    }
    if (c == '\'' || c == '"') return text(c, column);
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      size_t end = pos_;
      while (end < src_.size() &&
             (std::isalnum(static_cast<unsigned char>(src_[end])) || src_[end] == '_')) {
        ++end;
      }
      Token t{Tok::NAME, std::string(src_.substr(pos_, end - pos_)), 0.0, column};
      pos_ = end;
      return t;
    }
    for (std::string_view op : kOperators) {
      if (src_.substr(pos_, op.size()) == op) {
        pos_ += op.size();
        return Token{Tok::OP, std::string(op), 0.0, column};
      }
    }
    throw ScriptSyntaxError(std::string("unexpected character '") + c + "'", column);
  }

  Token number(size_t column) {
    size_t end = pos_;
    bool hex = src_.substr(pos_, 2) == "0x" || src_.substr(pos_, 2) == "0X";
    if (hex) {
      end += 2;
      while (end < src_.size() && std::isxdigit(static_cast<unsigned char>(src_[end]))) ++end;
      unsigned long long v = 0;
      const auto [p, ec] = std::from_chars(src_.data() + pos_ + 2, src_.data() + end, v, 16);
      if (ec != std::errc() || p != src_.data() + end) {
        throw ScriptSyntaxError("invalid hexadecimal number", column);
      }
      pos_ = end;
      return Token{Tok::NUMBER, "", static_cast<double>(v), column};
    }
    while (end < src_.size() && (std::isdigit(static_cast<unsigned char>(src_[end])) ||
                                 src_[end] == '.' || src_[end] == 'e' || src_[end] == 'E' ||
                                 ((src_[end] == '-' || src_[end] == '+') && end > pos_ &&
                                  (src_[end - 1] == 'e' || src_[end - 1] == 'E')))) {
      // ".." is the concatenation operator, not part of a number.
      if (src_[end] == '.' && end + 1 < src_.size() && src_[end + 1] == '.') break;
      ++end;
    }
    double v = 0;
    const auto [p, ec] = std::from_chars(src_.data() + pos_, src_.data() + end, v);
    if (ec != std::errc() || p != src_.data() + end) {
      throw ScriptSyntaxError("invalid number '" + std::string(src_.substr(pos_, end - pos_)) + "'",
                              column);
    }
    if (end < src_.size() &&
        (std::isalpha(static_cast<unsigned char>(src_[end])) || src_[end] == '_')) {
      throw ScriptSyntaxError("invalid number followed by a name", column);
    }
    pos_ = end;
    return Token{Tok::NUMBER, "", v, column};
  }

  Token text(char quote, size_t column) {
    const size_t end = src_.find(quote, pos_ + 1);
    if (end == std::string_view::npos) throw ScriptSyntaxError("unterminated string", column);
    Token t{Tok::STRING, std::string(src_.substr(pos_ + 1, end - pos_ - 1)), 0.0, column};
    pos_ = end + 1;
    return t;
  }

  std::string_view src_;
  size_t pos_{0};
};

constexpr int kMaxDepth = 200;

struct Level {
  std::array<std::pair<std::string_view, Op>, 6> ops;
};
// Binary operators by precedence level, lowest first; level 5 is the comparison chain.
constexpr size_t kLevelCount = 8;
constexpr std::array<Level, kLevelCount> kLevels = {{
    {{{{"||", Op::OR}}}},
    {{{{"&&", Op::AND}}}},
    {{{{"|", Op::BIT_OR}}}},
    {{{{"^", Op::BIT_XOR}}}},
    {{{{"&", Op::BIT_AND}}}},
    {{{{"==", Op::EQ},
       {"!=", Op::NE},
       {"<=", Op::LE},
       {">=", Op::GE},
       {"<", Op::LT},
       {">", Op::GT}}}},
    {{{{"+", Op::ADD}, {"-", Op::SUB}, {"..", Op::CONCAT}}}},
    {{{{"*", Op::MUL}, {"/", Op::DIV}}}},
}};  // bounds recursion on hostile input (fuzzing)

class Parser {
 public:
  explicit Parser(std::vector<Token> tokens) : tokens_(std::move(tokens)) {}

  std::vector<ExprPtr> program(bool nested) {
    std::vector<ExprPtr> statements;
    while (true) {
      while (isOp(";")) ++pos_;
      if (peek().kind == Tok::END || (nested && isOp(")"))) break;
      statements.push_back(statement());
      if (isOp(";")) continue;
      if (peek().kind == Tok::END || (nested && isOp(")"))) break;
      fail("expected ';' or end of script");
    }
    return statements;
  }

  bool atEnd() const { return peek().kind == Tok::END; }
  [[noreturn]] void fail(const std::string& message) const {
    const Token& t = peek();
    const std::string found =
        t.kind == Tok::END ? "end of script"
                           : "'" + (t.kind == Tok::NUMBER ? std::string("number") : t.text) + "'";
    throw ScriptSyntaxError(message + ", found " + found, t.column);
  }

 private:
  struct DepthGuard {
    int& depth;
    DepthGuard(int& d, const Parser& p) : depth(d) {
      if (++depth > kMaxDepth) p.fail("expression nested too deeply");
    }
    ~DepthGuard() { --depth; }
  };

  const Token& peek(size_t ahead = 0) const {
    return tokens_[std::min(pos_ + ahead, tokens_.size() - 1)];
  }
  bool isOp(std::string_view op, size_t ahead = 0) const {
    return peek(ahead).kind == Tok::OP && peek(ahead).text == op;
  }
  bool accept(std::string_view op) {
    if (!isOp(op)) return false;
    ++pos_;
    return true;
  }

  ExprPtr statement() {
    DepthGuard guard(depth_, *this);
    size_t name_tokens = 0;
    if (isOp("@") && peek(1).kind == Tok::NAME) {
      name_tokens = 2;
    } else if (peek().kind == Tok::NAME) {
      name_tokens = 1;
    }
    if (name_tokens > 0 && peek(name_tokens).kind == Tok::OP) {
      static constexpr std::pair<std::string_view, AssignOp> kAssign[] = {
          {":=", AssignOp::CREATE}, {"=", AssignOp::EXISTING}, {"+=", AssignOp::ADD},
          {"-=", AssignOp::SUB},    {"*=", AssignOp::MUL},     {"/=", AssignOp::DIV}};
      for (const auto& [text, op] : kAssign) {
        if (peek(name_tokens).text != text) continue;
        std::string name = name_tokens == 2 ? "@" + peek(1).text : peek().text;
        if (name == "true" || name == "false") fail("cannot assign to a constant");
        pos_ += name_tokens + 1;
        return std::make_unique<AssignExpr>(op, std::move(name), statement());
      }
    }
    return ternary();
  }

  ExprPtr ternary() {
    DepthGuard guard(depth_, *this);
    ExprPtr condition = binary(0);
    if (!accept("?")) return condition;
    auto node = std::make_unique<TernaryExpr>();
    node->condition = std::move(condition);
    node->then_expr = ternary();
    if (!accept(":")) fail("expected ':' in a ternary expression");
    node->else_expr = ternary();
    return node;
  }

  const Op* matchOp(size_t level) const {
    for (const auto& [text, op] : kLevels[level].ops) {
      if (!text.empty() && isOp(text)) return &op;
    }
    return nullptr;
  }

  ExprPtr binary(size_t level) {
    if (level == kLevelCount) return unary();
    DepthGuard guard(depth_, *this);
    ExprPtr lhs = binary(level + 1);
    if (level == 5) {
      const Op* op = matchOp(level);
      if (op == nullptr) return lhs;
      auto chain = std::make_unique<CompareChainExpr>();
      chain->operands.push_back(std::move(lhs));
      while ((op = matchOp(level)) != nullptr) {
        chain->ops.push_back(*op);
        ++pos_;
        chain->operands.push_back(binary(level + 1));
      }
      return chain;
    }
    while (const Op* op = matchOp(level)) {
      const Op o = *op;
      ++pos_;
      lhs = std::make_unique<BinaryExpr>(o, std::move(lhs), binary(level + 1));
    }
    return lhs;
  }

  ExprPtr unary() {
    DepthGuard guard(depth_, *this);
    if (accept("-")) return std::make_unique<UnaryExpr>(Op::NEG, unary());
    if (accept("!")) return std::make_unique<UnaryExpr>(Op::NOT, unary());
    if (accept("~")) return std::make_unique<UnaryExpr>(Op::BIT_NOT, unary());
    return primary();
  }

  ExprPtr primary() {
    const Token& t = peek();
    if (t.kind == Tok::NUMBER) {
      ++pos_;
      return std::make_unique<LiteralExpr>(ScriptValue(t.number));
    }
    if (t.kind == Tok::STRING) {
      ++pos_;
      return std::make_unique<LiteralExpr>(ScriptValue(t.text));
    }
    if (t.kind == Tok::NAME) {
      ++pos_;
      if (t.text == "true") return std::make_unique<LiteralExpr>(ScriptValue(1.0));
      if (t.text == "false") return std::make_unique<LiteralExpr>(ScriptValue(0.0));
      return std::make_unique<NameExpr>(t.text);
    }
    if (isOp("@") && peek(1).kind == Tok::NAME) {
      std::string name = "@" + peek(1).text;
      pos_ += 2;
      return std::make_unique<NameExpr>(std::move(name));
    }
    if (accept("(")) {
      auto seq = std::make_unique<SequenceExpr>();
      seq->statements = program(true);
      if (seq->statements.empty()) fail("expected an expression in parentheses");
      if (!accept(")")) fail("expected ')'");
      return seq;
    }
    fail("expected a value, a name or '('");
  }

  std::vector<Token> tokens_;
  size_t pos_{0};
  int depth_{0};
};

}  // namespace
}  // namespace script

std::shared_ptr<const ScriptProgram> ScriptProgram::compile(std::string_view source) {
  script::Parser parser(script::Lexer(source).run());
  auto statements = parser.program(false);
  if (!parser.atEnd()) parser.fail("unexpected token");
  std::shared_ptr<ScriptProgram> program(new ScriptProgram());
  program->source_ = std::string(source);
  program->statements_ = std::move(statements);
  return program;
}

ScriptProgram::~ScriptProgram() = default;

}  // namespace dmsnav::bt
