#pragma once
// Generalized Daitche weights of the window quadrature (thesis Eq. 3.26–3.30, Appendix B):
//
//   ∫_{τ_0}^{τ_n} f(τ) / √(τ_n − τ) dτ ≈ √h Σ_{j=0}^{n} μ_j f(τ_{n−j}),
//
// for the points τ_0 … τ_{n−1} spaced h and a last step τ_n − τ_{n−1} = φh, φ ∈ (0, 1].
// On each interval [τ_i, τ_{i+1}] f is replaced by its Lagrange interpolant of degree p through
// τ_{o_i} … τ_{o_i+p}, o_i = clamp(i − ⌊(p−1)/2⌋, 0, n − p): the stencil as close to the interval
// as the points allow, centred for odd p and with the extra point to the right for even p (the
// correction of thesis App. B, Fig. B.3). μ_j is the exact integral of the resulting piecewise
// cardinal function of τ_{n−j} against the kernel. Note: Eq. (B.7) as printed starts its middle
// case at i > ⌊p/2⌋; for p = 2 that does not reproduce Eq. (3.28) — the rule above does.
//
// The printed closed forms (3.29)/(3.30) are damaged (NOTES.md), so the weights are built from
// this definition: with s = (τ_n − τ)/h = u², each interval's integral becomes ∫ 2 L(u²) du of a
// polynomial of degree 2p in u, which the (p+1)-point Gauss–Legendre rule integrates exactly. Node
// differences are formed in local coordinates, so the weights keep full precision for any n
// (the closed forms lose ~3 log10(j) digits to cancellation at large j).
//
// Examples (φ = 1): p = 1, μ_0 = 4/3; p = 2, n ≥ 3, μ_0 = (4/5)√2 (Eq. 3.27, 3.28).
// Order p = 1, 2, 3 (Daitche 2013) with 1 ≤ p ≤ n.
#include <span>
#include <vector>

namespace riley::history {

inline constexpr int kMaxQuadratureOrder = 3;

// Which points interpolate the intervals next to the newest point τ_n, which lies only φh after
// τ_{n−1} when the quadrature is substepped.
enum class StencilRule {
  // Thesis App. B (Fig. B.3): every interval uses the p + 1 points nearest to it, τ_n included.
  // Reproduces Daitche's (3.27)/(3.28) at φ = 1. For p ≥ 2 the stencil of [τ_{n−2}, τ_{n−1}]
  // contains the nearly coincident τ_{n−1}, τ_n when φ is small, and w_0 = μ_0 √h becomes negative
  // and ~ −1/φ (p = 2: μ_0 = (4/(15φ))√(1+φ)(4φ − 1), Eq. B.13), which can make the
  // semi-implicit mass m_p + m_f/2 + C_B w_0 of thesis Eq. (3.56) vanish or turn negative.
  nearest,
  // Only the last interval [τ_{n−1}, τ_n] uses τ_n; every other interval uses the nearest p + 1
  // grid points among τ_0 … τ_{n−1} (uniform spacing h). Same order p + 1; w_0 > 0 for every φ.
  // At φ = 1 the weights of τ_n … τ_{n−p−1} differ from (3.28). (Falls back to `nearest` while
  // the window has fewer than p + 1 grid points.)
  newest_in_last_interval_only,
};

// Stencil start o_i of interval i ∈ [0, n) for order p ≤ n (thesis App. B, Eq. B.7 corrected).
int stencil_start(int order, int intervals, int interval, StencilRule rule = StencilRule::nearest);

// μ_0 … μ_n (dimensionless: multiply by √h) for order p, n intervals, last step φh.
void window_weights(int order, int intervals, double phi, std::span<double> mu,
                    StencilRule rule = StencilRule::nearest);
std::vector<double> window_weights(int order, int intervals, double phi,
                                   StencilRule rule = StencilRule::nearest);

}  // namespace riley::history
