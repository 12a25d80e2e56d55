#pragma once
// Numerical inverse Laplace transform by the fixed Talbot method (J. Abate & P. P. Valkó,
// "Multi-precision Laplace transform inversion", Int. J. Numer. Meth. Eng. 60 (2004) 979–993):
// the Bromwich integral is deformed onto the contour s(θ) = r θ (cot θ + i), −π < θ < π,
// r = 2M/(5t), and integrated by the trapezoidal rule with M nodes:
//   f(t) ≈ (r/M) [ ½ F(r) e^{rt} + Σ_{k=1}^{M−1} Re( e^{t s(θ_k)} F(s(θ_k)) (1 + i σ(θ_k)) ) ],
//   θ_k = kπ/M,  σ(θ) = θ + (θ cot θ − 1) cot θ.
// The contour wraps around the negative real axis, so it suits transforms whose singularities
// lie on or near it: branch points at s = 0 (√s terms) and real negative poles. All other
// singularities must be inside the contour (|Im s| < rπ near the origin), or be moved there by the
// shift (f(t) = e^{γt} L^{-1}{F(s + γ)}), or be subtracted (pole_subtraction.hpp). Oscillatory f
// at long times are the weak point: use de Hoog's method or subtract the poles.
// Accuracy in long double: about 1e-13 relative with M = 24 for the transforms of the tests.
#include <complex>

#include "reference/laplace_transform.hpp"

namespace riley::reference {

struct TalbotOptions {
  int nodes = 24;      // M; the accuracy grows with M until rounding (e^{rt} = e^{0.4 M}) wins
  double shift = 0.0;  // γ: for singularities with Re s > 0, γ ≥ their largest real part
};

// f(t) for a real-valued f (F(conj s) = conj F(s)), t > 0.
double talbot_inverse(const LaplaceTransform& transform, double t,
                      const TalbotOptions& options = {});

// f(t) for a complex-valued f: the whole contour −π < θ < π is summed.
std::complex<double> talbot_inverse_complex(const LaplaceTransform& transform, double t,
                                            const TalbotOptions& options = {});

}  // namespace riley::reference
