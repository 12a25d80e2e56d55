#pragma once
// Inverse Laplace transforms of the elementary fractions that appear in the Maxey–Riley equation
// with the Boussinesq–Basset force: s^(−m) / (√s − α), α complex, m = 0, 1, 2, ...
//
//   L^{-1}{ 1/(√s − α) }        = 1/√(π t) + α E(α, t),       E(α, t) = exp(α² t) erfc(−α √t)
//   L^{-1}{ s^(−m)/(√s − α) }   = t^(m − 1/2) Σ_{n ≥ 2m−1} (α √t)^(n − 2m + 1) / Γ(n/2 + 1)
//                               = α^(1 − 2m) [E(α, t) − Σ_{n=0}^{2m−2} (α √t)^n / Γ(n/2 + 1)],  m ≥
//                               1
//
// The first pair is standard (Abramowitz & Stegun, table 29.3, with a → −α); the others follow by
// integrating in t (division by s), using E(α, t) = Σ_{n≥0} (α √t)^n / Γ(n/2 + 1). These are the
// building blocks of the solutions of Xu & Nadim (2015) and Candelier et al. (2004).
// E is evaluated as erfcx(−α √t) (faddeeva.hpp). For |α √t| ≤ 1.5 and m ≥ 1 the power series is
// summed instead, to avoid the cancellation in E minus its Taylor polynomial.
#include <complex>

namespace riley::reference {

// E(α, t) = exp(α² t) erfc(−α √t).
std::complex<double> exp_erfc(std::complex<double> alpha, double t);

// The regular part of L^{-1}{ s^(−m) / (√s − α) } at t ≥ 0:
//   m = 0: α E(α, t)  (the α-independent singular term 1/√(π t) is left out: callers sum it with
//          its exact coefficient),
//   m ≥ 1: the whole inverse (it vanishes at t = 0).
std::complex<double> sqrt_pole_inverse(std::complex<double> alpha, double t, int inverse_s_power);

namespace detail {
// The two evaluations of g_m(x) = Σ_{n ≥ 2m−1} x^(n−2m+1)/Γ(n/2 + 1), m ≥ 1, used on either side
// of |x| = 1.5 (exposed for the tests, which check that they agree where both are accurate).
std::complex<double> remainder_series(std::complex<double> x, int m);
std::complex<double> remainder_closed(std::complex<double> x, int m);
}  // namespace detail

}  // namespace riley::reference
