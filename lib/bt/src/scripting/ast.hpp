#pragma once
// The parsed form of a script (private to lib/bt): expressions in one array, children by index.
#include <string>

#include "bt/script.hpp"

namespace bt::script {

enum class Op : std::uint8_t {
  Number, String, Bool, Var,
  Neg, Not, BitNot,
  Add, Sub, Mul, Div, Concat, BitAnd, BitOr, BitXor,
  Eq, Ne, Lt, Le, Gt, Ge, And, Or, Ternary,
  Assign, Define, AddAssign, SubAssign, MulAssign, DivAssign,
};

struct Program::Expr {
  Op op = Op::Number;
  int a = -1, b = -1, c = -1;  ///< operands (expression indices)
  int var = -1;                ///< Var and the assignments: index into vars_
  double number = 0.0;         ///< Number, Bool
  bool integral = false;       ///< Number: written without a fraction or exponent
  std::string text;            ///< String
  std::size_t offset = 0;      ///< where it starts in the script, for errors
  int height = 1;              ///< of the subtree rooted here: bounds the evaluation's recursion
};

struct Program::Var {
  std::string key;
  std::size_t offset = 0;
  Entry* entry = nullptr;  ///< resolved by bind(), or on first use
  bool is_enum = false;    ///< a registered enum name, read as a constant
  double enum_value = 0.0;
};

}  // namespace bt::script
