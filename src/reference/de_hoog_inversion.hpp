#pragma once
// Numerical inverse Laplace transform by the method of F. R. de Hoog, J. H. Knight & A. N. Stokes,
// "An improved method for numerical inversion of Laplace transforms", SIAM J. Sci. Stat. Comput.
// 3 (1982) 357–366.
//
// The Bromwich integral on Re s = γ is discretized by the trapezoidal rule with period 2T:
//   f(t) ≈ (e^{γt}/T) Re[ F(γ)/2 + Σ_{k≥1} F(γ + ikπ/T) z^k ],   z = e^{iπt/T},
// and the power series in z is summed by its diagonal Padé approximant (a continued fraction
// built with the quotient–difference algorithm), with the "improved remainder" of de Hoog et al.
// γ = α − ln(tolerance)/(2T), α ≥ the largest real part of the singularities of F (the abscissa
// of convergence), makes the discretization error ≈ tolerance.
// The line is straight, so singularities off the real axis (oscillations) are allowed; accuracy
// degrades when f makes many oscillations over [0, 2T] (measured on the Candelier et al. 2004
// spiral with M = 40: 4e-14 up to 3 revolutions, 3e-11 at 5, 6e-6 at 8, nothing left at 16).
// Then subtract the poles (pole_subtraction.hpp).
#include <complex>

#include "reference/laplace_transform.hpp"

namespace riley::reference {

struct DeHoogOptions {
  int terms = 24;              // M: 2M + 1 samples of F
  double period_factor = 2.0;  // T = period_factor · t
  double tolerance = 1e-19;    // target discretization error (relative to e^{αt})
  double abscissa = 0.0;       // α: largest real part of the singularities of F
};

// f(t) for a real-valued f (F(conj s) = conj F(s)), t > 0.
double de_hoog_inverse(const LaplaceTransform& transform, double t,
                       const DeHoogOptions& options = {});

// f(t) for a complex-valued f (inverts the transforms of the real and imaginary parts).
std::complex<double> de_hoog_inverse_complex(const LaplaceTransform& transform, double t,
                                             const DeHoogOptions& options = {});

}  // namespace riley::reference
