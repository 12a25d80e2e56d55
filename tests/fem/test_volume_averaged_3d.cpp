// The volume-averaged (fluid-fraction) form of the fluid solver in 3D, thesis §4.8,
// Eqs. (4.131)–(4.132), and the nodal momentum source of two-way coupling
// (FluidSolver::set_momentum_source, f = g + s/(α_f ρ_f)).
//
// Momentum source, a fluid at rest (derived in the comment of that test): a uniform source s
// in a closed box with no-slip walls and a constant α_f is balanced by the pressure alone,
// u = 0 and ∇p = s/α_f exactly in the discrete equations (ASGS and OSS, steady and Bossak),
// and the forces on the walls add up to ∫ s/α_f dΩ (the reactions, walls on fluid, to −∫ s dΩ
// for α_f ≡ 1).
//
// Manufactured solution (volume_averaged_flow_3d.hpp: α_f ∈ [0.6, 1] a travelling wave,
// u = w/α_f not solenoidal) on the unit cube of tetrahedra, velocity Dirichlet data on the
// whole boundary, pressure up to a constant:
//  - the manufactured body force and mass balance are checked against finite differences;
//  - ASGS and OSS, steady (the wave frozen at t = 0: the steady equations with the source
//    ∂α_f/∂t ≠ 0 of (4.132)) and transient (ω = 2/s, Bossak to t = 0.1), on 3 jittered meshes
//    of 4³, 8³, 16³ cubes (6 tetrahedra each): observed velocity L² order between the two finer
//    ones ≥ 1.8; the pressure orders are reported (and must not fall below 1);
//  - f split into g = f/2 (an expression) and a nodal source s = (f/2) α_f ρ_f (ρ_f = 1.5),
//    the path two-way coupling takes: ASGS steady, whose errors must agree with those of the
//    plain run (the discrete problem is the same up to the rounding of the nodal f), and OSS
//    transient, the source updated before every step, with the same order requirement.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "fem/error_norms.hpp"
#include "fem/fluid_solver.hpp"
#include "fluid_test_support.hpp"
#include "mesh/box_mesh.hpp"
#include "mesh/mesh_builder.hpp"
#include "volume_averaged_flow_3d.hpp"

namespace fem = riley::fem;
using fem::testing::VolumeAveragedFlow3D;
using riley::Vec3;
using riley::mesh::Index;

namespace {

fem::Expression scaled_expression(double k, const std::string& text) {
  return fem::Expression::parse(fmt::format("{:.17g}*({})", k, text));
}

// The unit cube in n³ cubes of 6 tetrahedra, interior nodes jittered by 0.15 cell.
riley::mesh::BoxSpec cube_spec(int cells, std::uint64_t seed) {
  riley::mesh::BoxSpec spec;
  spec.cells = {cells, cells, cells};
  spec.split = riley::mesh::BoxSplit::kuhn_six;
  spec.jitter = 0.15;
  spec.seed = seed;
  return spec;
}

riley::mesh::Mesh cube(int cells) {
  return riley::mesh::make_box_mesh(cube_spec(cells, 7));
}

// The same cube with its six faces in one boundary "walls": every boundary node once.
riley::mesh::Mesh walled_cube(int cells) {
  riley::mesh::MeshInput input = riley::mesh::box_mesh_input(cube_spec(cells, 11));
  riley::mesh::RawGroup walls{"walls", 1, {}, {}};
  for (const auto& group : input.boundaries) {
    walls.faces.insert(walls.faces.end(), group.faces.begin(), group.faces.end());
  }
  input.boundaries = {walls};
  return riley::mesh::build_mesh(std::move(input));
}

double mesh_volume(const riley::mesh::Mesh& mesh) {
  double volume = 0.0;
  for (Index e = 0; e < mesh.element_count(); ++e) volume += mesh.element_volumes[e];
  return volume;
}

// Picard iterations stop at ‖R_i‖ ≤ 1e-5 ‖R_0‖ or ‖δu‖ ≤ 1e-5 ‖u‖, Anderson-accelerated
// (anderson.hpp; the staggered OSS projection converges slowly), GMRES to the default 1e-6.
// The residual of the manufactured problems cannot reach 1e-5: the discrete data are not
// exactly compatible, ∫ ∂α_f/∂t_h dΩ + ∮ α_h u_D·n dΓ ≈ −8e-4 on 16³ (an O(h²) mismatch in the
// direction of the constant-pressure null space, which no velocity removes; it matches the
// residual floor ‖R‖ ≈ 1.2e-5 ≈ 8e-4/√N). The steps end on the increment, and the errors with
// 1e-8 (GMRES 1e-10) agree with these to ≤ 0.2 %, far below what would move an order.
fem::FluidSettings method(fem::Stabilization stabilization) {
  fem::FluidSettings settings;
  settings.volume_averaged = true;
  settings.stabilization = stabilization;
  settings.picard_tolerance = 1e-5;
  settings.max_picard_iterations = 60;
  settings.anderson_depth = 5;
  return settings;
}

const char* name_of(fem::Stabilization stabilization) {
  return stabilization == fem::Stabilization::asgs ? "ASGS" : "OSS";
}

// ---- the momentum source in a fluid at rest ------------------------------------------------

struct RestCase {
  fem::Stabilization stabilization;
  double fraction;  // constant α_f
  bool transient;   // two Bossak steps from rest, else steady
};

// Derivation. Let s be uniform, α_f constant, ∂α_f/∂t = 0, u = 0 on the walls, and take
// U* = (u = 0, p = p₀ + (s/(α_f ρ))·x) (p kinematic). The nodal body force is f^a = s/(α_f ρ),
// so f_h = s/(α_f ρ) = ∇p everywhere. At U*, with a = 0 and the Bossak history g = 0 (rest):
//   momentum rows (interior nodes, v = N^a e_i, v = 0 on Γ): (f − ∇p, v) = 0 after integrating
//     −(p, ∇·v) by parts; the τ₁ term has r_u − ρ_u = ∇p − f = 0 (ASGS) or ∇p − Π(∇p) = 0 (OSS:
//     Π reproduces constants); the τ₂ term has α_f ∇·u + u·∇α_f = 0 and ρ_p = 0;
//   continuity rows (every node): α_f ∇·u + u·∇α_f = 0 = −∂α_f/∂t, and the τ₁ term as above.
// U* is thus the discrete solution (unique up to the pressure constant), in steady mode and in
// every Bossak step from rest: u = 0 to solver tolerance, p − (s/α_f)·x/ρ constant. At a
// boundary node the residual is R_a = (f, N^a e_i) + (p, ∂_i N^a) = ∫_Γ p N^a n_i dΓ, and,
// since the N^a add up to 1, Σ_a R_a = ∫_Γ p n dΓ = ∫_Ω ∇p dΩ = |Ω| s/(α_f ρ): ρ Σ_a R_a =
// |Ω| s/α_f is the force on the walls, the reactions (walls on fluid) −|Ω| s/α_f.
// The transient case changes s before each of its two Bossak steps (s, then 2s): every step
// starts away from its solution, and the pressure must follow the source of its own step.
//
// Tolerances. The solves stop at a Picard residual ≤ 1e-11 of the first one (GMRES to 1e-13;
// OSS cannot go much lower: its projections are solved by CG to 1e-12, l2_projection.hpp, and
// its residuals stall at ~2e-12 of the first), i.e. the state is U* up to ~1e-11 of its
// scale. Hence |u| ≤ 1e-9 U, U = |s| L²/(α_f ρ ν) the velocity a source of that size drives
// against viscosity (L = 1); the pressure's deviation from linear ≤ 1e-9 |s| L/α_f; and the
// wall force, whose only errors are the residual left at the free nodes (Σ over ~N nodes of
// ≤ 1e-11 ‖R₀‖/√N each, ‖R₀‖ ≈ the force over √N) and rounding, to 1e-10 relative (measured:
// ≤ 3e-15 for ASGS, ≤ 4e-11 for OSS at its residual floor; the deviations are printed). A
// missing or misplaced source (not divided by α_f or ρ, absent from the ASGS ρ_u, not in the
// reactions) gives O(1) deviations in one of the three.
fem::FluidSettings rest_settings(const RestCase& c, double viscosity, double density) {
  fem::FluidSettings settings = method(c.stabilization);
  settings.rheology.viscosity = viscosity;
  settings.rheology.density = density;
  settings.steady = !c.transient;
  settings.start_with_bossak = true;  // both steps are Bossak steps (the state starts at rest)
  settings.picard_tolerance = 1e-11;
  settings.max_picard_iterations = 100;  // OSS: ~3 % per plain iteration, a few tens with Anderson
  settings.petsc_options =
      "-ksp_type gmres -ksp_gmres_restart 200 -ksp_rtol 1e-13 -ksp_atol 1e-300 -pc_type ilu "
      "-pc_factor_mat_ordering_type rcm";
  return settings;
}

std::vector<double> uniform_source(const riley::mesh::Mesh& mesh, const Vec3& source) {
  std::vector<double> nodal(3 * static_cast<std::size_t>(mesh.node_count()));
  for (std::size_t k = 0; k < nodal.size(); ++k) nodal[k] = source[static_cast<int>(k % 3)];
  return nodal;
}

// The checks of the derivation above after a solve with the uniform source s.
void check_rest_state(const fem::FluidSolver& solver, const RestCase& c, const Vec3& source,
                      const char* label) {
  const auto& mesh = solver.mesh();
  const auto& rheology = solver.settings().rheology;
  const Vec3 gradient = source / c.fraction;  // ∇p (Pa/m)
  double speed = 0.0, lowest = 1e300, highest = -1e300;
  for (Index n = 0; n < mesh.node_count(); ++n) {
    speed = std::max(speed, solver.velocity(n).norm());
    const double deviation = solver.pressure(n) - gradient.dot(mesh.node(n));
    lowest = std::min(lowest, deviation);
    highest = std::max(highest, deviation);
  }
  const Vec3 wall_force = solver.boundary_force("walls");
  const Vec3 expected = mesh_volume(mesh) * gradient;  // ∫ s/α_f dΩ
  const double velocity_scale =
      source.norm() / (c.fraction * rheology.density * rheology.viscosity);
  const double force_error = (wall_force - expected).norm() / expected.norm();
  std::printf(
      "fluid at rest, uniform source, %s %s, alpha_f = %.1f: max|u|/U = %.2e, pressure "
      "deviation from linear %.2e of |grad p|, wall force error %.2e relative\n",
      name_of(c.stabilization), label, c.fraction, speed / velocity_scale,
      (highest - lowest) / gradient.norm(), force_error);
  EXPECT_LE(speed, 1e-9 * velocity_scale) << label;
  EXPECT_LE(highest - lowest, 1e-9 * gradient.norm()) << label;
  EXPECT_LE(force_error, 1e-10) << label;
}

void check_fluid_at_rest(const RestCase& c) {
  const double viscosity = 0.1, density = 1.2;
  const Vec3 source(3.0, -2.0, 1.5);  // N/m³
  const riley::mesh::Mesh mesh = walled_cube(4);
  fem::FluidSolver solver(mesh, rest_settings(c, viscosity, density),
                          {{"walls", fem::BoundaryType::no_slip, fem::constant_vector(0, 0, 0)}});
  solver.set_fluid_fraction(std::vector<double>(mesh.node_count(), c.fraction),
                            std::vector<double>(mesh.element_count(), 0.0));
  if (!c.transient) {
    solver.set_momentum_source(uniform_source(mesh, source));
    EXPECT_TRUE(solver.solve_steady().converged);
    check_rest_state(solver, c, source, "steady");
    return;
  }
  solver.set_initial_acceleration(fem::constant_vector(0, 0, 0));
  for (int step = 1; step <= 2; ++step) {
    solver.set_momentum_source(uniform_source(mesh, step * source));
    EXPECT_TRUE(solver.advance(0.05).converged);
    check_rest_state(solver, c, step * source, step == 1 ? "Bossak step 1" : "Bossak step 2");
  }
}

// ---- the manufactured solution ------------------------------------------------------------

// α_f(t) at the nodes and ∂α_f/∂t per element (the mean of its nodal values: the rate of the
// P1 interpolant of α_f, averaged over the element).
void set_fraction(fem::FluidSolver& solver, const fem::Expression& alpha,
                  const fem::Expression& rate, double t) {
  const auto& mesh = solver.mesh();
  std::vector<double> nodal(mesh.node_count()), nodal_rate(mesh.node_count());
  for (Index n = 0; n < mesh.node_count(); ++n) {
    const auto x = mesh.node(n);
    nodal[n] = alpha.evaluate(x.x(), x.y(), x.z(), t);
    nodal_rate[n] = rate.evaluate(x.x(), x.y(), x.z(), t);
  }
  std::vector<double> element_rate(mesh.element_count(), 0.0);
  for (Index e = 0; e < mesh.element_count(); ++e) {
    for (const auto n : mesh.element_nodes(e)) element_rate[e] += nodal_rate[n] / 4.0;
  }
  solver.set_fluid_fraction(nodal, element_rate);
}

// How the manufactured f reaches the solver.
enum class Forcing {
  body_force,         // FluidSettings::body_force = f
  half_nodal_source,  // body_force = f/2, set_momentum_source(s), s^a = (f/2)(x_a) α_f^a ρ_f
};

constexpr double kSourceDensity = 1.5;  // ρ_f of the source runs: s must be divided by it

struct Errors {
  double velocity = 0.0, pressure = 0.0;  // relative L²
  int picard = 0;                         // Picard solves, summed over the steps
};

// Steady (steps = 0; the flow frozen, or ω = 0) or `steps` Bossak steps of dt from the exact
// state at t = 0 (the first step backward Euler, as test_volume_averaged.cpp). The time error
// is negligible: halving dt on 16³ changes the velocity errors by 0.1 %, the pressure ones by
// ≤ 0.7 %.
Errors solve(const riley::mesh::Mesh& mesh, const VolumeAveragedFlow3D& flow,
             fem::Stabilization stabilization, Forcing forcing, int steps, double dt) {
  const bool source = forcing == Forcing::half_nodal_source;
  const double density = source ? kSourceDensity : 1.0;
  const double share = source ? 0.5 : 1.0;  // of f given as body force
  const auto f_text = flow.body_force_text();
  fem::FluidSettings settings = method(stabilization);
  settings.whole_pressure_gradient = flow.whole_pressure_gradient;
  settings.steady = steps == 0;
  settings.rheology.viscosity = flow.nu;
  settings.rheology.density = density;
  for (int i = 0; i < 3; ++i) settings.body_force[i] = scaled_expression(share, f_text[i]);
  const auto u = flow.velocity();
  const fem::Expression p = scaled_expression(density, flow.pressure_jet().v);  // Pa
  const fem::Expression alpha = flow.fraction_value(), rate = flow.fraction_rate();
  std::array<fem::Expression, 3> f;
  for (int i = 0; i < 3; ++i) f[i] = fem::Expression::parse(f_text[i]);
  fem::FluidSolver solver(mesh, settings,
                          fem::testing::on_all_box_faces(3, fem::BoundaryType::velocity, u));

  // α_f, ∂α_f/∂t and the source at time t.
  const auto prepare = [&](double t) {
    set_fraction(solver, alpha, rate, t);
    if (!source) return;
    std::vector<double> s(3 * static_cast<std::size_t>(mesh.node_count()));
    for (Index n = 0; n < mesh.node_count(); ++n) {
      const auto x = mesh.node(n);
      const double fluid_mass = alpha.evaluate(x.x(), x.y(), x.z(), t) * density;  // α_f ρ_f
      for (int i = 0; i < 3; ++i) {
        s[3 * n + i] = (1.0 - share) * f[i].evaluate(x.x(), x.y(), x.z(), t) * fluid_mass;
      }
    }
    solver.set_momentum_source(s);
  };

  Errors e;
  if (steps == 0) {
    prepare(0.0);
    const auto report = solver.solve_steady();  // from rest: the Dirichlet data only
    EXPECT_TRUE(report.converged);
    e.picard = report.iterations;
  } else {
    solver.set_initial_velocity(u);
    solver.set_initial_pressure(p);
    for (int k = 0; k < steps; ++k) {
      prepare(solver.time() + dt);
      const auto report = solver.advance(dt);
      EXPECT_TRUE(report.converged) << "step " << k;
      e.picard += report.iterations;
    }
  }
  const fem::SolutionErrors norms = fem::solution_errors(solver, u, p, solver.time(), true);
  e.velocity = norms.velocity / norms.velocity_norm;
  e.pressure = norms.pressure / norms.pressure_norm;
  return e;
}

constexpr int kCells[3] = {4, 8, 16};
constexpr double kViscosity = 0.05;
constexpr double kOmega = 2.0;  // the wave of both cases (frozen at t = 0 in the steady one)
constexpr double kTransientStep = 0.02;
constexpr int kTransientSteps = 5;  // to t = 0.1

double order(double coarse, double fine) {
  return std::log2(coarse / fine);
}

struct Study {
  std::string name;
  Errors e[3];
};

// The three meshes; steady: the frozen wave (the steady equations with ∂α_f/∂t ≠ 0), else
// kTransientSteps Bossak steps of the travelling one.
Study study(fem::Stabilization stabilization, Forcing forcing, bool transient,
            bool whole_pressure_gradient = false) {
  VolumeAveragedFlow3D flow{kViscosity, kOmega};
  flow.frozen = !transient;
  flow.whole_pressure_gradient = whole_pressure_gradient;
  Study s;
  s.name = fmt::format("{} {}{}{}", name_of(stabilization), transient ? "transient" : "steady",
                       forcing == Forcing::half_nodal_source ? " (f/2 as nodal source)" : "",
                       whole_pressure_gradient ? ", whole pressure gradient (set II)" : "");
  for (int k = 0; k < 3; ++k) {
    s.e[k] = solve(cube(kCells[k]), flow, stabilization, forcing, transient ? kTransientSteps : 0,
                   kTransientStep);
  }
  return s;
}

// Prints the errors and orders; the velocity order between the two finer meshes must be ≥ 1.8
// (P1 velocities converge at order 2 in L²; the issue asks ≈ 2). The pressure of P1/P1 VMS
// converges at 1.5 in L² in theory (2 is often observed on smooth solutions): it is reported
// and only checked against a loss of consistency (order < 1).
void report_and_check(const Study& s) {
  const Errors(&e)[3] = s.e;
  std::printf(
      "3D volume-averaged %s: relative L2 errors u %.3e %.3e %.3e, p %.3e %.3e %.3e; orders u "
      "%.2f %.2f, p %.2f %.2f; Picard solves %d %d %d\n",
      s.name.c_str(), e[0].velocity, e[1].velocity, e[2].velocity, e[0].pressure, e[1].pressure,
      e[2].pressure, order(e[0].velocity, e[1].velocity), order(e[1].velocity, e[2].velocity),
      order(e[0].pressure, e[1].pressure), order(e[1].pressure, e[2].pressure), e[0].picard,
      e[1].picard, e[2].picard);
  EXPECT_GE(order(e[1].velocity, e[2].velocity), 1.8) << s.name;
  EXPECT_GE(order(e[1].pressure, e[2].pressure), 1.0) << s.name;
}

// f/2 as a nodal source gives the nodal body force f/2 + (f/2)α_f ρ_f/(α_f ρ_f) = f up to
// rounding: the discrete problem of the plain run. The solutions can differ only by where the
// Picard iterations stop (‖δu‖ ≤ 1e-5 ‖u‖, see method()), so the relative errors must agree to
// 1e-4 (0.5 % of the finest error); a source misplaced or mis-scaled (not divided by α_f or ρ_f,
// missing from ρ_u) changes them by O(h) or O(1).
void check_same_errors(const Study& plain, const Study& source) {
  for (int k = 0; k < 3; ++k) {
    std::printf("%s vs %s, %d^3: error differences u %.2e, p %.2e\n", source.name.c_str(),
                plain.name.c_str(), kCells[k], std::abs(source.e[k].velocity - plain.e[k].velocity),
                std::abs(source.e[k].pressure - plain.e[k].pressure));
    EXPECT_NEAR(source.e[k].velocity, plain.e[k].velocity, 1e-4) << kCells[k];
    EXPECT_NEAR(source.e[k].pressure, plain.e[k].pressure, 1e-4) << kCells[k];
  }
}

}  // namespace

TEST(MomentumSource, UniformSourceAtRestIsBalancedByThePressure) {
  for (const auto stabilization : {fem::Stabilization::asgs, fem::Stabilization::oss}) {
    for (const double fraction : {1.0, 0.7}) {
      for (const bool transient : {false, true}) {
        check_fluid_at_rest({stabilization, fraction, transient});
      }
    }
  }
}

TEST(MomentumSource, RemovedByAnEmptySpanAndSizeChecked) {
  const riley::mesh::Mesh mesh = walled_cube(2);
  fem::FluidSettings settings = rest_settings({fem::Stabilization::asgs, 1.0, false}, 0.1, 1.0);
  fem::FluidSolver solver(mesh, settings,
                          {{"walls", fem::BoundaryType::no_slip, fem::constant_vector(0, 0, 0)}});
  const auto nodes = static_cast<std::size_t>(mesh.node_count());
  EXPECT_THROW(solver.set_momentum_source(std::vector<double>(2 * nodes, 1.0)),
               std::invalid_argument);
  solver.set_momentum_source(std::vector<double>(3 * nodes, 1.0));
  solver.solve_steady();
  const Vec3 expected = mesh_volume(mesh) * Vec3(1.0, 1.0, 1.0);  // ∫ s dΩ, α_f = ρ_f = 1
  EXPECT_LE((solver.boundary_force("walls") - expected).norm(), 1e-10 * expected.norm());
  solver.set_momentum_source({});
  solver.solve_steady();  // from the previous state: the pressure must become constant again
  EXPECT_LE(solver.boundary_force("walls").norm(), 1e-10 * expected.norm());
}

namespace {

// The manufactured f and the mass balance against central differences of the evaluated fields,
// at points spread over the cube and over several periods of the wave. Differences with step
// δ have truncation errors ~ δ²/6 max|∂³u| (the wave brings factors up to |k_i| = 3 per
// derivative, the sines π, and 1/α_f ≤ 5/3 with its derivatives: ≲ 1e-6 at δ = 2.5e-4) and
// rounding errors ~ 1e-16 max|u|/δ² ≈ 5e-9, so 1e-5 is a safe bound (measured: 3.6e-7, and
// 5.8e-6 at δ = 1e-3, scaling as δ²); a wrong term in the derivation gives O(1).
// Both forms are checked: the transient one and the frozen (steady) one, without ∂u/∂t.
void check_against_finite_differences(const VolumeAveragedFlow3D& flow) {
  const auto u = flow.velocity();
  const auto p = flow.pressure();
  const auto f = flow.body_force();
  const auto alpha = flow.fraction_value();
  const auto rate = flow.fraction_rate();
  const double d = 2.5e-4, nu = flow.nu;
  double worst_momentum = 0.0, worst_mass = 0.0, worst_rate = 0.0;
  for (int k = 0; k < 30; ++k) {
    const std::array<double, 4> point{0.1 + 0.8 * ((k * 7) % 29) / 28.0,
                                      0.1 + 0.8 * ((k * 11) % 29) / 28.0,
                                      0.1 + 0.8 * ((k * 13) % 29) / 28.0, 0.13 * k};
    // g at the point shifted by a δ in coordinate(s) a (and b); coordinate 3 is t.
    auto at = [&](const fem::Expression& g, int a = -1, double sa = 0.0, int b = -1,
                  double sb = 0.0) {
      std::array<double, 4> x = point;
      if (a >= 0) x[a] += sa * d;
      if (b >= 0) x[b] += sb * d;
      return g.evaluate(x[0], x[1], x[2], x[3]);
    };
    auto first = [&](const fem::Expression& g, int a) {
      return (at(g, a, 1) - at(g, a, -1)) / (2 * d);
    };
    auto second = [&](const fem::Expression& g, int a, int b) {
      if (a == b) return (at(g, a, 1) - 2 * at(g) + at(g, a, -1)) / (d * d);
      return (at(g, a, 1, b, 1) - at(g, a, 1, b, -1) - at(g, a, -1, b, 1) + at(g, a, -1, b, -1)) /
             (4 * d * d);
    };
    const double u0[3] = {at(u[0]), at(u[1]), at(u[2])};
    for (int i = 0; i < 3; ++i) {
      // (4.131) with 2∇·(∇ˢu) = Δu + ∇(∇·u): ∂_t u_i + u_j ∂_j u_i + ∂_i p − ν ∂_jj u_i
      // − ν ∂_i ∂_j u_j + (2/3) ν ∂_i ∂_j u_j.
      const double pressure_factor = flow.whole_pressure_gradient ? 1.0 / at(alpha) : 1.0;
      double lhs = (flow.frozen ? 0.0 : first(u[i], 3)) + pressure_factor * first(p, i);
      for (int j = 0; j < 3; ++j) {
        const double grad_div = second(u[j], j, i);
        lhs += u0[j] * first(u[i], j) - nu * second(u[i], j, j) - nu * grad_div +
               (2.0 / 3.0) * nu * grad_div;
      }
      const double fi = at(f[i]);
      worst_momentum = std::max(worst_momentum, std::abs(lhs - fi) / (1.0 + std::abs(fi)));
    }
    // (4.132) as a balance: ∂α/∂t + ∇·(α u) = 0, with α u evaluated at the shifted points.
    double div_flux = 0.0;
    for (int j = 0; j < 3; ++j) {
      div_flux += (at(alpha, j, 1) * at(u[j], j, 1) - at(alpha, j, -1) * at(u[j], j, -1)) / (2 * d);
    }
    worst_mass = std::max(worst_mass, std::abs(first(alpha, 3) + div_flux));
    // The rate given to the solver is ∂α/∂t.
    worst_rate = std::max(worst_rate, std::abs(at(rate) - first(alpha, 3)));
  }
  std::printf(
      "3D manufactured volume-averaged flow%s%s (finite differences, step 2.5e-4): worst "
      "relative momentum residual %.2e, mass residual %.2e, rate %.2e\n",
      flow.frozen ? ", frozen" : "", flow.whole_pressure_gradient ? ", whole ∇p" : "",
      worst_momentum, worst_mass, worst_rate);
  EXPECT_LT(worst_momentum, 1e-5);
  EXPECT_LT(worst_mass, 1e-5);
  EXPECT_LT(worst_rate, 1e-5);
}

}  // namespace

TEST(VolumeAveraged3D, ManufacturedSourceMatchesFiniteDifferences) {
  VolumeAveragedFlow3D flow{kViscosity, kOmega};
  check_against_finite_differences(flow);
  flow.frozen = true;
  check_against_finite_differences(flow);
  flow.whole_pressure_gradient = true;
  check_against_finite_differences(flow);
}

TEST(VolumeAveraged3D, AsgsSteadyOrders) {
  const Study plain = study(fem::Stabilization::asgs, Forcing::body_force, false);
  report_and_check(plain);
  const Study source = study(fem::Stabilization::asgs, Forcing::half_nodal_source, false);
  report_and_check(source);
  check_same_errors(plain, source);
}

TEST(VolumeAveraged3D, OssSteadyOrders) {
  report_and_check(study(fem::Stabilization::oss, Forcing::body_force, false));
}

TEST(VolumeAveraged3D, AsgsTransientOrders) {
  report_and_check(study(fem::Stabilization::asgs, Forcing::body_force, true));
}

// Set II's form, (1/α_f) ∇p (FluidSettings::whole_pressure_gradient): the same orders, ASGS
// steady and OSS transient with the nodal source.
TEST(VolumeAveraged3D, WholePressureGradientOrders) {
  report_and_check(study(fem::Stabilization::asgs, Forcing::body_force, false, true));
  report_and_check(study(fem::Stabilization::oss, Forcing::half_nodal_source, true, true));
}

// The transient OSS case takes f/2 through the nodal source, updated before every step with
// α_f and f of the step's end: the path two-way coupling takes.
TEST(VolumeAveraged3D, OssTransientOrdersWithNodalSource) {
  report_and_check(study(fem::Stabilization::oss, Forcing::half_nodal_source, true));
}
