#include "sim/cases/particle_case.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/sphere.hpp"
#include "history/kernel_fit/kernel_table_file.hpp"
#include "history/kernel_table.hpp"
#include "history/window_weights.hpp"
#include "io/csv_table.hpp"
#include "io/run_keys.hpp"
#include "particles/drag_time_scale.hpp"
#include "sim/cases/time_case.hpp"

namespace riley::sim {

using core::NumberRule;

namespace {

// ---- [forces] ---------------------------------------------------------------------------------
const particles::ForceModel kForces{};
const core::VectorKey gravity_key{"forces.gravity", kForces.gravity, NumberRule::any(), "m/s^2",
                                  "g, the gravitational acceleration vector"};
const core::FlagKey buoyancy_key{"forces.buoyancy", kForces.buoyancy,
                                 "F_W = (m_p − m_f) g; false: m_p g"};
const core::ChoiceKey drag_key{
    "forces.drag", core::names_of(particles::DragLaws::names), std::string(kForces.drag.name()),
    "drag law, F_D = 6πμa f(Re_d) w with Re_d = 2a|w|/ν (particles/forces/drag/: one file per "
    "law, its doc and fitted range in `riley check`); the dense laws from ergun_wen_yu on "
    "read the fluid fraction α_f at the particle (particles/forces/dense_drag/; α_f = 1 "
    "without coupling.mode = \"two_way\")"};
const core::FlagKey undisturbed_key{"forces.undisturbed_flow", kForces.undisturbed_flow,
                                    "F_U = m_f Du/Dt"};
const core::FlagKey added_mass_key{"forces.added_mass", kForces.added_mass,
                                   "F_A = ½ m_f (Du/Dt − dv/dt) (Auton form), implicit in dv/dt"};
const core::ChoiceKey lift_key{"forces.lift", core::names_of(particles::ShearLiftLaws::names),
                               std::string(kForces.shear_lift.name()),
                               "shear lift (uses the fluid vorticity ∇×u)"};
const core::ChoiceKey spin_lift_key{
    "forces.spin_lift", core::names_of(particles::SpinLiftLaws::names),
    std::string(kForces.spin_lift.name()), "spin (Magnus) lift (needs forces.torque)"};
const core::ChoiceKey torque_key{
    "forces.torque", core::names_of(particles::TorqueLaws::names),
    std::string(kForces.torque.name()),
    "hydrodynamic torque; \"rubinow_keller\": I_p dΩ/dt = 8πμa³(½∇×u − Ω) (tracks rotation)"};
const core::FlagKey faxen_key{
    "forces.faxen", kForces.faxen,
    "Faxén corrections: a²Δu/6 in drag and history, a²Δu/10 in added mass"};
const core::NumberKey sphericity_key{
    "particles.sphericity", kForces.sphericity, NumberRule::between(0.01, 1.0), "",
    "sphericity ψ, for the drag laws that take the shape (ganser, chien)"};

// ---- [forces.history] -------------------------------------------------------------------------
const history::Settings kHistory{};
const core::ChoiceKey method_key{
    "forces.history.method", core::names_of(history::methods.names),
    std::string(history::methods.name(kHistory.method)),
    "\"none\"; \"full\" (all history kept: memory and cost grow with time); \"window\" (the "
    "last `window` seconds, tail neglected); \"window_tail\" (window + sum of exponentials for "
    "the tail, bounded memory: thesis §3.3)"};
const core::ChoiceKey kernel_key{
    "forces.history.kernel", core::names_of(history::HistoryKernels::names),
    std::string(kHistory.kernel_kind.name()),
    "the history kernel (history/history_kernels.hpp): \"basset\", K_B = s^(−1/2)"};
const core::IntegerKey order_key{
    "forces.history.order",
    kHistory.order,
    1,
    3,
    "",
    "order of the Lagrange interpolation in the Daitche quadrature; error O(h^(order+1))"};
const core::IntegerKey substeps_key{"forces.history.quadrature_substeps",
                                    kHistory.quadrature_substeps,
                                    1,
                                    100000,
                                    "",
                                    "N_q: the quadrature step is h = N_q Δt (thesis §3.3.1)"};
const core::NumberKey window_key{
    "forces.history.window", core::computed_default("10 quadrature steps"), NumberRule::positive(),
    "s", "window length t_w (≥ one quadrature step)"};
const core::ChoiceKey stencil_key{
    "forces.history.stencil",
    {"auto", "thesis", "positive_newest"},
    "auto",
    "points next to the newest one: \"thesis\" (App. B; with substeps and order ≥ 2 the "
    "newest weight turns negative for φ < 1/4), \"positive_newest\", \"auto\" (thesis "
    "without substepping); a choice that drops m_p + m_f/2 + C_B w_0 below 10 % is refused"};
const core::TextKey coefficients_key{
    "forces.history.coefficients", "I1",
    "tail coefficients: \"I1\" (thesis Table F.1, m ≤ 10), \"I2t\" (Table F.2), "
    "\"van_hinsberg_2011\" (m = 10), \"riley_I1\" / \"riley_I2t\" (riley kernel-fit, "
    "m = 1…20), or \"file:PATH.toml\" (a table of `riley kernel-fit --output`)"};
const core::IntegerKey exponentials_key{"forces.history.exponentials",
                                        core::computed_default("10 (a file: its m)"),
                                        1,
                                        100,
                                        "",
                                        "m, the number of exponentials of the tail"};

// ---- [particles], [[particles.release]] --------------------------------------------------------
const core::NumberKey particle_density_key{"particles.density", core::required,
                                           NumberRule::positive(), "kg/m^3",
                                           "particle density ρ_p, default of every release"};
const core::NumberKey particle_radius_key{"particles.radius", core::required,
                                          NumberRule::positive(), "m",
                                          "particle radius a, default of every release"};
const core::VectorListKey positions_key{
    "particles.release[].positions", NumberRule::any(), "m",
    "[[x, y, z], ...]; give one of positions, a lattice or a file", "–"};
const core::FileKey positions_file_key = [] {
  core::FileKey key{
      "particles.release[].file",
      "a CSV file with a header line and columns x, y, z (m; other columns ignored), relative "
      "to the case file: one particle per row; with a column t (trajectories.csv of a run) the "
      "rows of the largest t, i.e. the last state of that run"};
  key.default_text = "–";  // one of positions, lattice and file
  return key;
}();
const core::VectorKey lattice_min_key{"particles.release[].lattice.min", core::required,
                                      NumberRule::any(), "m", "a corner of the lattice's box"};
const core::VectorKey lattice_max_key{"particles.release[].lattice.max", core::required,
                                      NumberRule::any(), "m", "the opposite corner (≥ min)"};
const core::IntegerListKey lattice_counts_key{
    "particles.release[].lattice.counts", 1, 10'000'000,
    "[nx, ny, nz]: one particle at the centre of each of the nx·ny·nz equal cells of the box "
    "(at most 1e8 particles)"};
const core::OtherKey release_velocity_key{
    "particles.release[].velocity",
    core::KeyType::vector_or_table,
    "m/s",
    "\"fluid\"",
    "\"fluid\" or [x, y, z]",
    "initial velocity: the fluid's at the position, or the vector"};
const core::OtherKey release_spin_key{
    "particles.release[].angular_velocity",
    core::KeyType::vector_or_table,
    "rad/s",
    "\"fluid\"",
    "\"fluid\" or [x, y, z]",
    "initial rotation (only with forces.torque): ½∇×u or the vector"};
const core::NumberKey release_radius_key{"particles.release[].radius",
                                         core::computed_default("particles.radius"),
                                         NumberRule::positive(), "m", "radius of this release"};
const core::NumberKey release_density_key{
    "particles.release[].density", core::computed_default("particles.density"),
    NumberRule::positive(), "kg/m^3", "density of this release"};
const core::NumberKey release_time_key{
    "particles.release[].time", core::computed_default("time.start"), NumberRule::any(), "s",
    "release time (rounded to a time step), in [time.start, time.end)"};

// ---- [output] of the particle runs -------------------------------------------------------------
const sim::ParticleOutputSettings kOutput{};
const core::IntegerKey trajectories_key{
    "output.trajectories",
    kOutput.trajectories_every,
    0,
    1'000'000'000,
    "steps",
    "a row per particle in trajectories.csv every N steps (0: only at `times` and the end)"};
const core::IntegerKey vtp_key{
    "output.vtp",
    kOutput.vtp_every,
    0,
    1'000'000'000,
    "steps",
    "a particles/particles_<step>.vtp file (indexed by particles.pvd) every N steps"};
const core::IntegerKey statistics_key{"output.statistics",
                                      kOutput.statistics_every,
                                      0,
                                      1'000'000'000,
                                      "steps",
                                      "a row of statistics.csv every N steps"};
const core::NumberListKey times_key{"output.times", NumberRule::any(), "s",
                                    "extra output times (nearest step) for all outputs", "[]"};

}  // namespace

const core::KeyGroup& forces_key_group() {
  static const core::KeyGroup group{
      "forces",
      "[forces]: the Maxey–Riley equation (thesis Eq. 2.1) with the extensions of §4.2; slip "
      "w = u − v",
      {gravity_key.spec(), buoyancy_key.spec(), drag_key.spec(), undisturbed_key.spec(),
       added_mass_key.spec(), lift_key.spec(), spin_lift_key.spec(), torque_key.spec(),
       faxen_key.spec(), sphericity_key.spec()}};
  return group;
}

const core::KeyGroup& history_key_group() {
  static const core::KeyGroup group{
      "history",
      "[forces.history]: the Boussinesq–Basset force F_H = C_B d/dt ∫ K(t − τ)(u − v) dτ, "
      "C_B = 6a²√(πρ_f μ) (thesis Ch. 3)",
      {method_key.spec(), kernel_key.spec(), order_key.spec(), window_key.spec(),
       exponentials_key.spec(), coefficients_key.spec(), substeps_key.spec(), stencil_key.spec()}};
  return group;
}

const core::KeyGroup& particle_key_group() {
  static const core::KeyGroup group{
      "particles",
      "[particles] and [[particles.release]] (one or more): groups of particles that start "
      "together",
      {particle_density_key.spec(), particle_radius_key.spec(), positions_key.spec(),
       positions_file_key.spec(), lattice_min_key.spec(), lattice_max_key.spec(), lattice_counts_key.spec(),
       release_velocity_key.spec(), release_spin_key.spec(), release_radius_key.spec(),
       release_density_key.spec(), release_time_key.spec()}};
  return group;
}

const core::KeyGroup& particle_output_key_group() {
  static const core::KeyGroup group{
      "particle_output",
      "[output] of the runs in an analytic flow (trajectories.csv, statistics.csv, "
      "particles.pvd)",
      {trajectories_key.spec(), vtp_key.spec(), statistics_key.spec(), times_key.spec()}};
  return group;
}

std::vector<core::KeySpec> lattice_key_specs() {
  return {positions_key.spec(), positions_file_key.spec(), lattice_min_key.spec(),
          lattice_max_key.spec(), lattice_counts_key.spec()};
}

particles::ForceModel read_forces(io::CaseFile& c) {
  particles::ForceModel f;
  f.gravity = c.get(gravity_key);
  f.buoyancy = c.get(buoyancy_key);
  f.drag = c.get_model<particles::DragLaws>(drag_key, "drag law");
  f.undisturbed_flow = c.get(undisturbed_key);
  f.added_mass = c.get(added_mass_key);
  f.shear_lift = c.get_model<particles::ShearLiftLaws>(lift_key, "shear lift law");
  f.spin_lift = c.get_model<particles::SpinLiftLaws>(spin_lift_key, "spin lift law");
  f.torque = c.get_model<particles::TorqueLaws>(torque_key, "torque law");
  f.faxen = c.get(faxen_key);
  f.sphericity = c.get(sphericity_key);
  if (!f.spin_lift.is<particles::NoLift>() && !particles::tracks_rotation(f)) {
    c.fail(spin_lift_key.key,
           "the spin lift needs the particles' rotation: set forces.torque = \"rubinow_keller\"");
  }
  return f;
}

history::Settings read_history(io::CaseFile& c, double time_step) {
  history::Settings h;
  h.method = c.get(method_key, history::methods);
  h.kernel_kind = c.get_model<history::HistoryKernels>(kernel_key, "history kernel");
  h.order = static_cast<int>(c.get(order_key));
  h.quadrature_substeps = static_cast<int>(c.get(substeps_key));
  const double quadrature_step = h.quadrature_substeps * time_step;
  h.window = c.get(window_key, 10 * quadrature_step);
  // Stencils next to the newest point (history/window_weights.hpp): the thesis's (App. B) give a
  // negative weight w_0 for φ < 1/4 with order ≥ 2, which can make the semi-implicit mass
  // m_p + m_f/2 + C_B w_0 negative; "auto" keeps the thesis's without substepping (where it is
  // Daitche's) and the positive-weight rule with substepping.
  const std::string stencil = c.get(stencil_key);
  h.stencil = stencil == "thesis" || (stencil == "auto" && h.quadrature_substeps == 1)
                  ? history::StencilRule::nearest
                  : history::StencilRule::newest_in_last_interval_only;
  if (h.method == history::Method::window || h.method == history::Method::window_tail) {
    const double steps = h.window / quadrature_step;
    if (steps < 1.0 - 1e-9) {
      c.fail(window_key.key,
             fmt::format("the window ({} s) is shorter than one quadrature step ({} s = "
                         "quadrature_substeps × time.step)",
                         h.window, quadrature_step));
    }
  }
  const std::vector<std::string> tables = history::kernel_table_names();
  std::vector<std::string_view> table_names(tables.begin(), tables.end());
  const std::string given = c.get(coefficients_key);
  if (given.starts_with("file:")) {
    // A table written by `riley kernel-fit --output` (docs/kernel-fit.md), relative to the case.
    const std::filesystem::path path = c.file_path(coefficients_key.key, "file:");
    try {
      h.kernel = history::load_kernel_table_file(path.string());
    } catch (const core::InputError& e) {
      c.fail(coefficients_key.key, e.what());
    }
    const auto size = static_cast<long long>(h.kernel.size());
    if (c.get(exponentials_key, size) != size) {
      c.fail(exponentials_key.key, fmt::format("{} has {} exponentials", path.string(), size));
    }
    return h;
  }
  const std::string coefficients = c.choice(coefficients_key.key, table_names.front(), table_names);
  const int exponentials = static_cast<int>(c.get(exponentials_key, 10));
  if (h.method == history::Method::window_tail) {
    try {
      h.kernel = history::kernel_table(coefficients, exponentials);
    } catch (const std::invalid_argument& e) {
      c.fail(exponentials_key.key, e.what());
    }
  }
  return h;
}

void read_fluid_or_vector(io::CaseFile& c, const core::OtherKey& key, bool& of_fluid, Vec3& value) {
  if (c.kind(key.key) == io::ValueKind::array) {
    of_fluid = false;
    value = c.vector3(key.key, NumberRule::any(), key.unit);
  } else {
    constexpr std::array<std::string_view, 1> kFluid{"fluid"};
    c.choice(key.key, "fluid", kFluid);
  }
}

namespace {

// The positions of a release's `file` (positions_file_key): columns x, y, z; with a column t the
// rows of its largest value only.
std::vector<Vec3> file_positions(io::CaseFile& c, std::size_t r) {
  const core::FileKey key = positions_file_key.at(r);
  const std::filesystem::path path = c.get(key);
  constexpr std::size_t kMostRows = 100'000'000;  // the lattice's bound
  try {
    const std::vector<std::string> xyz{"x", "y", "z"};
    const std::vector<std::string> header = io::read_csv_header(path);
    const bool timed = std::find(header.begin(), header.end(), "t") != header.end();
    std::vector<std::string> wanted = xyz;
    if (timed) wanted.emplace_back("t");
    // A trajectories file holds one row per particle and output step (at most kMostRows rows
    // in all): read whole, then the rows of the last time are kept.
    const io::CsvTable table(path, wanted, kMostRows);
    std::vector<Vec3> positions;
    const double last =
        timed && table.rows() > 0
            ? *std::max_element(table.column(3).begin(), table.column(3).end())
            : 0.0;
    for (std::size_t i = 0; i < table.rows(); ++i) {
      if (timed && table.column(3)[i] != last) continue;
      positions.emplace_back(table.column(0)[i], table.column(1)[i], table.column(2)[i]);
    }
    if (positions.size() > kMostRows) {
      c.fail(key.key, fmt::format("{}: {} particles is too many", path.string(), positions.size()));
    }
    return positions;
  } catch (const core::InputError& e) {
    c.fail(key.key, e.what());
  }
}

}  // namespace

std::vector<Vec3> release_positions(io::CaseFile& c, std::size_t r) {
  const bool has_positions = c.has(positions_key.at(r).key);
  const bool has_lattice = c.has(fmt::format("particles.release[{}].lattice", r));
  const bool has_file = c.has(positions_file_key.at(r).key);
  if (int(has_positions) + int(has_lattice) + int(has_file) != 1) {
    c.fail(fmt::format("particles.release[{}]", r),
           "give one of `positions = [[x, y, z], ...]`, a `lattice` or a `file` (exactly one)");
  }
  std::vector<Vec3> positions = has_positions ? c.get(positions_key.at(r))
                                : has_lattice ? lattice_points(c, r)
                                              : file_positions(c, r);
  if (positions.empty()) c.fail(release_positions_key(c, r), "no positions");
  return positions;
}

std::string release_positions_key(const io::CaseFile& c, std::size_t r) {
  const std::string positions = positions_key.at(r).key;
  if (c.has(positions)) return positions;
  const std::string file = positions_file_key.at(r).key;
  return c.has(file) ? file : fmt::format("particles.release[{}].lattice", r);
}

std::vector<Vec3> lattice_points(io::CaseFile& c, std::size_t release) {
  const Vec3 lo = c.get(lattice_min_key.at(release));
  const Vec3 hi = c.get(lattice_max_key.at(release));
  const core::IntegerListKey counts_key = lattice_counts_key.at(release);
  const std::vector<long long> counts = c.get(counts_key);
  if (counts.size() != 3) c.fail(counts_key.key, "expected 3 counts [nx, ny, nz]");
  if ((hi.array() < lo.array()).any()) {
    c.fail(lattice_max_key.at(release).key, "each component must be >= min");
  }
  const long long total = counts[0] * counts[1] * counts[2];
  if (total > 100'000'000) c.fail(counts_key.key, fmt::format("{} particles is too many", total));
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
  const double volume = core::sphere_volume(release.radius);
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
  const double default_radius = c.get(particle_radius_key);
  const double default_density = c.get(particle_density_key);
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
    const bool has_positions = c.has(positions_key.at(r).key);
    release.positions = release_positions(c, r);
    release.radius = c.get(release_radius_key.at(r), default_radius);
    release.density = c.get(release_density_key.at(r), default_density);
    release.time = c.get(release_time_key.at(r), start);
    if (release.time < start || release.time >= end) {
      c.fail(
          release_time_key.at(r).key,
          fmt::format("the release time must be in [time.start, time.end) = [{}, {})", start, end));
    }
    read_fluid_or_vector(c, release_velocity_key.at(r), release.velocity_of_fluid,
                         release.velocity);
    if (particles::tracks_rotation(model.forces)) {
      read_fluid_or_vector(c, release_spin_key.at(r), release.spin_of_fluid,
                           release.angular_velocity);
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
  o.trajectories_every = c.get(trajectories_key);
  o.vtp_every = c.get(vtp_key);
  o.statistics_every = c.get(statistics_key);
  if (c.has(times_key.key)) {
    for (double t : c.get(times_key)) {
      if (t < pc.start_time || t > pc.end_time + 0.5 * pc.time_step) {
        c.fail(times_key.key, fmt::format("{} s is outside [time.start, time.end]", t));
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
  const TimeAxis time = read_time_axis(c);
  pc.start_time = time.start;
  pc.end_time = time.end;
  pc.time_step = time.step;
  pc.step_count = time.step_count;

  pc.model.fluid.density = c.get(io::fluid_density_key());
  pc.model.fluid.kinematic_viscosity = c.get(io::fluid_viscosity_key());
  pc.model.forces = read_forces(c);
  pc.model.history = read_history(c, pc.time_step);
  pc.flow = read_flow(c, pc.model.fluid);
  pc.releases = read_releases(c, pc.model, *pc.flow, pc.start_time, pc.end_time, pc.time_step);
  pc.output = read_output(c, pc);
  return pc;
}

}  // namespace riley::sim
