#include "history/history_integral.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/error.hpp"
#include "history/block_kernels.hpp"
#include "history/exponential_weights.hpp"
#include "history/particle_blocks.hpp"
#include "history/quadrature_clock.hpp"
#include "history/window_weights.hpp"

namespace riley::history {
namespace {

using detail::for_each_block_piece;
using detail::partial_block_known_part;
using detail::StepPlan;
using detail::whole_block_known_part;

int checked_window_steps(const Settings& settings, double quadrature_step) {
  if (settings.method != Method::window && settings.method != Method::window_tail) {
    return 0;
  }
  if (!(settings.window > 0.0) || !std::isfinite(settings.window)) {
    throw core::InputError("history.window", "expected a window time t_w > 0 (s)");
  }
  const double steps = std::round(settings.window / quadrature_step);
  if (steps < 1.0 || steps > 1e6) {
    throw core::InputError("history.window",
                           "t_w / h = " + std::to_string(settings.window / quadrature_step) +
                               " quadrature steps; expected 1 … 10^6 (h = N_q Δt)");
  }
  return static_cast<int>(steps);
}

void check_settings(const Settings& settings, double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    throw core::InputError("time step", "expected Δt > 0 for the history integral");
  }
  if (settings.order < 1 || settings.order > kMaxQuadratureOrder) {
    throw core::InputError("history.order", "expected a quadrature order 1, 2 or 3");
  }
  if (settings.quadrature_substeps < 1) {
    throw core::InputError("history.quadrature_substeps", "expected N_q ≥ 1");
  }
  if (settings.method == Method::window_tail) {
    const KernelTable& kernel = settings.kernel;
    if (kernel.size() == 0 || kernel.a.size() != kernel.t_normalized.size()) {
      throw core::InputError("history.kernel",
                             "window_tail needs a kernel table with m ≥ 1 terms (a_i, t̃_i)");
    }
    for (std::size_t i = 0; i < kernel.size(); ++i) {
      if (!std::isfinite(kernel.a[i]) || !(kernel.t_normalized[i] > 0.0) ||
          !std::isfinite(kernel.t_normalized[i])) {
        throw core::InputError("history.kernel", "expected finite a_i and t̃_i > 0");
      }
    }
  }
}

}  // namespace

struct HistoryIntegral::State {
  enum class Phase { before_step, in_step };

  Settings settings;
  std::size_t count = 0;
  double dt = 0.0;
  double quadrature_step = 0.0;  // h = N_q Δt
  int window_steps = 0;          // N_w; 0 for "full" (unbounded) and "none"
  QuadratureClock clock;
  ParticleBlocks blocks;
  int ring_rows = 0;   // slots for f (N_w + 1, or the growing capacity for "full")
  int tail_terms = 0;  // m for window_tail
  int departed_order = 1;

  std::vector<double> alpha;  // √(e/t_i)
  std::vector<double> beta;   // −1/(2 t_i)
  std::vector<double> decay;  // e^{β_i Δt}
  std::vector<double> row_weight;
  std::vector<double> departed_weight;
  std::vector<double> mu;
  StepPlan plan;
  double current_weight = 0.0;
  Phase phase = Phase::before_step;

  State(const Settings& s, std::size_t particles, double time_step)
      : settings(s),
        count(particles),
        dt(time_step),
        quadrature_step(s.quadrature_substeps * time_step),
        window_steps(checked_window_steps(s, quadrature_step)),
        clock(s.quadrature_substeps, window_steps) {
    if (settings.method == Method::none) {
      return;
    }
    ring_rows = window_steps > 0 ? window_steps + 1 : 16;
    if (settings.method == Method::window_tail) {
      tail_terms = static_cast<int>(settings.kernel.size());
      // The departing interval is interpolated through τ_a … τ_a+p, all complete grid points
      // while p ≤ N_w − 1 … N_w (Eq. B.7 with o_0 = 0); a window of N_w < p steps lowers p.
      departed_order = std::min(settings.order, window_steps);
      const double window_time = window_steps * quadrature_step;
      for (int i = 0; i < tail_terms; ++i) {
        const double t_i = settings.kernel.t_normalized[i] * window_time;
        alpha.push_back(std::sqrt(std::numbers::e / t_i));
        beta.push_back(-0.5 / t_i);
        decay.push_back(std::exp(beta.back() * dt));
      }
      departed_weight.assign(static_cast<std::size_t>(tail_terms) * (departed_order + 1), 0.0);
    }
    blocks.reset(particles, ring_rows + tail_terms);
    row_weight.assign(ring_rows, 0.0);
  }

  bool full() const { return settings.method == Method::full; }
  int row_of(std::int64_t point) const {
    return full() ? static_cast<int>(point) : static_cast<int>(point % ring_rows);
  }

  void grow_ring(std::int64_t needed_rows) {
    int rows = ring_rows;
    while (rows < needed_rows) {
      rows *= 2;
    }
    blocks.grow(rows);
    ring_rows = rows;
    row_weight.assign(ring_rows, 0.0);
  }

  void plan_step() {
    const std::int64_t newest = clock.newest_point();
    const int n = clock.intervals();
    if (full() && newest + 1 > ring_rows) {
      grow_ring(newest + 1);
    }
    // Window weights (thesis Eq. 3.26 with App. B): the start uses the highest order the points
    // allow, min(p, n); with newest_in_last_interval_only the other intervals must find p + 1
    // grid points, min(p, n − 1), so that w_0 stays positive from the first step on.
    int order = std::min(settings.order, n);
    if (settings.stencil == StencilRule::newest_in_last_interval_only && n >= 2) {
      order = std::min(order, n - 1);
    }
    mu.resize(static_cast<std::size_t>(n) + 1);
    window_weights(order, n, clock.phi(), mu, settings.stencil);
    const double root_h = std::sqrt(quadrature_step);
    current_weight = root_h * mu[0];
    const int active = static_cast<int>(std::min<std::int64_t>(ring_rows, newest + 1));
    std::fill(row_weight.begin(), row_weight.begin() + active, 0.0);
    for (int j = 1; j <= n; ++j) {
      row_weight[row_of(newest - j)] = root_h * mu[j];
    }

    plan = StepPlan{};
    plan.active_rows = active;
    plan.row_weight = row_weight.data();
    plan.tail_terms = tail_terms;
    plan.tail_row = ring_rows;
    plan.decay = decay.data();
    plan.interval_left = tail_terms > 0 && clock.interval_left_window();
    if (plan.interval_left) {
      // F_d,i over [τ_a, τ_a + h], a = g − N_w − 1, at distance D = (n − 1 + φ)h (Eq. 3.34).
      const std::int64_t departed = clock.departed_point();
      const int points = departed_order + 1;
      plan.departed_points = points;
      for (int q = 0; q < points; ++q) {
        plan.departed_row[q] = row_of(departed + q);
      }
      const double distance = clock.window_length_in_steps() * quadrature_step;
      std::array<double, kMaxQuadratureOrder + 1> c{};
      for (int i = 0; i < tail_terms; ++i) {
        exponential_interval_weights(beta[i] * quadrature_step,
                                     std::span<double>(c.data(), points));
        const double scale =
            settings.kernel.a[i] * alpha[i] * std::exp(beta[i] * distance) * quadrature_step;
        for (int q = 0; q < points; ++q) {
          departed_weight[static_cast<std::size_t>(i) * points + q] = scale * c[q];
        }
      }
      plan.departed_weight = departed_weight.data();
    }
  }

  void write_newest(std::size_t first, std::size_t particles, const double* fx, const double* fy,
                    const double* fz) {
    const int row = row_of(clock.newest_point());
    for_each_block_piece(first, particles, [&](std::size_t b, int lo, int hi, std::size_t at) {
      double* values = blocks.block(b) + row * kRowDoubles;
      for (int l = lo; l < hi; ++l) {
        values[l] = fx[at + (l - lo)];
        values[kLanes + l] = fy[at + (l - lo)];
        values[2 * kLanes + l] = fz[at + (l - lo)];
      }
    });
  }

  void check_range(std::size_t first, std::size_t particles, const char* what) const {
    if (first > count || particles > count - first) {
      throw std::out_of_range(std::string("HistoryIntegral::") + what +
                              ": particle range outside [0, size())");
    }
  }
};

HistoryIntegral::HistoryIntegral(const Settings& settings, std::size_t count, double dt) {
  check_settings(settings, dt);
  state_ = std::make_unique<State>(settings, count, dt);
}

HistoryIntegral::~HistoryIntegral() = default;
HistoryIntegral::HistoryIntegral(HistoryIntegral&&) noexcept = default;
HistoryIntegral& HistoryIntegral::operator=(HistoryIntegral&&) noexcept = default;

void HistoryIntegral::start(std::size_t first, std::size_t count, const double* fx,
                            const double* fy, const double* fz) {
  State& s = *state_;
  s.check_range(first, count, "start");
  if (s.clock.step() != 0 || s.phase != State::Phase::before_step) {
    throw std::logic_error("HistoryIntegral::start: only before the first step");
  }
  if (s.settings.method == Method::none) {
    return;
  }
  s.write_newest(first, count, fx, fy, fz);
}

void HistoryIntegral::advance() {
  State& s = *state_;
  if (s.phase != State::Phase::before_step) {
    throw std::logic_error("HistoryIntegral::advance: finish_step() of the last step missing");
  }
  s.clock.advance();
  s.phase = State::Phase::in_step;
  if (s.settings.method == Method::none) {
    s.current_weight = 0.0;
    return;
  }
  s.plan_step();
}

double HistoryIntegral::current_weight() const {
  return state_->current_weight;
}

void HistoryIntegral::known_part(std::size_t first, std::size_t count, double* kx, double* ky,
                                 double* kz) {
  State& s = *state_;
  s.check_range(first, count, "known_part");
  if (s.phase != State::Phase::in_step) {
    throw std::logic_error("HistoryIntegral::known_part: call advance() first");
  }
  if (s.settings.method == Method::none) {
    std::fill(kx, kx + count, 0.0);
    std::fill(ky, ky + count, 0.0);
    std::fill(kz, kz + count, 0.0);
    return;
  }
  const StepPlan& plan = s.plan;
  const int points = plan.interval_left ? plan.departed_points : 0;
  for_each_block_piece(first, count, [&](std::size_t b, int lo, int hi, std::size_t at) {
    double* block = s.blocks.block(b);
    if (lo != 0 || hi != kLanes) {
      partial_block_known_part(plan, block, lo, hi, kx + at, ky + at, kz + at);
      return;
    }
    switch (points) {
      case 0:
        whole_block_known_part<0>(plan, block, kx + at, ky + at, kz + at);
        break;
      case 2:
        whole_block_known_part<2>(plan, block, kx + at, ky + at, kz + at);
        break;
      case 3:
        whole_block_known_part<3>(plan, block, kx + at, ky + at, kz + at);
        break;
      default:
        whole_block_known_part<4>(plan, block, kx + at, ky + at, kz + at);
        break;
    }
  });
}

void HistoryIntegral::store(std::size_t first, std::size_t count, const double* fx,
                            const double* fy, const double* fz) {
  State& s = *state_;
  s.check_range(first, count, "store");
  if (s.phase != State::Phase::in_step) {
    throw std::logic_error("HistoryIntegral::store: call advance() first");
  }
  if (s.settings.method == Method::none) {
    return;
  }
  s.write_newest(first, count, fx, fy, fz);
}

void HistoryIntegral::finish_step() {
  State& s = *state_;
  if (s.phase != State::Phase::in_step) {
    throw std::logic_error("HistoryIntegral::finish_step: no step in progress");
  }
  s.phase = State::Phase::before_step;
}

std::size_t HistoryIntegral::size() const {
  return state_->count;
}

const Settings& HistoryIntegral::settings() const {
  return state_->settings;
}

std::size_t HistoryIntegral::bytes_per_particle() const {
  const State& s = *state_;
  constexpr std::size_t kVectorBytes = kComponents * sizeof(double);  // 24
  switch (s.settings.method) {
    case Method::none:
      return 0;
    case Method::full:
      return kVectorBytes * static_cast<std::size_t>(s.clock.newest_point() + 1);
    case Method::window:
    case Method::window_tail:
      return kVectorBytes * static_cast<std::size_t>(s.ring_rows + s.tail_terms);
  }
  return 0;
}

int HistoryIntegral::window_steps() const {
  return state_->window_steps;
}

double HistoryIntegral::window_time() const {
  return state_->window_steps * state_->quadrature_step;
}

double HistoryIntegral::quadrature_step() const {
  return state_->quadrature_step;
}

long HistoryIntegral::step() const {
  return static_cast<long>(state_->clock.step());
}

double HistoryIntegral::phi() const {
  return state_->clock.phi();
}

int HistoryIntegral::intervals() const {
  return state_->clock.intervals();
}

}  // namespace riley::history
