#pragma once
// The Boussinesq–Basset history integral for a group of particles that share one time grid.
//
//   I(t) = ∫_{t0}^{t} K_B(t − τ) f(τ) dτ,   K_B(s) = s^(−1/2),   f = u − v (+ a²Δu/6)
//
// thesis Eq. (3.2); the history force is F_H = C_B dI/dt (C_B = 6a²√(πρ_f μ)), discretized by
// the particle integrator as C_B (I_{k+1} − I_k) (thesis Eq. 3.52–3.56).
//
// The window [t − t_w, t] is integrated with generalized Daitche weights (thesis Eq. 3.26–3.30,
// App. B; last quadrature step of length φh, h = N_q Δt); the tail [t0, t − t_w] with a sum of
// exponentials (van Hinsberg et al. 2011; thesis Eq. 3.12–3.19, 3.33–3.37). Memory per particle
// is bounded: 24 (m + 1 + N_w) bytes of history state (thesis Eq. 3.72) for "window_tail".
//
// Use, once per time step Δt of the particle integrator:
//   history.advance();                              // grid to t_{k+1}: φ, n, weights
//   for each block of particles [first, first + count):
//     history.known_part(first, count, kx, ky, kz); // Σ_{j≥1} w_j f(τ_{n−j}) + tail, at t_{k+1}
//     ... solve for v_{k+1}, with I_{k+1} = current_weight() f_{k+1} + known ...
//     history.store(first, count, fx, fy, fz);      // f_{k+1} at τ_n = t_{k+1}
//   history.finish_step();
// Blocks may be processed in parallel (disjoint particle ranges); known_part() must be called
// exactly once per particle per step, before store().
//
// Arrays: for a range [first, first + count), fx[i] (and kx[i], …) belongs to particle first + i;
// pass `x.data() + first` when the caller's arrays are indexed by particle. known_part() writes
// (does not add to) kx, ky, kz. Calls out of sequence throw std::logic_error; ranges outside
// [0, size()) throw std::out_of_range.
//
// Time grids (thesis Eq. 3.25): the newest point is t_{k+1}; the complete points are multiples of
// h after t0; φ = (t_{k+1} − τ_{n−1})/h. The window has N_w = round(t_w/h) quadrature steps and the
// tail kernel uses t_i = t̃_i · N_w h, so the effective window time is window_time() = N_w h.
// Order 3 works for any N_q (the weights are built from their definition, window_weights.hpp).
// State layout: blocks of 8 particles (AoSoA, particle_blocks.hpp); nothing is allocated per step
// except by Method::full, whose storage doubles when it fills.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "core/named_choice.hpp"
#include "history/history_kernels.hpp"
#include "history/kernel_table.hpp"
#include "history/window_weights.hpp"

namespace riley::history {

enum class Method {
  none,         // no history force: I ≡ 0
  full,         // the whole history is kept (memory grows with time)
  window,       // only the window [t − t_w, t]; the tail is neglected (Dorgan & Loth 2007)
  window_tail,  // window + exponential tail (MAE; thesis §3.3)
};
inline constexpr core::NamedChoices<Method, 4> methods{
    "history method", {"none", "full", "window", "window_tail"}};

struct Settings {
  Method method = Method::window_tail;
  HistoryKernel kernel_kind;  // the kernel K (history_kernels.hpp)
  int order = 2;                // interpolation order of the quadrature: 1, 2 or 3
  double window = 0.1;          // t_w (s); N_w = round(t_w / h) quadrature steps in the window
  int quadrature_substeps = 1;  // N_q: quadrature step h = N_q Δt (thesis §3.3.1)
  KernelTable kernel;           // a_i, t̃_i of the tail (window_tail only)
  // Addition to the contract: which points interpolate the intervals next to τ_n. The default is
  // the thesis' (App. B); with order ≥ 2 and N_q ≥ 5 it gives current_weight() < 0 at the first
  // substeps (window_weights.hpp), newest_in_last_interval_only keeps it positive.
  StencilRule stencil = StencilRule::nearest;
};

class HistoryIntegral {
 public:
  // `count` particles whose history starts now (t0 = the current time); `dt` is Δt.
  HistoryIntegral(const Settings& settings, std::size_t count, double dt);
  ~HistoryIntegral();
  HistoryIntegral(HistoryIntegral&&) noexcept;
  HistoryIntegral& operator=(HistoryIntegral&&) noexcept;

  // Stores f(t0) for the particles (the first point of the history).
  void start(std::size_t first, std::size_t count, const double* fx, const double* fy,
             const double* fz);

  void advance();
  // Weight of f at the newest point τ_n = t_{k+1} (includes √h; units s^(1/2)).
  double current_weight() const;
  void known_part(std::size_t first, std::size_t count, double* kx, double* ky, double* kz);
  void store(std::size_t first, std::size_t count, const double* fx, const double* fy,
             const double* fz);
  void finish_step();

  std::size_t size() const;
  const Settings& settings() const;
  // Bytes of history state per particle now (grows with time only for Method::full): 24 bytes per
  // stored f value and per tail term, i.e. 24 (m + 1 + N_w) for window_tail (thesis Eq. 3.72),
  // 24 (1 + N_w) for window, 24 (stored points) for full; no other per-particle data.
  std::size_t bytes_per_particle() const;

  // Derived grid quantities (additions to the contract).
  int window_steps() const;        // N_w (0 for full and none)
  double window_time() const;      // N_w h, the t_w that scales the tail kernel
  double quadrature_step() const;  // h = N_q Δt
  long step() const;               // k: steps taken since start
  double phi() const;              // φ of the current step, in (0, 1]
  int intervals() const;           // n: quadrature intervals in the window now

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace riley::history
