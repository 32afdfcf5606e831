// Binding and evaluation. Values of number type live in Value::number; a Value holding no text owns no
// heap memory, so scripts over numbers and bools evaluate without allocating.
#include <charconv>
#include <cmath>

#include "ast.hpp"
#include "bt/status.hpp"
#include "common/input_error.hpp"

namespace bt::script {
namespace {

bool isAssignment(Op op) { return op >= Op::Assign; }

std::string printNumber(double v) {
  char buf[64];
  if (v == std::floor(v) && std::abs(v) < 1e15) {
    const auto r = std::to_chars(buf, buf + sizeof buf, static_cast<long long>(v));
    return std::string(buf, r.ptr);
  }
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string asText(const Value& v) {
  switch (v.kind) {
    case Value::Kind::String: return v.text;
    case Value::Kind::Bool: return v.number != 0.0 ? "true" : "false";
    case Value::Kind::Number: break;
  }
  return printNumber(v.number);
}

/// An entry scripts can read: a number, a bool or a string.
bool scriptable(const Entry& e) {
  double unused = 0.0;
  return e.asString() != nullptr || e.toNumber(unused);
}

std::unique_ptr<Entry> makeEntry(Type t) {
  switch (t) {
    case Type::Int: return std::make_unique<TypedEntry<int>>();
    case Type::Bool: return std::make_unique<TypedEntry<bool>>();
    case Type::String: return std::make_unique<TypedEntry<std::string>>();
    case Type::Unknown:
    case Type::Double: break;
  }
  return std::make_unique<TypedEntry<double>>();
}

const char* opName(Op op) {
  switch (op) {
    case Op::Add: case Op::AddAssign: return "+";
    case Op::Sub: case Op::SubAssign: return "-";
    case Op::Mul: case Op::MulAssign: return "*";
    case Op::Div: case Op::DivAssign: return "/";
    case Op::Neg: return "unary -";
    case Op::Lt: return "<";
    case Op::Le: return "<=";
    case Op::Gt: return ">";
    case Op::Ge: return ">=";
    case Op::BitAnd: return "&";
    case Op::BitOr: return "|";
    case Op::BitXor: return "^";
    case Op::BitNot: return "~";
    default: return "operator";
  }
}

}  // namespace

Type Program::staticType(int index) const {
  const Expr& e = exprs_[static_cast<std::size_t>(index)];
  switch (e.op) {
    case Op::Number: return e.integral ? Type::Int : Type::Double;
    case Op::String:
    case Op::Concat: return Type::String;
    case Op::Bool:
    case Op::Not:
    case Op::Eq: case Op::Ne: case Op::Lt: case Op::Le: case Op::Gt: case Op::Ge:
    case Op::And: case Op::Or: return Type::Bool;
    case Op::Var: {
      const Var& v = vars_[static_cast<std::size_t>(e.var)];
      if (v.is_enum) return Type::Int;
      if (v.entry == nullptr) return Type::Unknown;
      if (v.entry->asString() != nullptr) return Type::String;
      if (v.entry->type() == typeid(bool)) return Type::Bool;
      if (v.entry->type() == typeid(double) || v.entry->type() == typeid(float)) return Type::Double;
      return Type::Int;
    }
    case Op::Neg: return staticType(e.a) == Type::Int ? Type::Int : Type::Double;
    case Op::BitNot: case Op::BitAnd: case Op::BitOr: case Op::BitXor: return Type::Int;
    case Op::Add: case Op::Sub: case Op::Mul:
      return staticType(e.a) == Type::Int && staticType(e.b) == Type::Int ? Type::Int : Type::Double;
    case Op::Div: return Type::Double;
    case Op::Ternary: return staticType(e.b);
    default: return staticType(e.a);  // assignments: the value assigned
  }
}

void Program::bind(Blackboard& bb, const EnumTable& enums) {
  bb_ = &bb;
  std::vector<bool> assigned(vars_.size(), false);
  for (const Expr& e : exprs_)
    if (isAssignment(e.op)) assigned[static_cast<std::size_t>(e.var)] = true;
  for (std::size_t i = 0; i < vars_.size(); ++i) {
    if (assigned[i]) continue;
    if (const auto it = enums.find(vars_[i].key); it != enums.end()) {
      vars_[i].is_enum = true;
      vars_[i].enum_value = it->second;
    }
  }
  // Creation next, in script order, so that a key defined by `:=` is typed before it is read. A value of
  // unknown type (a key not on the blackboard yet) leaves the creation to the first run.
  for (std::size_t i = 0; i < exprs_.size(); ++i) {
    const Expr& e = exprs_[i];
    if (!isAssignment(e.op)) continue;
    Var& v = vars_[static_cast<std::size_t>(e.var)];
    if (enums.count(v.key) != 0) throw SyntaxError(v.offset, "'" + v.key + "' is an enum name: it cannot be assigned");
    v.entry = bb.find(v.key);
    if (v.entry == nullptr && e.op == Op::Define && staticType(e.a) != Type::Unknown) {
      try {
        v.entry = &bb.getOrCreate(v.key, [&] { return makeEntry(staticType(e.a)); });
      } catch (const LogicError& err) {
        throw SyntaxError(v.offset, err.what());
      }
    }
    if (v.entry == nullptr) continue;  // `=` to a key not there yet: looked up when run
    const Type t = staticType(e.a);
    double unused = 0.0;
    const bool numeric = v.entry->toNumber(unused);
    if (!scriptable(*v.entry) && t != Type::String)
      throw SyntaxError(v.offset, "key '" + v.key + "' holds " + v.entry->typeName() + ": scripts can only give it text");
    if (numeric && t == Type::String && e.op != Op::Assign && e.op != Op::Define)
      throw SyntaxError(v.offset, "key '" + v.key + "' holds " + v.entry->typeName() + ", not a string");
    if (v.entry->asString() != nullptr && e.op != Op::Assign && e.op != Op::Define && e.op != Op::AddAssign)
      throw SyntaxError(v.offset, "key '" + v.key + "' holds a string: only =, := and += apply");
  }
  for (std::size_t i = 0; i < vars_.size(); ++i) {
    Var& v = vars_[i];
    if (assigned[i] || v.is_enum) continue;
    v.entry = bb.find(v.key);
    if (v.entry != nullptr && !scriptable(*v.entry))
      throw SyntaxError(v.offset, "key '" + v.key + "' holds " + v.entry->typeName() + ", which scripts cannot read");
  }
}

void Program::setOrigin(std::string file, int line, std::string attribute) {
  file_ = std::move(file);
  line_ = line;
  attribute_ = std::move(attribute);
}

void Program::fail(const std::string& message) const {
  throw common::InputError({file_, line_, 0, ""},
                           (attribute_.empty() ? "" : attribute_ + ": ") + "script '" + text_ + "': " + message);
}

Entry& Program::entry(Var& v) {
  if (v.entry == nullptr && bb_ != nullptr) v.entry = bb_->find(v.key);  // once: then the address is kept
  if (v.entry == nullptr) fail("no blackboard entry '" + v.key + "'");
  return *v.entry;
}

Value Program::read(Var& v) {
  if (v.is_enum) return Value::num(v.enum_value);
  Entry& e = entry(v);
  if (!e.written()) fail("blackboard entry '" + v.key + "' is read before it was written");
  if (const std::string* s = e.asString()) return Value::str(*s);
  double x = 0.0;
  if (!e.toNumber(x)) fail("key '" + v.key + "' holds " + e.typeName() + ", which scripts cannot read");
  return e.type() == typeid(bool) ? Value::boolean(x != 0.0) : Value::num(x);
}

void Program::write(Var& v, const Value& value, bool define) {
  if (define && v.entry == nullptr && bb_ != nullptr) {
    v.entry = bb_->find(v.key);
    if (v.entry == nullptr) {
      const Type t = value.kind == Value::Kind::String ? Type::String
                     : value.kind == Value::Kind::Bool ? Type::Bool
                                                       : Type::Double;
      v.entry = &bb_->getOrCreate(v.key, [t] { return makeEntry(t); });
    }
  }
  Entry& e = entry(v);
  if (e.asString() != nullptr) {
    if (!e.assignFromText(asText(value))) fail("cannot write key '" + v.key + "'");
    return;
  }
  if (value.kind == Value::Kind::String) {
    if (!e.assignFromText(value.text))
      fail("'" + value.text + "' is not a " + e.typeName() + " (key '" + v.key + "')");
    return;
  }
  if (!e.fromNumber(value.number))
    fail(printNumber(value.number) + " does not fit key '" + v.key + "' (" + e.typeName() + ")");
}

bool Program::truthy(const Value& v) const {
  if (v.kind != Value::Kind::String) return v.number != 0.0;
  if (v.text == "true") return true;
  if (v.text == "false") return false;
  fail("the text '" + v.text + "' is not a condition");
}

double Program::number(const Value& v, const char* op) const {
  if (v.kind == Value::Kind::String) fail(std::string("'") + op + "' needs numbers, not the text '" + v.text + "'");
  return v.number;
}

Value Program::evaluate() {
  Value last = Value::boolean(true);
  for (const int s : statements_) last = eval(s);
  return last;
}

bool Program::evaluateBool() { return truthy(evaluate()); }

Value Program::eval(int index) {
  Expr& e = exprs_[static_cast<std::size_t>(index)];
  const auto integer = [&](const Value& v) {
    const double x = number(v, opName(e.op));
    if (x != std::floor(x) || std::abs(x) > 9.0e15) fail(std::string("'") + opName(e.op) + "' needs integers");
    return static_cast<long long>(x);
  };
  const auto arith = [&](Op op, double x, double y) {
    switch (op) {
      case Op::Add: case Op::AddAssign: return x + y;
      case Op::Sub: case Op::SubAssign: return x - y;
      case Op::Mul: case Op::MulAssign: return x * y;
      default:
        if (y == 0.0) fail("division by zero");
        return x / y;
    }
  };
  switch (e.op) {
    case Op::Number: return Value::num(e.number);
    case Op::Bool: return Value::boolean(e.number != 0.0);
    case Op::String: return Value::str(e.text);
    case Op::Var: return read(vars_[static_cast<std::size_t>(e.var)]);
    case Op::Neg: return Value::num(-number(eval(e.a), "-"));
    case Op::Not: return Value::boolean(!truthy(eval(e.a)));
    case Op::BitNot: return Value::num(static_cast<double>(~integer(eval(e.a))));
    case Op::Add: case Op::Sub: case Op::Mul: case Op::Div: {
      const Value x = eval(e.a);
      const Value y = eval(e.b);
      return Value::num(arith(e.op, number(x, opName(e.op)), number(y, opName(e.op))));
    }
    case Op::BitAnd: case Op::BitOr: case Op::BitXor: {
      const long long x = integer(eval(e.a));
      const long long y = integer(eval(e.b));
      return Value::num(static_cast<double>(e.op == Op::BitAnd ? (x & y) : e.op == Op::BitOr ? (x | y) : (x ^ y)));
    }
    case Op::Concat: return Value::str(asText(eval(e.a)) + asText(eval(e.b)));
    case Op::Eq: case Op::Ne: case Op::Lt: case Op::Le: case Op::Gt: case Op::Ge: {
      const Value x = eval(e.a);
      const Value y = eval(e.b);
      int cmp = 0;
      if (x.kind == Value::Kind::String && y.kind == Value::Kind::String) {
        cmp = x.text.compare(y.text);
      } else if (x.kind == Value::Kind::String || y.kind == Value::Kind::String) {
        // A number against text: the text must be a number ("3" == 3), as when a port reads it.
        const Value& s = x.kind == Value::Kind::String ? x : y;
        double parsed = 0.0;
        if (!Convert<double>::parse(s.text, parsed)) fail("cannot compare the text '" + s.text + "' with a number");
        const double a = x.kind == Value::Kind::String ? parsed : x.number;
        const double b = y.kind == Value::Kind::String ? parsed : y.number;
        cmp = a < b ? -1 : a > b ? 1 : 0;
      } else {
        cmp = x.number < y.number ? -1 : x.number > y.number ? 1 : 0;
      }
      switch (e.op) {
        case Op::Eq: return Value::boolean(cmp == 0);
        case Op::Ne: return Value::boolean(cmp != 0);
        case Op::Lt: return Value::boolean(cmp < 0);
        case Op::Le: return Value::boolean(cmp <= 0);
        case Op::Gt: return Value::boolean(cmp > 0);
        default: return Value::boolean(cmp >= 0);
      }
    }
    case Op::And: return Value::boolean(truthy(eval(e.a)) && truthy(eval(e.b)));
    case Op::Or: return Value::boolean(truthy(eval(e.a)) || truthy(eval(e.b)));
    case Op::Ternary: return truthy(eval(e.a)) ? eval(e.b) : eval(e.c);
    case Op::Assign: case Op::Define: {
      Value v = eval(e.a);
      write(vars_[static_cast<std::size_t>(e.var)], v, e.op == Op::Define);
      return v;
    }
    case Op::AddAssign: case Op::SubAssign: case Op::MulAssign: case Op::DivAssign: {
      Var& var = vars_[static_cast<std::size_t>(e.var)];
      const Value old = read(var);
      const Value rhs = eval(e.a);
      Value v = old.kind == Value::Kind::String && e.op == Op::AddAssign
                    ? Value::str(old.text + asText(rhs))
                    : Value::num(arith(e.op, number(old, opName(e.op)), number(rhs, opName(e.op))));
      write(var, v, false);
      return v;
    }
  }
  fail("unknown operation");
}

}  // namespace bt::script
