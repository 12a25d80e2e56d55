// GCC 12 with -march=native (AVX-512) reports -Wmaybe-uninitialized (at -O3) and -Wuninitialized
// (at -O1, the sanitizer build) inside its own intrinsics headers when it inlines Eigen's
// vectorized min/max and reductions (a known false positive of the _mm512_undefined_pd pattern);
// both are silenced for this file only, as in src/recovery.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"

#include "history/kernel_fit/kernel_fit.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include "history/kernel_error.hpp"
#include "history/kernel_fit/bounded_quasi_newton.hpp"
#include "history/kernel_fit/box_qp.hpp"
#include "history/kernel_fit/fit_starts.hpp"
#include "history/kernel_fit/i1_cost.hpp"
#include "history/kernel_fit/nelder_mead.hpp"
#include "history/kernel_fit/tail_quadratic_form.hpp"

namespace riley::history {
namespace {

// Numerical safety box for t̃ (not a modelling constraint, Eq. 3.42 only asks t̃ > 0): an
// exponential with t̃ < 1e-6 is e^{−5e5} at the window, one with t̃ > 1e15 lies beyond any
// simulated time; neither bound is active in any fit we ran.
constexpr double kShortestTime = 1e-6;
constexpr double kLongestTime = 1e15;

struct Candidate {
  Eigen::VectorXd a;
  Eigen::VectorXd t;
  double value = std::numeric_limits<double>::infinity();
};

Eigen::VectorXd to_vector(const std::vector<double>& values) {
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

std::vector<double> to_std(const Eigen::VectorXd& values) {
  return std::vector<double>(values.data(), values.data() + values.size());
}

Eigen::VectorXd clamp_times(const Eigen::VectorXd& t) {
  return t.cwiseMax(kShortestTime).cwiseMin(kLongestTime);
}

// --- I_2 / I_2t: variable projection on s = ln t̃ -------------------------------------------

class SmoothFitter {
 public:
  SmoothFitter(SmoothKernelCost cost, double max_weight) : cost_(cost), max_weight_(max_weight) {}

  // a minimizing the form over 0 ≤ a ≤ a_max, warm-started from `warm` if sized.
  Eigen::VectorXd optimal_weights(const TailQuadraticForm& form,
                                  const Eigen::VectorXd& warm) const {
    const Eigen::Index m = form.linear.size();
    const BoxQpResult qp =
        solve_box_qp(form.matrix.cast<double>(), form.linear.cast<double>(),
                     Eigen::VectorXd::Zero(m), Eigen::VectorXd::Constant(m, max_weight_), warm);
    return qp.x;
  }

  Candidate evaluate(const Eigen::VectorXd& t) const {
    const TailQuadraticForm form = tail_quadratic_form(cost_, to_std(t), false);
    Candidate c{optimal_weights(form, Eigen::VectorXd()), t, 0.0};
    c.value = static_cast<double>(quadratic_form_value(form, c.a));
    return c;
  }

  Candidate local_search(const Eigen::VectorXd& start_times, int& searches) const {
    ++searches;
    const Eigen::Index m = start_times.size();
    Eigen::VectorXd warm;
    const SmoothObjective objective = [&](const Eigen::VectorXd& s, Eigen::VectorXd& gradient) {
      const TailQuadraticForm form = tail_quadratic_form(cost_, to_std(s.array().exp().matrix()));
      warm = optimal_weights(form, warm.size() == m ? warm : Eigen::VectorXd());
      const SmoothCostGradient g = smooth_cost_gradient(form, warm);
      gradient = g.log_times;
      return g.value;
    };
    QuasiNewtonSettings settings;
    settings.first_step = 0.2;
    const QuasiNewtonResult r = minimize_bounded_quasi_newton(
        objective, clamp_times(start_times).array().log().matrix(),
        Eigen::VectorXd::Constant(m, std::log(kShortestTime)),
        Eigen::VectorXd::Constant(m, std::log(kLongestTime)), settings);
    return evaluate(r.x.array().exp().matrix());
  }

 private:
  SmoothKernelCost cost_;
  double max_weight_;
};

// --- I_1: quasi-Newton on the kink e_K(1) = 0 (smoothed-kink fallback), then Nelder–Mead ------

class I1Fitter {
 public:
  explicit I1Fitter(double max_weight) : max_weight_(max_weight) {}

  double exact(const Eigen::VectorXd& a, const Eigen::VectorXd& t) const { return i1_cost(a, t); }

  // One local search: (1) on the kink e_K(1) = 0, where I_1 is smooth (the optimum lies there
  // for every m ≥ 2 we fitted); (2) if that point is not an I_1 minimum (multiplier |μ| ≥ 1, or
  // a weight above a_max), projected L-BFGS with the kink smoothed, ε = I_1 · 1e-2 … 1e-8.
  Candidate local_search(const Eigen::VectorXd& start_a, const Eigen::VectorXd& start_t,
                         int& searches) const {
    ++searches;
    const Eigen::Index m = start_a.size();
    Eigen::VectorXd x(2 * m);
    x << start_a.cwiseMax(0.0).cwiseMin(max_weight_), clamp_times(start_t).array().log().matrix();
    Candidate best = candidate(x);
    const Candidate on_kink = kink_search(best);
    if (on_kink.value < best.value) {
      best = on_kink;
      if (is_kink_minimum(on_kink)) return best;
    }
    for (const double relative : {1e-2, 1e-4, 1e-6, 1e-8})
      best = smoothed_search(best, relative, 1000);
    return best;
  }

  // Derivative-free polish of the exact (kinked) I_1 in (a, ln t̃).
  Candidate polish(const Candidate& start, int& searches) const {
    ++searches;
    const Eigen::Index m = start.a.size();
    Eigen::VectorXd x(2 * m);
    x << start.a, start.t.array().log().matrix();
    Eigen::VectorXd step(2 * m);
    step << (0.02 * start.a.array().max(0.01)).matrix(), Eigen::VectorXd::Constant(m, 0.02);
    NelderMeadSettings settings;
    settings.max_evaluations = 500 * static_cast<int>(2 * m);
    const NelderMeadResult r = minimize_nelder_mead(
        [&](const Eigen::VectorXd& y) {
          return exact(y.head(m), y.tail(m).array().exp().matrix());
        },
        x, step, lower(m), upper(m), settings);
    Candidate c{r.x.head(m), r.x.tail(m).array().exp().matrix(), r.value};
    return c.value < start.value ? c : start;
  }

 private:
  Candidate candidate(const Eigen::VectorXd& x) const {
    const Eigen::Index m = x.size() / 2;
    Candidate c{x.head(m), x.tail(m).array().exp().matrix(), 0.0};
    c.value = exact(c.a, c.t);
    return c;
  }

  // Projected L-BFGS on (a, ln t̃) with the kink smoothed, ε = relative · I_1(start).
  Candidate smoothed_search(const Candidate& start, double relative, int iterations) const {
    const Eigen::Index m = start.a.size();
    I1CostSettings cost_settings;
    cost_settings.window_smoothing = relative * start.value;
    const SmoothObjective objective = [&](const Eigen::VectorXd& y, Eigen::VectorXd& gradient) {
      const I1CostGradient g =
          i1_cost_gradient(y.head(m), y.tail(m).array().exp().matrix(), cost_settings);
      gradient << g.weights, g.log_times;
      return g.value;
    };
    QuasiNewtonSettings settings;
    settings.first_step = 0.05;
    settings.max_iterations = iterations;
    Eigen::VectorXd x(2 * m);
    x << start.a, start.t.array().log().matrix();
    const QuasiNewtonResult r =
        minimize_bounded_quasi_newton(objective, x, lower(m), upper(m), settings);
    const Candidate c = candidate(r.x);
    return c.value < start.value ? c : start;
  }

  // L-BFGS on the kink manifold e_K(1) = 1 − Σ a_i k_i = 0, which is linear in a: with free
  // scales â ≥ 0, a = â / (k·â). There I_1 is the total variation alone, a C¹ function. Chain
  // rule, D = k·â: ∂/∂â_l = (g_l − k_l (g·a))/D and ∂/∂s_l += −(g·a) a_l ∂k_l/∂s_l, with
  // ∂k_l/∂s_l = k_l (λ_l − ½), g = ∂TV/∂a.
  Candidate kink_search(const Candidate& start) const {
    const Eigen::Index m = start.a.size();
    I1CostSettings cost_settings;
    cost_settings.window_term = WindowTerm::omitted;
    const SmoothObjective objective = [&](const Eigen::VectorXd& y, Eigen::VectorXd& gradient) {
      const Eigen::VectorXd t = y.tail(m).array().exp().matrix();
      const Eigen::VectorXd k = window_values(t);
      const double scale = k.dot(y.head(m));
      if (!(scale > 0.0)) return std::numeric_limits<double>::infinity();
      const Eigen::VectorXd a = y.head(m) / scale;
      const I1CostGradient g = i1_cost_gradient(a, t, cost_settings);
      const double ga = g.weights.dot(a);
      gradient.head(m) = (g.weights - ga * k) / scale;
      gradient.tail(m) =
          g.log_times - ga * (a.array() * k.array() * (0.5 / t.array() - 0.5)).matrix();
      return g.value;
    };
    QuasiNewtonSettings settings;
    settings.first_step = 0.05;
    settings.max_iterations = 1000;
    Eigen::VectorXd y(2 * m);
    y << start.a, start.t.array().log().matrix();
    Eigen::VectorXd lower_y = lower(m);
    Eigen::VectorXd upper_y = upper(m);
    upper_y.head(m).setConstant(std::numeric_limits<double>::infinity());
    const QuasiNewtonResult r =
        minimize_bounded_quasi_newton(objective, y, lower_y, upper_y, settings);
    const Eigen::VectorXd t = r.x.tail(m).array().exp().matrix();
    const double scale = window_values(t).dot(r.x.head(m));
    Candidate c{r.x.head(m) / scale, t, 0.0};
    if ((c.a.array() > max_weight_).any() || !(scale > 0.0)) return start;  // outside the box
    c.value = exact(c.a, c.t);
    return c;
  }

  // k_i = K̃_i(1) = t̃_i^{−1/2} e^{(1 − 1/t̃_i)/2}.
  static Eigen::VectorXd window_values(const Eigen::VectorXd& t) {
    return ((0.5 * (1.0 - 1.0 / t.array())).exp() / t.array().sqrt()).matrix();
  }

  // First-order test that a point on the kink is a local minimum of I_1 = |e_K(1)| + TV: for
  // the variables not held at a bound, ∇TV + μ ∇e_K(1) = 0 with |μ| ≤ 1 (the subdifferential of
  // |·| at 0 is [−1, 1]). μ by least squares.
  bool is_kink_minimum(const Candidate& c) const {
    const Eigen::Index m = c.a.size();
    I1CostSettings cost_settings;
    cost_settings.window_term = WindowTerm::omitted;
    const I1CostGradient g = i1_cost_gradient(c.a, c.t, cost_settings);
    const Eigen::VectorXd k = window_values(c.t);
    Eigen::VectorXd variation(2 * m);
    Eigen::VectorXd window(2 * m);
    variation << g.weights, g.log_times;
    window << -k, -(c.a.array() * k.array() * (0.5 / c.t.array() - 0.5)).matrix();
    for (Eigen::Index i = 0; i < m; ++i) {
      if (c.a(i) <= 0.0 || c.a(i) >= max_weight_) {
        variation(i) = 0.0;
        window(i) = 0.0;
      }
    }
    const double multiplier = -variation.dot(window) / window.squaredNorm();
    return std::abs(multiplier) < 1.0;
  }

  Eigen::VectorXd lower(Eigen::Index m) const {
    Eigen::VectorXd l(2 * m);
    l << Eigen::VectorXd::Zero(m), Eigen::VectorXd::Constant(m, std::log(kShortestTime));
    return l;
  }
  Eigen::VectorXd upper(Eigen::Index m) const {
    Eigen::VectorXd u(2 * m);
    u << Eigen::VectorXd::Constant(m, max_weight_),
        Eigen::VectorXd::Constant(m, std::log(kLongestTime));
    return u;
  }
  double max_weight_;
};

// --- assembling the result ---------------------------------------------------------------------

KernelFit make_fit(const Candidate& c, KernelFitCost cost, double cost_value) {
  std::vector<std::size_t> order(static_cast<std::size_t>(c.t.size()));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t p, std::size_t q) {
    return c.t(static_cast<Eigen::Index>(p)) < c.t(static_cast<Eigen::Index>(q));
  });
  KernelFit fit;
  fit.cost = cost;
  fit.table.name = "fit_" + std::string(kernel_fit_cost_name(cost));
  for (const std::size_t i : order) {
    fit.table.a.push_back(c.a(static_cast<Eigen::Index>(i)));
    fit.table.t_normalized.push_back(c.t(static_cast<Eigen::Index>(i)));
  }
  fit.cost_value = cost_value;
  fit.bound_i1 = i1_bound(fit.table).value;
  fit.cost_i2t = i2t_cost(fit.table);
  return fit;
}

void check_settings(const KernelFitSettings& s) {
  if (!(s.max_weight > 0.0) || !std::isfinite(s.max_weight)) {
    throw std::invalid_argument("kernel fit: the upper bound of the weights must be > 0");
  }
  if (s.restarts < 0) throw std::invalid_argument("kernel fit: restarts must be ≥ 0");
  if (s.cost == KernelFitCost::i2th) {
    if (s.fixed_times.empty()) {
      throw std::invalid_argument("kernel fit: cost i2th needs the fixed times t̃_i");
    }
    if (s.exponentials != 0 && s.exponentials != static_cast<int>(s.fixed_times.size())) {
      throw std::invalid_argument("kernel fit: " + std::to_string(s.fixed_times.size()) +
                                  " fixed times given for " + std::to_string(s.exponentials) +
                                  " exponentials");
    }
  } else if (s.exponentials < 1) {
    throw std::invalid_argument("kernel fit: need at least one exponential");
  }
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

std::string_view kernel_fit_cost_name(KernelFitCost cost) {
  switch (cost) {
    case KernelFitCost::i1:
      return "i1";
    case KernelFitCost::i2:
      return "i2";
    case KernelFitCost::i2t:
      return "i2t";
    case KernelFitCost::i2th:
      return "i2th";
  }
  return "?";
}

KernelFitCost parse_kernel_fit_cost(std::string_view name) {
  for (const KernelFitCost c :
       {KernelFitCost::i1, KernelFitCost::i2, KernelFitCost::i2t, KernelFitCost::i2th}) {
    if (name == kernel_fit_cost_name(c)) return c;
  }
  throw std::invalid_argument("unknown kernel-fit cost \"" + std::string(name) +
                              "\" (known: i1, i2, i2t, i2th)");
}

KernelFit fit_weights_for_fixed_times(const std::vector<double>& t_normalized, double max_weight) {
  const auto start = std::chrono::steady_clock::now();
  for (const double t : t_normalized) {
    if (!(t > 0.0) || !std::isfinite(t)) {
      throw std::invalid_argument("kernel fit: every fixed time t̃_i must be finite and > 0");
    }
  }
  const SmoothFitter fitter(SmoothKernelCost::i2t, max_weight);
  const Candidate c = fitter.evaluate(to_vector(t_normalized));
  KernelFit fit = make_fit(c, KernelFitCost::i2th, c.value);
  fit.local_searches = 1;
  fit.seconds = seconds_since(start);
  return fit;
}

std::vector<KernelFit> fit_kernel_sequence(const KernelFitSettings& settings,
                                           const KernelFitProgress& progress) {
  check_settings(settings);
  if (settings.cost == KernelFitCost::i2th) {
    KernelFit fit = fit_weights_for_fixed_times(settings.fixed_times, settings.max_weight);
    if (progress) progress(fit);
    return {fit};
  }
  const SmoothKernelCost smooth_cost =
      settings.cost == KernelFitCost::i2 ? SmoothKernelCost::i2 : SmoothKernelCost::i2t;
  const SmoothFitter smooth(smooth_cost, settings.max_weight);
  const I1Fitter i1(settings.max_weight);
  FitRandom random(settings.seed);

  std::vector<KernelFit> fits;
  Candidate previous_smooth;
  Candidate previous_i1;
  for (int m = 1; m <= settings.exponentials; ++m) {
    const auto start = std::chrono::steady_clock::now();
    int searches = 0;

    // Smooth cost (also the seed of I_1): seeded starts, then random restarts.
    std::vector<Eigen::VectorXd> starts;
    if (m == 1) {
      starts.push_back(Eigen::VectorXd::Constant(1, 1.0));
    } else {
      const std::vector<double> previous = to_std(previous_smooth.t);
      starts.push_back(to_vector(seeding_heuristic(previous)));
      for (std::size_t p = 0; p <= previous.size(); ++p) {
        starts.push_back(to_vector(insert_time(previous, p)));
      }
    }
    Candidate best_smooth;
    for (const Eigen::VectorXd& t : starts) {
      const Candidate c = smooth.local_search(t, searches);
      if (c.value < best_smooth.value) best_smooth = c;
    }
    for (int r = 0; r < settings.restarts; ++r) {
      const Candidate c =
          smooth.local_search(to_vector(random_start(to_std(best_smooth.t), r, random)), searches);
      if (c.value < best_smooth.value) best_smooth = c;
    }
    // Keep the sequence sorted by t̃ for the next m's seeds.
    {
      const KernelFit sorted = make_fit(best_smooth, settings.cost, best_smooth.value);
      best_smooth.a = to_vector(sorted.table.a);
      best_smooth.t = to_vector(sorted.table.t_normalized);
    }
    previous_smooth = best_smooth;

    if (settings.cost != KernelFitCost::i1) {
      KernelFit fit = make_fit(best_smooth, settings.cost, best_smooth.value);
      fit.local_searches = searches;
      fit.seconds = seconds_since(start);
      if (progress) progress(fit);
      fits.push_back(std::move(fit));
      continue;
    }

    // I_1: from the I_2t optimum, from the heuristic and insertions on the I_1 optimum for m − 1
    // (weights from the I_2t QP, inserted weight 0), and from random perturbations.
    Candidate best_i1 = i1.local_search(best_smooth.a, best_smooth.t, searches);
    if (m > 1) {
      const std::vector<double> previous = to_std(previous_i1.t);
      const Eigen::VectorXd heuristic = to_vector(seeding_heuristic(previous));
      const Candidate seeded = i1.local_search(smooth.evaluate(heuristic).a, heuristic, searches);
      if (seeded.value < best_i1.value) best_i1 = seeded;
      for (std::size_t p = 0; p <= previous.size(); ++p) {
        Eigen::VectorXd a(m);
        a << previous_i1.a.head(static_cast<Eigen::Index>(p)), 0.0,
            previous_i1.a.tail(static_cast<Eigen::Index>(previous.size() - p));
        const Candidate c = i1.local_search(a, to_vector(insert_time(previous, p)), searches);
        if (c.value < best_i1.value) best_i1 = c;
      }
    }
    for (int r = 0; r < settings.restarts; ++r) {
      const Eigen::VectorXd t = to_vector(random_start(to_std(best_i1.t), r, random));
      const Candidate c = i1.local_search(smooth.evaluate(t).a, t, searches);
      if (c.value < best_i1.value) best_i1 = c;
    }
    best_i1 = i1.polish(best_i1, searches);
    KernelFit fit = make_fit(best_i1, KernelFitCost::i1, 0.0);
    fit.cost_value = fit.bound_i1;
    fit.local_searches = searches;
    fit.seconds = seconds_since(start);
    previous_i1.a = to_vector(fit.table.a);
    previous_i1.t = to_vector(fit.table.t_normalized);
    previous_i1.value = fit.bound_i1;
    if (progress) progress(fit);
    fits.push_back(std::move(fit));
  }
  return fits;
}

KernelFit fit_kernel(const KernelFitSettings& settings, const KernelFitProgress& progress) {
  std::vector<KernelFit> fits = fit_kernel_sequence(settings, progress);
  return fits.back();
}

}  // namespace riley::history
