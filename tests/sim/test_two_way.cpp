// Two-way coupling through the simulation core (sim::run_case, the path of `riley run`), on
// examples/two_way_settling: one heavy sphere (a = 1 cm, ρ_p = 2ρ_f) settling in a closed box
// of viscous fluid (ν = 0.5 m²/s: Re_d ≈ 2e-5, Stokes flow), Stokes drag, no history.
//  - one-way, the sphere settles at v_t = 2a²(ρ_p − ρ_f)g/(9μ) (the fluid stays at rest);
//  - two-way with the filter of radius R, at steady state
//      the walls carry the sphere's submerged weight: the fluid receives −F_D (Newton's third
//      law, exactly, through the conservative projection) and passes it on to the walls, so
//      Σ forces on the walls = ∫ s/α_f dΩ = (m_p − m_f) g (1 + O(1 − α_f)), 1 − α_f ≤ 5e-4;
//      the sphere settles faster than v_t, by the fluid velocity its own filtered force induces
//      at its centre: in an unbounded Stokes fluid u = κ (a/R) v_t with κ = 135/64 for the
//      filter's bump (the regularized Stokeslet: docs/verification/coupling.md), less the
//      return flow of the box's walls and the mesh error, which both lower it;
//  - bad input is refused before the run, naming the key.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>

#include "core/error.hpp"
#include "mesh/gmsh_runner.hpp"
#include "sim/run_in_process.hpp"

namespace fs = std::filesystem;
using riley::test::read_columns;
using riley::test::run_in_process;
using riley::test::sim_scratch;
using riley::test::source_directory;

namespace {

constexpr double kRadius = 0.01, kRhoP = 2000.0, kRhoF = 1000.0, kNu = 0.5, kG = 9.81;
constexpr double kKappa = 135.0 / 64.0;  // u(0) = κ a F / (6πμ a R) for the bump filter

fs::path box_mesh() {
  const fs::path out = riley::test::sim_directory() / "two_way_box.msh";
  if (!fs::exists(out)) {
    riley::mesh::GmshJob job;
    job.geo_file = source_directory() / "examples" / "two_way_settling" / "box.geo";
    job.msh_file = out;
    riley::mesh::run_gmsh(job);  // the example's sizes: h 0.03 near the centre, 0.12 at walls
  }
  return out;
}

// examples/two_way_settling/case.toml with the mesh, a steady end (8 fluid steps of 0.25 s: 4
// viscous times L²/(4ν) of the half-box), and the walls' force in forces.csv.
std::string settling_case(const std::string& coupling) {
  return "[simulation]\ntype = \"coupled\"\n[mesh]\nfile = \"" + box_mesh().string() +
         "\"\n[time]\nend = 2.0\nstep = 0.25\n[fluid]\ndensity = 1000.0\nviscosity = 0.5\n"
         "[fluid.boundaries.walls]\ntype = \"no_slip\"\n[boundaries]\nwalls = \"wall\"\n" +
         coupling + R"([particles]
substeps = 5000
[[particles.release]]
positions = [[0.0, 0.0, 0.0]]
radius = 0.01
density = 2000.0
[forces]
gravity = [0.0, 0.0, -9.81]
drag = "stokes"
[forces.history]
method = "none"
[output]
every = 0
counts = 0
vtp = 0
[[output.forces]]
boundary = "walls"
)";
}

double terminal_velocity() {
  return 2 * kRadius * kRadius * (kRhoP - kRhoF) * kG / (9 * kRhoF * kNu);
}

double final_vz(const fs::path& out) {
  return std::stod(read_columns(out / "particles.csv").at("vz").back());
}

TEST(TwoWay, OneWaySettlesAtTheStokesVelocity) {
  const fs::path out = sim_scratch("one_way_settling");
  ASSERT_EQ(run_in_process(settling_case("[coupling]\nmode = \"one_way\"\n"), out), 0);
  // The Stokes terminal velocity, reached after 2 s = 1.8e4 τ_p: AB2 at Δt = τ_p/2 holds the
  // fixed point exactly, up to round-off.
  EXPECT_NEAR(final_vz(out), -terminal_velocity(), 1e-9 * terminal_velocity());
  // No force reaches the fluid: it stays at rest and the walls carry nothing.
  const auto forces = read_columns(out / "forces.csv");
  EXPECT_LT(std::abs(std::stod(forces.at("fz").back())), 1e-12);
}

TEST(TwoWay, SettlingSphereDragsTheFluidAndTheWallsCarryItsWeight) {
  const double R = 0.2;
  const fs::path out = sim_scratch("two_way_settling");
  const std::string coupling =
      "[coupling]\nmode = \"two_way\"\nprojection = \"filter\"\nfilter_radius = " +
      std::to_string(R) + "\n";
  ASSERT_EQ(run_in_process(settling_case(coupling), out), 0);

  const double volume = 4.0 / 3.0 * std::numbers::pi * kRadius * kRadius * kRadius;
  const double submerged_weight = (kRhoP - kRhoF) * volume * kG;
  const auto forces = read_columns(out / "forces.csv");
  const double walls = std::stod(forces.at("fz").back());
  std::printf("two-way: walls carry %.6e N, submerged weight %.6e N (ratio − 1 = %.2e)\n",
              -walls, submerged_weight, -walls / submerged_weight - 1);
  // Measured −2.2e-4 (the particle also feels the pressure gradient its own filtered drag builds
  // up, O(α_p) at its centre, and 1/α_f in ∫ s/α_f: both ≤ 5e-4); 1e-3 is twice
  // the largest 1/α_f − 1 (5e-4 at the centre). A force lost or doubled would be O(1).
  EXPECT_NEAR(-walls / submerged_weight, 1.0, 1e-3);

  const double v_t = terminal_velocity();
  const double speedup = -final_vz(out) / v_t - 1;
  const double unbounded = kKappa * kRadius / R;
  std::printf("two-way: v / v_t − 1 = %.4f; unbounded regularized Stokeslet κ a/R = %.4f\n",
              speedup, unbounded);
  // Measured 0.0637 on this mesh (R / mean edge = 7): the walls' return flow (≈ 0.04 here,
  // less in a larger box) and the mesh both lower it below κ a/R; the bench study
  // bench/coupling/two_way_settling_study.sh (docs/verification/coupling.md) measures κ from
  // two radii: 1.66, 1.91, 1.99 on three meshes, extrapolated 2.03–2.06 (κ = 2.109). The bounds:
  // the sphere is dragged (well above 0) but never faster than an unbounded fluid allows.
  EXPECT_GT(speedup, 0.45 * unbounded);
  EXPECT_LT(speedup, unbounded);
}

// N_back below particles.substeps: the particles' α_f is refreshed twice per fluid step; the
// fluid still receives the particles' state at its own time, so a steady settling speed is the
// same (what changes is only what the particles see between the fluid times).
TEST(TwoWay, ProjectingWithinTheFluidStepKeepsTheSteadyState) {
  const std::string coupling =
      "[coupling]\nmode = \"two_way\"\nprojection = \"filter\"\nfilter_radius = 0.2\n";
  const fs::path once = sim_scratch("two_way_once"), twice = sim_scratch("two_way_twice");
  ASSERT_EQ(run_in_process(settling_case(coupling), once), 0);
  ASSERT_EQ(run_in_process(settling_case(coupling + "back_coupling_every = 2500\n"), twice), 0);
  std::printf("N_back = substeps / 2: v / v(N_back = substeps) − 1 = %.3e\n",
              final_vz(twice) / final_vz(once) - 1);
  // Measured 4.3e-10: only the particle's own pressure gradient reads the projection here (Stokes
  // drag does not read α_f), O(α_p) = 5e-4 of its force, and it changes by ~1e-6 of itself
  // between the mid-step and the end-of-step state. A projection that lost the particle, or
  // gave the fluid a mid-step state, would change v by O(0.1).
  EXPECT_NEAR(final_vz(twice) / final_vz(once), 1.0, 1e-8);
}

// Hindered settling (examples/hindered_settling): 1690 spheres at α_p = 0.144 settle in a closed
// box with slip side walls; the mean velocity in the middle of the suspension against
//   Di Felice's law solved for α_f: 3πμd (v/α_f) f(α_f, Re_d) = α_f (ρ_p − ρ_f) V g
// (the set-I balance of a homogeneous suspension: F_d + V_p(−∇p) = weight − buoyancy with
// −∇p = n F_d/α_f), and Richardson–Zaki v = v_t α_f^4.8.
double di_felice_settling(double alpha, double a, double rho_p, double rho_f, double nu) {
  const double d = 2 * a, mu = rho_f * nu, volume = 4.0 / 3.0 * std::numbers::pi * a * a * a;
  const auto f = [](double al, double re_d) {  // src/particles/forces/dense_drag/di_felice.hpp
    const double re_s = al * re_d, bell = std::exp(-0.5 * std::pow(1.5 - std::log10(re_s), 2));
    return std::pow(0.63 * std::sqrt(re_s) + 4.8, 2) / 24 * std::pow(al, 1 - (3.7 - 0.65 * bell));
  };
  double lo = 0, hi = 1;
  for (int i = 0; i < 200; ++i) {
    const double v = (lo + hi) / 2;
    const double drag = 3 * std::numbers::pi * mu * d * (v / alpha) * f(alpha, d * v / alpha / nu);
    (drag > alpha * (rho_p - rho_f) * volume * kG ? hi : lo) = v;
  }
  return lo;
}

// examples/hindered_settling/case.toml on a 12³ gmsh cube of its own (made once).
std::string hindered_settling_case() {
  const fs::path mesh = riley::test::sim_directory() / "hindered_cube.msh";
  if (!fs::exists(mesh)) {
    riley::mesh::GmshJob job;
    job.geo_file = source_directory() / "examples" / "recovery" / "cube.geo";
    job.msh_file = mesh;
    job.numbers = {{"L", 0.02}, {"n", 12}};
    riley::mesh::run_gmsh(job);
  }
  std::ifstream in(source_directory() / "examples" / "hindered_settling" / "case.toml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("file = \"cube.msh\""), 17, "file = \"" + mesh.string() + "\"");
  return text;
}

// The settling velocity of the suspension in the middle of the box, for one run's settings.
void check_hindered_settling(const std::vector<std::string>& settings, const char* name) {
  const fs::path out = sim_scratch("hindered_settling");
  // Two probes on the box's axis inside the suspension (it fills z < 15.4 mm), 8 mm apart.
  std::string text = hindered_settling_case();
  for (const char* z : {"0.004", "0.012"}) {
    text += std::string("[[output.probes]]\nname = \"z") + z + "\"\nposition = [0.01, 0.01, " + z +
            "]\n";
  }
  ASSERT_EQ(run_in_process(text, out, settings), 0);

  const auto columns = read_columns(out / "particles.csv");
  const auto z = riley::test::numbers(columns.at("z"));
  const auto x = riley::test::numbers(columns.at("x"));
  const auto y = riley::test::numbers(columns.at("y"));
  const auto vz = riley::test::numbers(columns.at("vz"));
  const double top = *std::max_element(z.begin(), z.end());
  const double bottom = *std::min_element(z.begin(), z.end());
  double sum = 0;
  int count = 0;
  for (std::size_t p = 0; p < z.size(); ++p) {
    const bool middle = z[p] > bottom + 0.25 * (top - bottom) && z[p] < top - 0.25 * (top - bottom) &&
                        x[p] > 0.004 && x[p] < 0.016 && y[p] > 0.004 && y[p] < 0.016;
    if (middle) {
      sum += -vz[p];
      ++count;
    }
  }
  ASSERT_GT(count, 100);
  const double a = 5e-4, rho_p = 2500, rho_f = 1000, nu = 1e-3;
  const double alpha = 1 - 13 * 13 * 13 * (4.0 / 3.0 * std::numbers::pi * a * a * a) / 8e-6;
  const double v = sum / count, v_t = 2 * a * a * (rho_p - rho_f) * kG / (9 * rho_f * nu);
  const double di_felice = di_felice_settling(alpha, a, rho_p, rho_f, nu);
  const double richardson_zaki = v_t * std::pow(alpha, 4.8);
  std::printf("hindered settling α_p = %.3f, %s: v = %.4e m/s, Di Felice %.4e (%+.3f), "
              "Richardson–Zaki n = 4.8 %.4e (%+.3f)\n",
              1 - alpha, name, v, di_felice, v / di_felice - 1, richardson_zaki,
              v / richardson_zaki - 1);
  // Measured −1.4 % (Di Felice) and +3.7 % (Richardson–Zaki) on this mesh with the
  // semi-implicit drag exchange, set I (−2.0 % / +3.1 % explicit; set II −1.7 % / +3.5 %; gmsh
  // meshes of the same sizes differ:
  // bench/coupling/hindered_settling_study.sh on the example's: −5.2 … +1.4 % and +2.3 … +5.5 %
  // over α_p = 0.05 … 0.32). The issue's criterion is 10 % of Richardson–Zaki; 5 % of the model's own
  // law is the spread of the study. Without the mixture's pressure gradient on the particles
  // (F_U = m_f Du/Dt alone) v would be α_f^−1 = 17 % faster — and so would set II's with F_U
  // not fed back (the fluid's −∇p would lack the particles' share); without the filter's mirror
  // images the walls' density bump drives a circulation (+60 % with slip walls).
  EXPECT_NEAR(v / di_felice, 1.0, 0.05);
  EXPECT_NEAR(v / richardson_zaki, 1.0, 0.10);
  // The mixture's balance: inside the suspension the pressure (the fluid's has no hydrostatic
  // part: g acts on the particles) rises downwards by the suspended weight, −dp/dz =
  // α_p (ρ_p − ρ_f) g, in both sets (measured +0.46 % set I, +0.33 % set II: the filter's
  // smoothing and the P1 pressure); in set II without F_U fed back it would be 1/(α_f(1 + α_p))
  // = 0.87 of it (measured −12.2 % with the feedback removed).
  const auto probes = read_columns(out / "probes.csv");
  const auto p = riley::test::numbers(probes.at("p"));
  const double gradient = (p[p.size() - 2] - p.back()) / 0.008;  // the last row's two probes
  const double weight = (1 - alpha) * (rho_p - rho_f) * kG;
  std::printf("  −dp/dz = %.5g Pa/m, suspended weight %.5g Pa/m (ratio − 1 = %+.4f)\n", gradient,
              weight, gradient / weight - 1);
  EXPECT_NEAR(gradient / weight, 1.0, 0.05);
}

TEST(TwoWay, HinderedSettlingFollowsDiFeliceAndRichardsonZaki) {
  check_hindered_settling({}, "set I");
  // Set II: the fluid receives F_D + F_U and feels the whole −∇p (coupling.fluid_force).
  check_hindered_settling({"coupling.fluid_force=\"drag_and_stress\""}, "set II");
}

// At α_p = 0.268 (a 16³-spacing lattice) Di Felice's drag is 2.3 times a lone particle's, and
// the example's particle step (8e-5 s) exceeds the drag's response time there (7.2e-5 s): the
// run refuses it at particles.substeps before its first step (the explicit drag would throw
// the particles onto the walls within two fluid steps); 250 substeps pass the check.
TEST(TwoWay, RefusesAParticleStepTheDenseDragMakesUnstable) {
  std::string text = hindered_settling_case();
  const std::size_t lattice = text.find("lattice = {");
  text.replace(lattice, text.find('\n', lattice) - lattice,
               "lattice = { min = [0.0, 0.0, 0.0], max = [0.02, 0.02, 0.015], counts = [16, 16, "
               "12] }");
  std::string message = "(accepted)";
  try {
    run_in_process(text, sim_scratch("hindered_refused"), {"time.end=0.01"});
  } catch (const riley::core::InputError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("particles.substeps"), std::string::npos) << message;
  EXPECT_NE(message.find("fluid fraction 0.7"), std::string::npos) << message;
  EXPECT_EQ(run_in_process(text, sim_scratch("hindered_accepted"),
                           {"time.end=0.01", "particles.substeps=250"}),
            0);
}

// Bad input: refused before anything runs, at the key.
std::string refusal(const std::string& coupling, const std::string& type = "coupled") {
  std::string text = settling_case(coupling);
  if (type != "coupled") text.replace(text.find("\"coupled\""), 9, "\"" + type + "\"");
  try {
    run_in_process(text, sim_scratch("two_way_refused"));
  } catch (const riley::core::InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(TwoWay, RefusesBadCouplingKeys) {
  const std::string two_way = "[coupling]\nmode = \"two_way\"\n";
  EXPECT_NE(refusal(two_way + "projection = \"filter\"\n").find("coupling.filter_radius"),
            std::string::npos);
  const std::string small = refusal(two_way + "projection = \"filter\"\nfilter_radius = 0.005\n");
  EXPECT_NE(small.find("below the largest particle radius"), std::string::npos) << small;
  const std::string huge = refusal(two_way + "projection = \"filter\"\nfilter_radius = 1e300\n");
  EXPECT_NE(huge.find("larger than the whole mesh"), std::string::npos) << huge;
  EXPECT_NE(refusal(two_way + "fluid_fraction_floor = 1.5\n").find("coupling.fluid_fraction_floor"),
            std::string::npos);
  EXPECT_NE(refusal(two_way + "fluid_fraction_floor = 0.0\n").find("coupling.fluid_fraction_floor"),
            std::string::npos);
  const std::string every = refusal(two_way + "back_coupling_every = 3\n");
  EXPECT_NE(every.find("does not divide particles.substeps"), std::string::npos) << every;
  EXPECT_NE(refusal("[coupling]\nmode = \"three_way\"\n").find("\"one_way\", \"two_way\""),
            std::string::npos);
  // One-way runs read no other coupling key.
  EXPECT_NE(refusal("[coupling]\nprojection = \"filter\"\n").find("coupling.projection"),
            std::string::npos);
}

TEST(TwoWay, RefusesTwoWayInAFrozenFlow) {
  const std::string message = refusal("[coupling]\nmode = \"two_way\"\n", "frozen_flow");
  EXPECT_NE(message.find("two-way coupling needs the fluid solved with the particles"),
            std::string::npos)
      << message;
}

TEST(TwoWay, WarnsThatTheLinearProjectionPutsALargeParticleOnItsElement) {
  std::string text = settling_case("[coupling]\nmode = \"two_way\"\nprojection = \"linear\"\n");
  text.replace(text.find("radius = 0.01"), 13, "radius = 0.03");  // d = 6 cm > h = 3 cm
  text.replace(text.find("end = 2.0"), 9, "end = 0.25");
  ::testing::internal::CaptureStderr();
  const int status = run_in_process(text, sim_scratch("two_way_linear_warning"));
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(status, 0);
  EXPECT_NE(err.find("larger than its element"), std::string::npos) << err;
  EXPECT_NE(err.find("coupling.projection = \"filter\""), std::string::npos) << err;
}

}  // namespace
