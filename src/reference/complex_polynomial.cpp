#include "reference/complex_polynomial.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "core/error.hpp"

namespace riley::reference {

using Complex = ComplexPolynomial::Complex;
using LongComplex = std::complex<long double>;

ComplexPolynomial::ComplexPolynomial(std::vector<Complex> ascending_coefficients)
    : coefficients_(std::move(ascending_coefficients)) {
  while (!coefficients_.empty() && coefficients_.back() == Complex(0.0, 0.0)) {
    coefficients_.pop_back();
  }
}

ComplexPolynomial::ComplexPolynomial(std::initializer_list<Complex> ascending_coefficients)
    : ComplexPolynomial(std::vector<Complex>(ascending_coefficients)) {}

Complex ComplexPolynomial::coefficient(int k) const {
  return (k >= 0 && k <= degree()) ? coefficients_[k] : Complex(0.0, 0.0);
}

LongComplex ComplexPolynomial::operator()(LongComplex q) const {
  LongComplex value = 0.0L;
  for (auto it = coefficients_.rbegin(); it != coefficients_.rend(); ++it) {
    value = value * q + LongComplex(it->real(), it->imag());
  }
  return value;
}

Complex ComplexPolynomial::operator()(Complex q) const {
  const LongComplex value = (*this)(LongComplex(q.real(), q.imag()));
  return {static_cast<double>(value.real()), static_cast<double>(value.imag())};
}

ComplexPolynomial ComplexPolynomial::derivative() const {
  std::vector<Complex> result;
  for (int k = 1; k <= degree(); ++k) result.push_back(static_cast<double>(k) * coefficients_[k]);
  return ComplexPolynomial(std::move(result));
}

ComplexPolynomial ComplexPolynomial::operator+(const ComplexPolynomial& other) const {
  std::vector<Complex> result(std::max(coefficients_.size(), other.coefficients_.size()));
  for (std::size_t k = 0; k < result.size(); ++k) {
    result[k] = coefficient(static_cast<int>(k)) + other.coefficient(static_cast<int>(k));
  }
  return ComplexPolynomial(std::move(result));
}

ComplexPolynomial ComplexPolynomial::operator-(const ComplexPolynomial& other) const {
  return *this + other * Complex(-1.0, 0.0);
}

ComplexPolynomial ComplexPolynomial::operator*(const ComplexPolynomial& other) const {
  if (is_zero() || other.is_zero()) return {};
  std::vector<Complex> result(coefficients_.size() + other.coefficients_.size() - 1);
  for (std::size_t i = 0; i < coefficients_.size(); ++i) {
    for (std::size_t j = 0; j < other.coefficients_.size(); ++j) {
      result[i + j] += coefficients_[i] * other.coefficients_[j];
    }
  }
  return ComplexPolynomial(std::move(result));
}

ComplexPolynomial ComplexPolynomial::operator*(Complex factor) const {
  std::vector<Complex> result = coefficients_;
  for (auto& c : result) c *= factor;
  return ComplexPolynomial(std::move(result));
}

ComplexPolynomial ComplexPolynomial::shifted(int k) const {
  if (is_zero()) return {};
  std::vector<Complex> result(static_cast<std::size_t>(k), Complex(0.0, 0.0));
  result.insert(result.end(), coefficients_.begin(), coefficients_.end());
  return ComplexPolynomial(std::move(result));
}

std::vector<Complex> ComplexPolynomial::roots() const {
  const int n = degree();
  if (n < 1) throw core::SolverError("ComplexPolynomial::roots: the polynomial has no roots");
  // Aberth–Ehrlich simultaneous iteration in long double (O. Aberth, Math. Comp. 27 (1973)
  // 339–344): z_i ← z_i − ρ_i / (1 − ρ_i Σ_{j≠i} 1/(z_i − z_j)), ρ_i = p(z_i)/p'(z_i).
  // Cubic convergence for simple roots; a double root is found to √ε (as good as it is defined).
  const ComplexPolynomial slope = derivative();
  // Start on a circle of radius max_k |c_k/c_n|^{1/(n−k)} (Fujiwara-type bound), rotated off the
  // axes so that no start is symmetric with respect to real coefficients.
  long double radius = 0.0L;
  for (int k = 0; k < n; ++k) {
    const long double ratio = std::abs(coefficients_[k] / coefficients_[n]);
    if (ratio > 0.0L) radius = std::max(radius, std::pow(ratio, 1.0L / (n - k)));
  }
  if (radius == 0.0L) radius = 1.0L;
  std::vector<LongComplex> z(n);
  for (int i = 0; i < n; ++i) {
    z[i] = std::polar(radius, 2.0L * std::numbers::pi_v<long double> * i / n + 0.4L);
  }
  constexpr long double tolerance = 4.0L * std::numeric_limits<long double>::epsilon();
  bool converged = false;
  for (int iteration = 0; iteration < 1000 && !converged; ++iteration) {
    converged = true;
    for (int i = 0; i < n; ++i) {
      const LongComplex value = (*this)(z[i]);
      if (value == LongComplex(0.0L, 0.0L)) continue;  // exact root
      const LongComplex ratio = value / slope(z[i]);
      LongComplex repulsion = 0.0L;
      for (int j = 0; j < n; ++j) {
        if (j != i) repulsion += 1.0L / (z[i] - z[j]);
      }
      const LongComplex step = ratio / (1.0L - ratio * repulsion);
      if (!std::isfinite(step.real()) || !std::isfinite(step.imag())) continue;
      z[i] -= step;
      if (std::abs(step) > tolerance * std::max(std::abs(z[i]), radius * tolerance))
        converged = false;
    }
  }
  std::vector<Complex> result;
  for (const auto& root : z) {
    result.emplace_back(static_cast<double>(root.real()), static_cast<double>(root.imag()));
  }
  return result;
}

}  // namespace riley::reference
