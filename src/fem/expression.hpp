#pragma once
// A small, safe expression language for boundary values and body forces in case files:
// "4*0.3*y*(0.41-y)/0.41^2", "sin(pi*t)*exp(-x)".
//
//   numbers    1, 2.5, 1e-3          variables  x, y, z (m), t (s)
//   constants  pi, e                 operators  + - * / ^ (power, right-associative), unary -
//   functions  sin cos tan asin acos atan sinh cosh tanh exp log sqrt abs floor ceil
//              (one argument); atan2 pow min max (two arguments)
//
// It is compiled once to postfix code; evaluation touches no allocator and is thread-safe.
// Anything else is an InputError that points at the offending character.
#include <string>
#include <string_view>
#include <vector>

namespace riley::fem {

class Expression {
 public:
  // `where` names the source in error messages (e.g. "case.toml:12:9").
  static Expression parse(std::string_view text, const std::string& where = "expression");
  // The constant expression c.
  static Expression constant(double c);

  double evaluate(double x, double y, double z, double t) const;
  // True if the value does not depend on t (boundary values can then be set once).
  bool depends_on_time() const { return uses_time_; }
  const std::string& text() const { return text_; }

  enum class Op : unsigned char {
    number,
    x,
    y,
    z,
    t,
    add,
    sub,
    mul,
    div,
    pow,
    neg,
    sin,
    cos,
    tan,
    asin,
    acos,
    atan,
    sinh,
    cosh,
    tanh,
    exp,
    log,
    sqrt,
    abs,
    floor,
    ceil,
    atan2,
    min,
    max
  };
  struct Instruction {
    Op op;
    double value;  // for Op::number
  };

 private:
  std::string text_;
  std::vector<Instruction> code_;
  int max_stack_ = 0;
  bool uses_time_ = false;
};

}  // namespace riley::fem
