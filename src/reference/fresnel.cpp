#include "reference/fresnel.hpp"

#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace riley::reference {
namespace {

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

// x ≤ 1.5: C(x) + i S(x) = ∫_0^x e^{iπs²/2} ds = x Σ_k (iθ)^k / (k! (2k + 1)), θ = πx²/2.
// The largest term is ≈ e^θ/√(2πθ) ≈ 7 at θ = 3.53, so less than one digit is lost.
FresnelIntegrals fresnel_series(double x, double theta) {
  double term = 1.0;  // θ^k / k!
  double c = 0.0;
  double s = 0.0;
  for (int k = 0; k < 60; ++k) {
    const double contribution = term / (2.0 * k + 1.0);
    switch (k % 4) {  // i^k = 1, i, −1, −i
      case 0:
        c += contribution;
        break;
      case 1:
        s += contribution;
        break;
      case 2:
        c -= contribution;
        break;
      default:
        s -= contribution;
        break;
    }
    if (contribution < kEpsilon * 1e-2 * (std::abs(c) + std::abs(s))) {
      break;
    }
    term *= theta / (k + 1.0);
  }
  return {x * c, x * s};
}

// x > 1.5: C + iS = ((1 + i)/2) erf(z), z = (√π/2)(1 − i)x, and
//   erfc(z) = (2z/√π) e^{−z²} / (2z² + 1 − 1·2/(2z² + 5 − 3·4/(2z² + 9 − …)))
// (the even contraction of A&S 7.1.29's continued fraction), evaluated by the modified Lentz
// method. Here 2z² + 1 = 1 − iπx², 2z/√π = (1 − i)x and e^{−z²} = e^{iπx²/2}.
FresnelIntegrals fresnel_continued_fraction(double x, double theta) {
  using Complex = std::complex<double>;
  constexpr double kTiny = 1e-300;
  const double pi_x2 = 2.0 * theta;
  Complex b(1.0, -pi_x2);
  Complex c = 1.0 / kTiny;
  Complex d = 1.0 / b;
  Complex h = d;
  for (int k = 1; k < 100000; ++k) {
    const double odd = 2.0 * k - 1.0;
    const double a = -odd * (odd + 1.0);
    b += 4.0;
    d = 1.0 / (a * d + b);
    c = b + a / c;
    const Complex delta = c * d;
    h *= delta;
    if (std::abs(delta - 1.0) < kEpsilon) {
      break;
    }
  }
  const Complex phase(std::cos(theta), std::sin(theta));
  const Complex erfc_z = Complex(x, -x) * phase * h;
  const Complex cs = Complex(0.5, 0.5) * (1.0 - erfc_z);
  return {cs.real(), cs.imag()};
}

// x ≥ 0 with its phase θ = πx²/2. Measured against mpmath (320 points in [0, 8]): the series is
// within 3.3e-16 below the switch, the continued fraction within 5.6e-16 above it (it is worse,
// up to 2.3e-15, just above x = 1, hence the switch at 1.5).
FresnelIntegrals fresnel_nonnegative(double x, double theta) {
  if (x <= 1.5) {
    return fresnel_series(x, theta);
  }
  if (std::isinf(x)) {
    return {0.5, 0.5};
  }
  return fresnel_continued_fraction(x, theta);
}

}  // namespace

FresnelIntegrals fresnel_from_phase(double theta) {
  if (!(theta >= 0.0)) {
    throw std::invalid_argument("fresnel_from_phase: θ must be ≥ 0");
  }
  return fresnel_nonnegative(std::sqrt(2.0 * theta / std::numbers::pi), theta);
}

FresnelIntegrals fresnel(double x) {
  const double ax = std::abs(x);
  FresnelIntegrals result = fresnel_nonnegative(ax, 0.5 * std::numbers::pi * ax * ax);
  if (x < 0.0) {
    result.c = -result.c;
    result.s = -result.s;
  }
  return result;
}

}  // namespace riley::reference
