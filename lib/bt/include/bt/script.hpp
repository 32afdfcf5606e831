#pragma once
// BehaviorTree.CPP v4's scripting language (Script, ScriptCondition, Precondition, `_skipIf` and the other
// pre/post-condition attributes); the grammar is in lib/bt/README.md. A script is parsed once, when the tree
// is built, into a flat expression array; bind() then resolves every blackboard key to its entry, so an
// evaluation walks the array and reads typed entries: no lookups, and no allocation unless strings are made.
#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "bt/blackboard.hpp"

namespace bt::script {

/// Names usable in scripts as numbers (BehaviorTree.CPP's registerScriptingEnum).
using EnumTable = std::map<std::string, int, std::less<>>;

/// A syntax error at byte `offset` of the script text.
class SyntaxError : public std::runtime_error {
 public:
  SyntaxError(std::size_t offset, const std::string& message) : std::runtime_error(message), offset_(offset) {}
  std::size_t offset() const noexcept { return offset_; }

 private:
  std::size_t offset_;
};

/// A value while a script runs. Numbers are doubles (integers are exact up to 2^53).
struct Value {
  enum class Kind : std::uint8_t { Number, Bool, String };
  Kind kind = Kind::Number;
  double number = 0.0;  ///< Number, and Bool as 0/1
  std::string text;     ///< String

  static Value num(double v) { return {Kind::Number, v, {}}; }
  static Value boolean(bool v) { return {Kind::Bool, v ? 1.0 : 0.0, {}}; }
  static Value str(std::string s) { return {Kind::String, 0.0, std::move(s)}; }
};

/// The static type of an expression, used to type the entries a script creates with `:=`.
enum class Type : std::uint8_t { Unknown, Int, Double, Bool, String };

class Program {
 public:
  /// Throws SyntaxError. An empty script (only blanks) is valid and evaluates to true.
  static std::unique_ptr<Program> parse(std::string_view code);
  ~Program();

  /// Resolves keys against `bb` (`@key`: the root blackboard) and names against `enums`, and creates
  /// the entries assigned with `:=` that do not exist yet, typed by the value assigned. Throws SyntaxError
  /// (at the key) for a key whose entry cannot hold what is assigned, or `=` to an enum name.
  void bind(Blackboard& bb, const EnumTable& enums);

  /// Where the script is written (the file and line of its node, and the attribute), for run-time errors.
  void setOrigin(std::string file, int line, std::string attribute);

  /// Runs every statement; the value of the last one. A type error or a key that is missing or unwritten
  /// when read is a mistake in the tree file: common::InputError at the origin.
  Value evaluate();
  /// evaluate() as a condition: Bool, a number (non-zero), or the text "true"/"false".
  bool evaluateBool();

  const std::string& text() const noexcept { return text_; }

  struct Expr;
  struct Var;

 private:
  Program() = default;
  Value eval(int index);
  bool truthy(const Value& v) const;
  double number(const Value& v, const char* op) const;
  Entry& entry(Var& var);
  Value read(Var& var);
  void write(Var& var, const Value& v, bool define);
  Type staticType(int index) const;
  [[noreturn]] void fail(const std::string& message) const;

  friend class Parser;
  std::string text_;
  std::string file_, attribute_;
  int line_ = 0;
  std::vector<Expr> exprs_;
  std::vector<Var> vars_;
  std::vector<int> statements_;
  Blackboard* bb_ = nullptr;
};

}  // namespace bt::script

namespace bt {

/// The pre/post-condition attributes of one node, in BehaviorTree.CPP's order of evaluation.
struct NodeScripts {
  enum Pre { FailureIf, SuccessIf, SkipIf, While, kPreCount };
  enum Post { OnHalted, OnFailure, OnSuccess, Always, kPostCount };
  static constexpr const char* kPreNames[kPreCount] = {"_failureIf", "_successIf", "_skipIf", "_while"};
  static constexpr const char* kPostNames[kPostCount] = {"_onHalted", "_onFailure", "_onSuccess", "_post"};
  std::unique_ptr<script::Program> pre[kPreCount];
  std::unique_ptr<script::Program> post[kPostCount];
};

/// Calls fn(attribute name, program) for each pre/post-condition script of `node`.
template <class Node, class Fn>
void forEachScript(const Node& node, Fn&& fn) {
  const NodeScripts* scripts = node.scripts();
  if (scripts == nullptr) return;
  for (int i = 0; i < NodeScripts::kPreCount; ++i)
    if (scripts->pre[i]) fn(NodeScripts::kPreNames[i], *scripts->pre[i]);
  for (int i = 0; i < NodeScripts::kPostCount; ++i)
    if (scripts->post[i]) fn(NodeScripts::kPostNames[i], *scripts->post[i]);
}

}  // namespace bt
