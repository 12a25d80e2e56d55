#include "sim/cases/particle_case.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <stdexcept>

#include "sim/cases/named_choice.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "history/kernel_fit/kernel_table_file.hpp"
#include "history/kernel_table.hpp"
#include "history/window_weights.hpp"
#include "particles/drag_time_scale.hpp"

namespace riley::sim {

using io::NumberRule;

particles::ForceModel read_forces(io::CaseFile& c) {
  particles::ForceModel f;
  f.gravity = c.vector3("forces.gravity", Vec3(0, 0, -9.81), NumberRule::any(), "m/s^2");
  f.buoyancy = c.flag("forces.buoyancy", true);
  f.drag = read_choice(c, "forces.drag", particles::DragLaw::stokes, particles::drag_law_names);
  f.undisturbed_flow = c.flag("forces.undisturbed_flow", true);
  f.added_mass = c.flag("forces.added_mass", true);
  f.shear_lift =
      read_choice(c, "forces.lift", particles::ShearLiftLaw::none, particles::shear_lift_law_names);
  f.spin_lift = read_choice(c, "forces.spin_lift", particles::SpinLiftLaw::none,
                            particles::spin_lift_law_names);
  f.torque =
      read_choice(c, "forces.torque", particles::TorqueLaw::none, particles::torque_law_names);
  f.faxen = c.flag("forces.faxen", false);
  f.sphericity = c.number("particles.sphericity", 1.0, NumberRule::between(0.01, 1.0));
  if (f.spin_lift != particles::SpinLiftLaw::none && f.torque == particles::TorqueLaw::none) {
    c.fail("forces.spin_lift",
           "the spin lift needs the particles' rotation: set forces.torque = \"rubinow_keller\"");
  }
  return f;
}

history::Settings read_history(io::CaseFile& c, double time_step) {
  history::Settings h;
  // In the order of history::Method.
  constexpr std::array<std::string_view, 4> kMethods{"none", "full", "window", "window_tail"};
  h.method = read_choice(c, "forces.history.method", history::Method::window_tail, kMethods);
  h.order = static_cast<int>(c.integer("forces.history.order", 2, 1, 3));
  h.quadrature_substeps =
      static_cast<int>(c.integer("forces.history.quadrature_substeps", 1, 1, 100000));
  const double quadrature_step = h.quadrature_substeps * time_step;
  h.window = c.number("forces.history.window", 10 * quadrature_step, NumberRule::positive(), "s");
  // Stencils next to the newest point (history/window_weights.hpp): the thesis's (App. B) give a
  // negative weight w_0 for φ < 1/4 with order ≥ 2, which can make the semi-implicit mass
  // m_p + m_f/2 + C_B w_0 negative; "auto" keeps the thesis's without substepping (where it is
  // Daitche's) and the positive-weight rule with substepping.
  constexpr std::array<std::string_view, 3> kStencils{"auto", "thesis", "positive_newest"};
  const std::string stencil = c.choice("forces.history.stencil", "auto", kStencils);
  h.stencil = stencil == "thesis" || (stencil == "auto" && h.quadrature_substeps == 1)
                  ? history::StencilRule::nearest
                  : history::StencilRule::newest_in_last_interval_only;
  if (h.method == history::Method::window || h.method == history::Method::window_tail) {
    const double steps = h.window / quadrature_step;
    if (steps < 1.0 - 1e-9) {
      c.fail("forces.history.window",
             fmt::format("the window ({} s) is shorter than one quadrature step ({} s = "
                         "quadrature_substeps × time.step)",
                         h.window, quadrature_step));
    }
  }
  const std::vector<std::string> tables = history::kernel_table_names();
  std::vector<std::string_view> table_names(tables.begin(), tables.end());
  const std::string given = c.text("forces.history.coefficients", table_names.front());
  if (given.starts_with("file:")) {
    // A table written by `riley kernel-fit --output` (docs/kernel-fit.md), relative to the case.
    const std::filesystem::path path = c.file_path("forces.history.coefficients", "file:");
    try {
      h.kernel = history::load_kernel_table_file(path.string());
    } catch (const core::InputError& e) {
      c.fail("forces.history.coefficients", e.what());
    }
    const auto size = static_cast<long long>(h.kernel.size());
    if (c.integer("forces.history.exponentials", size, 1, 100) != size) {
      c.fail("forces.history.exponentials",
             fmt::format("{} has {} exponentials", path.string(), size));
    }
    return h;
  }
  const std::string coefficients =
      c.choice("forces.history.coefficients", table_names.front(), table_names);
  const int exponentials = static_cast<int>(c.integer("forces.history.exponentials", 10, 1, 100));
  if (h.method == history::Method::window_tail) {
    try {
      h.kernel = history::kernel_table(coefficients, exponentials);
    } catch (const std::invalid_argument& e) {
      c.fail("forces.history.exponentials", e.what());
    }
  }
  return h;
}

std::vector<Vec3> lattice_points(io::CaseFile& c, const std::string& key) {
  const Vec3 lo = c.vector3(key + ".min", NumberRule::any(), "m");
  const Vec3 hi = c.vector3(key + ".max", NumberRule::any(), "m");
  const std::vector<long long> counts = c.integer_list(key + ".counts", 1, 10'000'000);
  if (counts.size() != 3) c.fail(key + ".counts", "expected 3 counts [nx, ny, nz]");
  if ((hi.array() < lo.array()).any()) c.fail(key + ".max", "each component must be >= min");
  const long long total = counts[0] * counts[1] * counts[2];
  if (total > 100'000'000) c.fail(key + ".counts", fmt::format("{} particles is too many", total));
  std::vector<Vec3> points;
  points.reserve(static_cast<std::size_t>(total));
  // Points at the centres of nx × ny × nz equal cells spanning [min, max].
  for (long long k = 0; k < counts[2]; ++k) {
    for (long long j = 0; j < counts[1]; ++j) {
      for (long long i = 0; i < counts[0]; ++i) {
        const Vec3 fraction((static_cast<double>(i) + 0.5) / static_cast<double>(counts[0]),
                            (static_cast<double>(j) + 0.5) / static_cast<double>(counts[1]),
                            (static_cast<double>(k) + 0.5) / static_cast<double>(counts[2]));
        points.push_back(lo + (hi - lo).cwiseProduct(fraction));
      }
    }
  }
  return points;
}

namespace {

// The semi-implicit mass m_p + m_f/2 + C_B w_0 of thesis Eq. (3.56) must stay positive: with
// substepping and the thesis's stencils w_0 < 0 for small φ (history/window_weights.hpp).
void check_semi_implicit_mass(io::CaseFile& c, const particles::MreModel& model,
                              const particles::Release& release, double time_step,
                              const std::string& key) {
  const history::Settings& h = model.history;
  if (h.method == history::Method::none) return;
  const double volume = 4.0 / 3.0 * std::numbers::pi * std::pow(release.radius, 3);
  const double mass =
      (release.density + (model.forces.added_mass ? 0.5 : 0.0) * model.fluid.density) * volume;
  const double cb = particles::history_coefficient(release.radius, model.fluid);
  const double step = h.quadrature_substeps * time_step;
  const int intervals = std::max(h.order, 2 * h.order);
  double lowest = mass;
  for (int k = 1; k <= h.quadrature_substeps; ++k) {
    const double phi = static_cast<double>(k) / h.quadrature_substeps;
    const double w0 =
        history::window_weights(h.order, intervals, phi, h.stencil)[0] * std::sqrt(step);
    lowest = std::min(lowest, mass + cb * w0);
  }
  if (lowest < 0.1 * mass) {
    c.fail(
        "forces.history.stencil",
        fmt::format("with quadrature_substeps = {} the newest quadrature weight is negative and "
                    "the semi-implicit mass m_p + m_f/2 + C_B w_0 drops to {:.3g} of m_p + m_f/2 "
                    "for the particles of {} (thesis Eq. 3.56): unstable. Use stencil = "
                    "\"positive_newest\" (or \"auto\"), or fewer substeps",
                    h.quadrature_substeps, lowest / mass, key));
  }
}

std::vector<particles::Release> read_releases(io::CaseFile& c, const particles::MreModel& model,
                                              const flows::FlowField& flow, double start,
                                              double end, double time_step) {
  const double default_radius = c.number("particles.radius", NumberRule::positive(), "m");
  const double default_density = c.number("particles.density", NumberRule::positive(), "kg/m^3");
  const std::size_t count = c.table_count("particles.release");
  if (count == 0) {
    c.fail("particles.release",
           "no particles: add at least one [[particles.release]] with "
           "`positions = [[x, y, z], ...]` or a `lattice`");
  }
  const flows::Periodicity periodic = flow.periodicity();
  std::vector<particles::Release> releases;
  for (std::size_t r = 0; r < count; ++r) {
    const std::string key = fmt::format("particles.release[{}]", r);
    particles::Release release;
    const bool has_positions = c.has(key + ".positions");
    const bool has_lattice = c.has(key + ".lattice");
    if (has_positions == has_lattice) {
      c.fail(key, "give either `positions = [[x, y, z], ...]` or a `lattice` (not both)");
    }
    release.positions = has_positions ? c.vector3_list(key + ".positions", NumberRule::any(), "m")
                                      : lattice_points(c, key + ".lattice");
    if (release.positions.empty()) c.fail(key + ".positions", "no positions");
    release.radius = c.number(key + ".radius", default_radius, NumberRule::positive(), "m");
    release.density = c.number(key + ".density", default_density, NumberRule::positive(), "kg/m^3");
    release.time = c.number(key + ".time", start, NumberRule::any(), "s");
    if (release.time < start || release.time >= end) {
      c.fail(key + ".time", fmt::format("the release time must be in [time.start, time.end) = "
                                        "[{}, {})",
                                        start, end));
    }
    const std::string velocity_key = key + ".velocity";
    if (c.kind(velocity_key) == io::ValueKind::array) {
      release.velocity_of_fluid = false;
      release.velocity = c.vector3(velocity_key, NumberRule::any(), "m/s");
    } else {
      constexpr std::array<std::string_view, 1> kFluid{"fluid"};
      c.choice(velocity_key, "fluid", kFluid);
    }
    if (model.forces.torque != particles::TorqueLaw::none) {
      const std::string spin_key = key + ".angular_velocity";
      if (c.kind(spin_key) == io::ValueKind::array) {
        release.spin_of_fluid = false;
        release.angular_velocity = c.vector3(spin_key, NumberRule::any(), "rad/s");
      } else {
        constexpr std::array<std::string_view, 1> kFluid{"fluid"};
        c.choice(spin_key, "fluid", kFluid);
      }
    }
    // Positions must lie in the periodic box of a periodic flow.
    for (std::size_t i = 0; i < release.positions.size(); ++i) {
      for (int d = 0; d < 3; ++d) {
        const double p = periodic.period[d];
        const double x = release.positions[i][d];
        if (p > 0 && (x < periodic.origin[d] || x > periodic.origin[d] + p)) {
          c.fail(has_positions ? key + ".positions" : key + ".lattice",
                 fmt::format("particle {} at {} = {} m is outside the periodic domain "
                             "[{}, {}] of the flow",
                             i, "xyz"[d], x, periodic.origin[d], periodic.origin[d] + p));
        }
      }
    }
    // The explicit drag of the Adams–Bashforth scheme is stable only for Δt < τ_D, the drag's
    // time scale at the largest slip expected: at release (|v₀| + U bounds |v₀ − u|) and when
    // settling (particles/drag_time_scale.hpp; τ_D = τ_p for Stokes drag).
    const particles::ReleaseDragLimit limit =
        particles::release_drag_limit(model, release, flow.scales().velocity);
    const double tau_d = limit.time_scale, slip = limit.slip;
    if (time_step > tau_d) {
      c.fail("time.step",
             fmt::format("{} s exceeds the drag's response time {:.4g} s of the particles of {} "
                         "(radius {} m, density {} kg/m^3, slip up to {:.3g} m/s; τ_p = {:.4g} s "
                         "for Stokes drag): the explicit drag of the Adams-Bashforth scheme is "
                         "unstable. Use time.step < {:.3g} s",
                         time_step, tau_d, key, release.radius, release.density, slip,
                         particles::response_time(release.radius, release.density, model.fluid),
                         0.2 * tau_d));
    }
    if (time_step > 0.2 * tau_d) {
      core::warn(
          "time.step = {} s is more than 0.2 τ_D = {:.3g} s for {}: expect a visible "
          "time-discretization error (and instability with nonlinear drag)",
          time_step, 0.2 * tau_d, key);
    }
    check_semi_implicit_mass(c, model, release, time_step, key);
    releases.push_back(std::move(release));
  }
  return releases;
}

ParticleOutputSettings read_output(io::CaseFile& c, const ParticleCase& pc) {
  ParticleOutputSettings o;
  o.trajectories_every = c.integer("output.trajectories", 10, 0, 1'000'000'000);
  o.vtp_every = c.integer("output.vtp", 100, 0, 1'000'000'000);
  o.statistics_every = c.integer("output.statistics", 10, 0, 1'000'000'000);
  if (c.has("output.times")) {
    for (double t : c.number_list("output.times", NumberRule::any(), "s")) {
      if (t < pc.start_time || t > pc.end_time + 0.5 * pc.time_step) {
        c.fail("output.times", fmt::format("{} s is outside [time.start, time.end]", t));
      }
      o.steps.push_back(std::lround((t - pc.start_time) / pc.time_step));
    }
    std::sort(o.steps.begin(), o.steps.end());
  }
  return o;
}

}  // namespace

ParticleCase read_particle_case(io::CaseFile& c) {
  ParticleCase pc;
  pc.start_time = c.number("time.start", 0.0, NumberRule::any(), "s");
  pc.end_time = c.number("time.end", NumberRule::any(), "s");
  pc.time_step = c.number("time.step", NumberRule::positive(), "s");
  if (pc.end_time <= pc.start_time) c.fail("time.end", "must be later than time.start");
  const double steps = (pc.end_time - pc.start_time) / pc.time_step;
  if (steps > 1e10) c.fail("time.step", fmt::format("{:.3g} steps is too many", steps));
  pc.step_count = static_cast<long>(std::ceil(steps - 1e-9));

  pc.model.fluid.density = c.number("fluid.density", NumberRule::positive(), "kg/m^3");
  pc.model.fluid.kinematic_viscosity = c.number("fluid.viscosity", NumberRule::positive(), "m^2/s");
  pc.model.forces = read_forces(c);
  pc.model.history = read_history(c, pc.time_step);
  pc.flow = read_flow(c, pc.model.fluid);
  pc.releases = read_releases(c, pc.model, *pc.flow, pc.start_time, pc.end_time, pc.time_step);
  pc.output = read_output(c, pc);
  return pc;
}

}  // namespace riley::sim
