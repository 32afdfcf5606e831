// Recursive descent over the script text; precedence climbs from assignment (lowest) to unary (highest),
// as listed in lib/bt/README.md.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstring>

#include "ast.hpp"

namespace bt::script {

// Bound the recursion of the parser and of evaluation: a fuzzed "((((..." or "1+1+1+..." must not
// overflow the stack.
constexpr int kMaxDepth = 200;
constexpr int kMaxHeight = 500;

class Parser {
 public:
  Parser(Program& p, std::string_view text) : p_(p), s_(text) {}

  void parseAll() {
    for (;;) {
      skipBlanks();
      if (pos_ >= s_.size()) return;
      if (accept(";")) continue;
      p_.statements_.push_back(assignment());
      skipBlanks();
      if (pos_ < s_.size() && !accept(";")) fail("expected ';' or the end of the script");
    }
  }

 private:
  [[noreturn]] void fail(const std::string& message) const { throw SyntaxError(pos_, message); }

  void skipBlanks() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool at(std::string_view tok) {
    skipBlanks();
    return s_.substr(pos_, tok.size()) == tok;
  }
  bool accept(std::string_view tok) {
    if (!at(tok)) return false;
    pos_ += tok.size();
    return true;
  }
  /// A keyword operator (and, or, not) not followed by an identifier character.
  bool acceptWord(std::string_view word) {
    if (!at(word)) return false;
    const std::size_t end = pos_ + word.size();
    if (end < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[end])) || s_[end] == '_')) return false;
    pos_ = end;
    return true;
  }

  int add(Program::Expr e) {
    for (const int child : {e.a, e.b, e.c})
      if (child >= 0) e.height = std::max(e.height, 1 + p_.exprs_[static_cast<std::size_t>(child)].height);
    if (e.height > kMaxHeight)
      throw SyntaxError(e.offset, "the expression is more than " + std::to_string(kMaxHeight) + " operations deep");
    p_.exprs_.push_back(std::move(e));
    return static_cast<int>(p_.exprs_.size()) - 1;
  }
  int node(Op op, std::size_t offset, int a, int b = -1, int c = -1) {
    Program::Expr e;
    e.op = op;
    e.a = a, e.b = b, e.c = c;
    e.offset = offset;
    return add(std::move(e));
  }

  struct DepthGuard {
    explicit DepthGuard(Parser& p) : p_(p) {
      if (++p_.depth_ > kMaxDepth) p_.fail("the expression nests more than " + std::to_string(kMaxDepth) + " deep");
    }
    ~DepthGuard() { --p_.depth_; }
    Parser& p_;
  };

  static bool identStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == '@'; }
  static bool identChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

  /// Identifier at the cursor, without consuming it; empty if none.
  std::string_view peekIdent() {
    skipBlanks();
    if (pos_ >= s_.size() || !identStart(s_[pos_])) return {};
    std::size_t end = pos_ + 1;
    while (end < s_.size() && identChar(s_[end])) ++end;
    return s_.substr(pos_, end - pos_);
  }

  int variable(std::string_view name, std::size_t offset) {
    if (name == "@") throw SyntaxError(offset, "'@' must be followed by a key name");
    Program::Var v;
    v.key = std::string(name);
    v.offset = offset;
    p_.vars_.push_back(std::move(v));
    Program::Expr e;
    e.op = Op::Var;
    e.var = static_cast<int>(p_.vars_.size()) - 1;
    e.offset = offset;
    return add(std::move(e));
  }

  int assignment() {
    DepthGuard guard(*this);
    const std::size_t start = pos_;
    const std::string_view name = peekIdent();
    if (!name.empty() && name != "true" && name != "false" && name != "not" && name != "and" && name != "or") {
      const std::size_t offset = pos_;
      pos_ += name.size();
      static const struct {
        const char* tok;
        Op op;
      } kAssign[] = {{":=", Op::Define}, {"+=", Op::AddAssign}, {"-=", Op::SubAssign},
                     {"*=", Op::MulAssign}, {"/=", Op::DivAssign}};
      for (const auto& a : kAssign)
        if (accept(a.tok)) return assign(a.op, name, offset);
      if (at("=") && !at("==")) {
        ++pos_;
        return assign(Op::Assign, name, offset);
      }
      pos_ = start;
    }
    return ternary();
  }

  int assign(Op op, std::string_view name, std::size_t offset) {
    const int target = variable(name, offset);
    skipBlanks();
    if (pos_ >= s_.size() || s_[pos_] == ';') fail("expected a value after the assignment");
    const int value = assignment();
    Program::Expr e;
    e.op = op;
    e.a = value;
    e.var = p_.exprs_[static_cast<std::size_t>(target)].var;
    e.offset = offset;
    return add(std::move(e));
  }

  int ternary() {
    const std::size_t offset = pos_;
    const int cond = logicOr();
    if (!accept("?")) return cond;
    const int yes = assignment();
    if (!accept(":")) fail("expected ':' of the ternary 'a ? b : c'");
    const int no = assignment();
    return node(Op::Ternary, offset, cond, yes, no);
  }

  int logicOr() {
    int left = logicAnd();
    for (;;) {
      const std::size_t offset = pos_;
      if (!accept("||") && !acceptWord("or")) return left;
      left = node(Op::Or, offset, left, logicAnd());
    }
  }
  int logicAnd() {
    int left = bitOr();
    for (;;) {
      const std::size_t offset = pos_;
      if (!accept("&&") && !acceptWord("and")) return left;
      left = node(Op::And, offset, left, bitOr());
    }
  }
  int bitOr() {
    int left = bitXor();
    for (;;) {
      const std::size_t offset = pos_;
      if (at("||") || !accept("|")) return left;
      left = node(Op::BitOr, offset, left, bitXor());
    }
  }
  int bitXor() {
    int left = bitAnd();
    for (;;) {
      const std::size_t offset = pos_;
      if (!accept("^")) return left;
      left = node(Op::BitXor, offset, left, bitAnd());
    }
  }
  int bitAnd() {
    int left = comparison();
    for (;;) {
      const std::size_t offset = pos_;
      if (at("&&") || !accept("&")) return left;
      left = node(Op::BitAnd, offset, left, comparison());
    }
  }

  bool comparisonOp(Op& op) {
    static const struct {
      const char* tok;
      Op op;
    } kOps[] = {{"==", Op::Eq}, {"!=", Op::Ne}, {"<=", Op::Le}, {">=", Op::Ge}, {"<", Op::Lt}, {">", Op::Gt}};
    for (const auto& o : kOps)
      if (accept(o.tok)) return op = o.op, true;
    return false;
  }
  int comparison() {
    const int left = concat();
    const std::size_t offset = pos_;
    Op op{};
    if (!comparisonOp(op)) return left;
    const int result = node(op, offset, left, concat());
    if (const std::size_t again = pos_; comparisonOp(op)) {
      pos_ = again;
      fail("chained comparison: write 'a < b && b < c'");
    }
    return result;
  }

  int concat() {
    int left = additive();
    for (;;) {
      const std::size_t offset = pos_;
      if (!accept("..")) return left;
      left = node(Op::Concat, offset, left, additive());
    }
  }
  int additive() {
    int left = multiplicative();
    for (;;) {
      const std::size_t offset = pos_;
      if (at("+=") || at("-=")) return left;
      if (accept("+")) left = node(Op::Add, offset, left, multiplicative());
      else if (accept("-")) left = node(Op::Sub, offset, left, multiplicative());
      else return left;
    }
  }
  int multiplicative() {
    int left = unary();
    for (;;) {
      const std::size_t offset = pos_;
      if (at("*=") || at("/=")) return left;
      if (accept("*")) left = node(Op::Mul, offset, left, unary());
      else if (accept("/")) left = node(Op::Div, offset, left, unary());
      else return left;
    }
  }
  int unary() {
    const std::size_t offset = (skipBlanks(), pos_);
    if (at("!=")) fail("expected a value before '!='");
    Op op{};
    if (accept("-")) op = Op::Neg;
    else if (accept("!") || acceptWord("not")) op = Op::Not;
    else if (accept("~")) op = Op::BitNot;
    else return primary();
    DepthGuard guard(*this);
    return node(op, offset, unary());
  }

  int primary() {
    skipBlanks();
    const std::size_t offset = pos_;
    if (pos_ >= s_.size()) fail("expected a value, found the end of the script");
    const char c = s_[pos_];
    if (c == '(') {
      ++pos_;
      const int inner = assignment();
      if (!accept(")")) fail("expected ')'");
      return inner;
    }
    if (c == '\'' || c == '"') {
      const std::size_t close = s_.find(c, pos_ + 1);
      if (close == std::string_view::npos) fail("string without its closing quote");
      Program::Expr e;
      e.op = Op::String;
      e.text = std::string(s_.substr(pos_ + 1, close - pos_ - 1));
      e.offset = offset;
      pos_ = close + 1;
      return add(std::move(e));
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || (c == '.' && pos_ + 1 < s_.size() &&
                                                        std::isdigit(static_cast<unsigned char>(s_[pos_ + 1])))) {
      return numberLiteral();
    }
    const std::string_view name = peekIdent();
    if (!name.empty()) {
      pos_ += name.size();
      if (name == "true" || name == "false") {
        Program::Expr e;
        e.op = Op::Bool;
        e.number = name == "true" ? 1.0 : 0.0;
        e.offset = offset;
        return add(std::move(e));
      }
      if (name == "and" || name == "or" || name == "not") {
        pos_ = offset;
        fail("expected a value, found '" + std::string(name) + "'");
      }
      return variable(name, offset);
    }
    fail(std::string("unexpected '") + c + "'");
  }

  int numberLiteral() {
    const std::size_t offset = pos_;
    Program::Expr e;
    e.op = Op::Number;
    e.offset = offset;
    if (s_.substr(pos_, 2) == "0x" || s_.substr(pos_, 2) == "0X") {
      std::size_t end = pos_ + 2;
      while (end < s_.size() && std::isxdigit(static_cast<unsigned char>(s_[end]))) ++end;
      long long v = 0;
      const auto [ptr, ec] = std::from_chars(s_.data() + pos_ + 2, s_.data() + end, v, 16);
      if (end == pos_ + 2 || ec != std::errc() || ptr != s_.data() + end) fail("bad hexadecimal number");
      e.number = static_cast<double>(v);
      e.integral = true;
      pos_ = end;
    } else {
      std::size_t end = pos_;
      bool fraction = false;
      while (end < s_.size() && std::isdigit(static_cast<unsigned char>(s_[end]))) ++end;
      // "1..2" is 1 .. 2 (concatenation), not the number "1."
      if (end < s_.size() && s_[end] == '.' && s_.substr(end, 2) != "..") {
        fraction = true;
        ++end;
        while (end < s_.size() && std::isdigit(static_cast<unsigned char>(s_[end]))) ++end;
      }
      if (end < s_.size() && (s_[end] == 'e' || s_[end] == 'E')) {
        fraction = true;
        ++end;
        if (end < s_.size() && (s_[end] == '+' || s_[end] == '-')) ++end;
        if (end >= s_.size() || !std::isdigit(static_cast<unsigned char>(s_[end]))) fail("bad number exponent");
        while (end < s_.size() && std::isdigit(static_cast<unsigned char>(s_[end]))) ++end;
      }
      if (end < s_.size() && identChar(s_[end])) {
        pos_ = end;
        fail("a number runs into a name");
      }
      const std::string digits(s_.substr(pos_, end - pos_));  // from_chars for double: GCC 11+
      const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), e.number);
      if (ec != std::errc() || ptr != digits.data() + digits.size()) fail("number out of range");
      e.integral = !fraction;
      pos_ = end;
    }
    return add(std::move(e));
  }

  Program& p_;
  std::string_view s_;
  std::size_t pos_ = 0;
  int depth_ = 0;
};

std::unique_ptr<Program> Program::parse(std::string_view code) {
  std::unique_ptr<Program> p(new Program());
  p->text_ = std::string(code);
  Parser(*p, p->text_).parseAll();
  return p;
}

Program::~Program() = default;

}  // namespace bt::script
