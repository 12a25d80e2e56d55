#include "fem/expression.hpp"

#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <stdexcept>

#include "core/error.hpp"

namespace riley::fem {
namespace {

using Op = Expression::Op;

struct FunctionName {
  std::string_view name;
  Op op;
  int arguments;
};

constexpr std::array<FunctionName, 20> kFunctions = {{
    {"sin", Op::sin, 1},   {"cos", Op::cos, 1},     {"tan", Op::tan, 1},   {"asin", Op::asin, 1},
    {"acos", Op::acos, 1}, {"atan", Op::atan, 1},   {"sinh", Op::sinh, 1}, {"cosh", Op::cosh, 1},
    {"tanh", Op::tanh, 1}, {"exp", Op::exp, 1},     {"log", Op::log, 1},   {"sqrt", Op::sqrt, 1},
    {"abs", Op::abs, 1},   {"floor", Op::floor, 1}, {"ceil", Op::ceil, 1}, {"atan2", Op::atan2, 2},
    {"pow", Op::pow, 2},   {"min", Op::min, 2},     {"max", Op::max, 2},   {"", Op::number, 0},
}};

// Recursive-descent parser emitting postfix code.
class Parser {
 public:
  Parser(std::string_view text, const std::string& where) : text_(text), where_(where) {}

  std::vector<Expression::Instruction> run() {
    expression();
    skip_space();
    if (pos_ != text_.size()) fail("unexpected '" + std::string(1, text_[pos_]) + "'");
    return std::move(code_);
  }

 private:
  [[noreturn]] void fail(const std::string& message) const {
    throw core::InputError(where_, "in expression \"" + std::string(text_) + "\" at character " +
                                       std::to_string(pos_ + 1) + ": " + message);
  }
  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  bool accept(char c) {
    skip_space();
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  void emit(Op op, double value = 0.0) { code_.push_back({op, value}); }

  void expression() {
    term();
    for (;;) {
      if (accept('+')) {
        term();
        emit(Op::add);
      } else if (accept('-')) {
        term();
        emit(Op::sub);
      } else {
        return;
      }
    }
  }
  void term() {
    unary();
    for (;;) {
      if (accept('*')) {
        unary();
        emit(Op::mul);
      } else if (accept('/')) {
        unary();
        emit(Op::div);
      } else {
        return;
      }
    }
  }
  void unary() {
    if (accept('-')) {
      unary();
      emit(Op::neg);
    } else if (accept('+')) {
      unary();
    } else {
      power();
    }
  }
  void power() {
    primary();
    if (accept('^')) {
      unary();  // right-associative; 2^-1 allowed
      emit(Op::pow);
    }
  }
  void primary() {
    skip_space();
    if (pos_ >= text_.size()) fail("expected a number, a variable or '('");
    const char c = text_[pos_];
    if (accept('(')) {
      expression();
      if (!accept(')')) fail("expected ')'");
      return;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      const std::string rest(text_.substr(pos_));
      char* end = nullptr;
      const double value = std::strtod(rest.c_str(), &end);
      if (end == rest.c_str()) fail("malformed number");
      pos_ += static_cast<std::size_t>(end - rest.c_str());
      emit(Op::number, value);
      return;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      const std::size_t start = pos_;
      while (pos_ < text_.size() &&
             (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_')) {
        ++pos_;
      }
      const std::string_view name = text_.substr(start, pos_ - start);
      if (name == "x") return emit(Op::x);
      if (name == "y") return emit(Op::y);
      if (name == "z") return emit(Op::z);
      if (name == "t") return emit(Op::t);
      if (name == "pi") return emit(Op::number, std::numbers::pi);
      if (name == "e") return emit(Op::number, std::numbers::e);
      for (const auto& f : kFunctions) {
        if (f.arguments == 0 || f.name != name) continue;
        if (!accept('(')) fail("expected '(' after " + std::string(name));
        expression();
        for (int k = 1; k < f.arguments; ++k) {
          if (!accept(','))
            fail(std::string(name) + " takes " + std::to_string(f.arguments) + " arguments");
          expression();
        }
        if (!accept(')')) fail("expected ')' to close " + std::string(name));
        return emit(f.op);
      }
      pos_ = start;
      fail("unknown name '" + std::string(name) +
           "' (variables: x, y, z, t; constants: pi, e; functions: sin, cos, tan, asin, acos, "
           "atan, sinh, cosh, tanh, exp, log, sqrt, abs, floor, ceil, atan2, pow, min, max)");
    }
    fail("unexpected '" + std::string(1, c) + "'");
  }

  std::string_view text_;
  const std::string& where_;
  std::size_t pos_ = 0;
  std::vector<Expression::Instruction> code_;
};

int stack_effect(Op op) {
  switch (op) {
    case Op::number:
    case Op::x:
    case Op::y:
    case Op::z:
    case Op::t:
      return 1;
    case Op::add:
    case Op::sub:
    case Op::mul:
    case Op::div:
    case Op::pow:
    case Op::atan2:
    case Op::min:
    case Op::max:
      return -1;
    default:
      return 0;
  }
}

constexpr int kMaxStack = 64;

}  // namespace

Expression Expression::parse(std::string_view text, const std::string& where) {
  Expression e;
  e.text_ = std::string(text);
  e.code_ = Parser(text, where).run();
  int depth = 0;
  for (const auto& instruction : e.code_) {
    depth += stack_effect(instruction.op);
    e.max_stack_ = std::max(e.max_stack_, depth);
    if (instruction.op == Op::t) e.uses_time_ = true;
  }
  if (e.max_stack_ > kMaxStack) {
    throw core::InputError(where, "expression \"" + e.text_ + "\" is nested too deeply");
  }
  return e;
}

Expression Expression::constant(double c) {
  Expression e;
  e.text_ = std::to_string(c);
  e.code_ = {{Op::number, c}};
  e.max_stack_ = 1;
  return e;
}

double Expression::evaluate(double x, double y, double z, double t) const {
  std::array<double, kMaxStack> stack;
  stack[0] = 0.0;  // the value of an empty expression
  int top = -1;
  for (const auto& [op, value] : code_) {
    switch (op) {
      case Op::number:
        stack[++top] = value;
        break;
      case Op::x:
        stack[++top] = x;
        break;
      case Op::y:
        stack[++top] = y;
        break;
      case Op::z:
        stack[++top] = z;
        break;
      case Op::t:
        stack[++top] = t;
        break;
      case Op::add:
        --top;
        stack[top] += stack[top + 1];
        break;
      case Op::sub:
        --top;
        stack[top] -= stack[top + 1];
        break;
      case Op::mul:
        --top;
        stack[top] *= stack[top + 1];
        break;
      case Op::div:
        --top;
        stack[top] /= stack[top + 1];
        break;
      case Op::pow:
        --top;
        stack[top] = std::pow(stack[top], stack[top + 1]);
        break;
      case Op::atan2:
        --top;
        stack[top] = std::atan2(stack[top], stack[top + 1]);
        break;
      case Op::min:
        --top;
        stack[top] = std::min(stack[top], stack[top + 1]);
        break;
      case Op::max:
        --top;
        stack[top] = std::max(stack[top], stack[top + 1]);
        break;
      case Op::neg:
        stack[top] = -stack[top];
        break;
      case Op::sin:
        stack[top] = std::sin(stack[top]);
        break;
      case Op::cos:
        stack[top] = std::cos(stack[top]);
        break;
      case Op::tan:
        stack[top] = std::tan(stack[top]);
        break;
      case Op::asin:
        stack[top] = std::asin(stack[top]);
        break;
      case Op::acos:
        stack[top] = std::acos(stack[top]);
        break;
      case Op::atan:
        stack[top] = std::atan(stack[top]);
        break;
      case Op::sinh:
        stack[top] = std::sinh(stack[top]);
        break;
      case Op::cosh:
        stack[top] = std::cosh(stack[top]);
        break;
      case Op::tanh:
        stack[top] = std::tanh(stack[top]);
        break;
      case Op::exp:
        stack[top] = std::exp(stack[top]);
        break;
      case Op::log:
        stack[top] = std::log(stack[top]);
        break;
      case Op::sqrt:
        stack[top] = std::sqrt(stack[top]);
        break;
      case Op::abs:
        stack[top] = std::abs(stack[top]);
        break;
      case Op::floor:
        stack[top] = std::floor(stack[top]);
        break;
      case Op::ceil:
        stack[top] = std::ceil(stack[top]);
        break;
    }
  }
  return stack[0];
}

}  // namespace riley::fem
