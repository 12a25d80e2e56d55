#pragma once
// Bookkeeping of the two time grids of the history quadrature (thesis §3.3.1, Eq. 3.25, Fig. 3.2).
//
// The particle integrator steps t_k = t0 + k Δt. The quadrature points are τ_g = t0 + g h,
// h = N_q Δt, plus the newest point τ_n = t_k, which lies φh after the last complete point:
//
//   g      = ⌈k / N_q⌉            index of the newest point (it becomes τ_g = t0 + g h when φ = 1)
//   φ      = (k − (g − 1) N_q)/N_q ∈ (0, 1]
//   n      = min(g, N_w)          quadrature intervals in the window: n − 1 of length h, the last
//   φh window = (n − 1 + φ) h        = t_w + (φ − 1)h once the window is full (thesis Eq. 3.33)
//
// The window holds the points g − n … g. When a new quadrature interval starts (φ = 1/N_q) and the
// window is full, the oldest point g − N_w − 1 leaves: the interval [τ_{g−N_w−1}, τ_{g−N_w}] moves
// from the window to the tail (thesis Eq. 3.34); otherwise nothing leaves (Eq. 3.35).
#include <cstdint>

namespace riley::history {

class QuadratureClock {
 public:
  // `window_steps` = N_w ≥ 1, or 0 for an unbounded window (the whole history is kept).
  QuadratureClock(int substeps, int window_steps);

  // One time step Δt of the particle integrator: k → k + 1.
  void advance();

  std::int64_t step() const { return step_; }                  // k
  std::int64_t newest_point() const { return newest_point_; }  // g
  std::int64_t oldest_point() const { return newest_point_ - intervals_; }
  int intervals() const { return intervals_; }                             // n
  double phi() const { return phi_; }                                      // φ (1 at k = 0)
  double window_length_in_steps() const { return intervals_ - 1 + phi_; }  // (n − 1 + φ), in h
  // True when, at this step, the interval [τ_{g−N_w−1}, τ_{g−N_w}] left the window.
  bool interval_left_window() const { return interval_left_; }
  // Index of the point that left (g − N_w − 1); valid only if interval_left_window().
  std::int64_t departed_point() const { return newest_point_ - window_steps_ - 1; }

  int substeps() const { return substeps_; }
  int window_steps() const { return window_steps_; }  // 0: unbounded

 private:
  int substeps_;
  int window_steps_;
  std::int64_t step_ = 0;
  std::int64_t newest_point_ = 0;
  int intervals_ = 0;
  double phi_ = 1.0;
  bool interval_left_ = false;
};

}  // namespace riley::history
