// Every run type in-process through sim::run_case (the path of `riley run`), each against a
// closed form:
//   particles    settling from rest in a quiescent fluid (Stokes drag, added mass, buoyancy, no
//                history): v(t) = −v_t (1 − e^{−t/τ}), z(t) = −v_t (t − τ(1 − e^{−t/τ})) with
//                τ = (ρ_p + ρ_f/2) 2a²/(9μ), v_t = (ρ_p − ρ_f) 2a² g/(9μ); second order in Δt;
//   dem          a sphere dropped on a plane rebounds with the restitution set (Hertz with damping
//                from the restitution, Thornton et al. 2013);
//   fluid        a box whose six faces move with u = (U sin ωt, 0, 0): the discrete solution is
//                that uniform flow (P1 holds it exactly), probed inside;
//   frozen_flow  tracers (ρ_p = ρ_f, released with the fluid's velocity) in a uniform stream
//                leave through the outlet at t_release + (1 − x₀)/U, and DEM records (dem.csv,
//                fluxes) in a fluid-carried run count the spheres that settle through a plane;
//   coupled      the oscillating box with particles: the closed form of tests/coupling/
//                test_coupled_cli.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <variant>

#include "dem/dem_output.hpp"
#include "io/vtk_xml.hpp"
#include "mesh/gmsh_runner.hpp"
#include "sim/run_in_process.hpp"

namespace fs = std::filesystem;
using riley::test::numbers;
using riley::test::read_columns;
using riley::test::run_in_process;
using riley::test::sim_scratch;
using riley::test::source_directory;

namespace {

// The unit cube of examples/recovery/cube.geo with n elements per side (boundaries x_min …).
fs::path cube_mesh(int n) {
  const fs::path out = riley::test::sim_directory() / ("cube_" + std::to_string(n) + ".msh");
  if (!fs::exists(out)) {
    riley::mesh::GmshJob job;
    job.geo_file = source_directory() / "examples" / "recovery" / "cube.geo";
    job.msh_file = out;
    job.numbers = {{"L", 1.0}, {"n", static_cast<double>(n)}};
    riley::mesh::run_gmsh(job);
  }
  return out;
}

// ---- particles -------------------------------------------------------------------------------
constexpr double kRadius = 1e-4, kRhoP = 2500.0, kRhoF = 1000.0, kNu = 1e-6, kG = 9.81;

std::string settling_case(double dt, double end) {
  return "[time]\nend = " + std::to_string(end) + "\nstep = " + std::to_string(dt) +
         "\n[fluid]\ndensity = 1000.0\nviscosity = 1e-6\n[fluid.flow]\ntype = \"uniform\"\n"
         "[particles]\ndensity = 2500.0\nradius = 1e-4\n[[particles.release]]\n"
         "positions = [[0.0, 0.0, 0.0]]\nvelocity = [0.0, 0.0, 0.0]\n"
         "[forces]\ndrag = \"stokes\"\n[forces.history]\nmethod = \"none\"\n"
         "[output]\ntrajectories = 1\nvtp = 0\nstatistics = 0\n";
}

TEST(RunTypes, ParticlesSettleAsTheClosedFormAtSecondOrder) {
  const double mu = kRhoF * kNu;
  const double tau = (kRhoP + 0.5 * kRhoF) * 2 * kRadius * kRadius / (9 * mu);  // 6.667 ms
  const double vt = (kRhoP - kRhoF) * 2 * kRadius * kRadius * kG / (9 * mu);    // 32.7 mm/s
  const double end = 0.032;                                                     // ≈ 4.8 τ
  std::vector<double> v_errors, z_errors;
  for (const int steps : {100, 200, 400}) {
    const fs::path out = sim_scratch("settling_" + std::to_string(steps));
    ASSERT_EQ(run_in_process(settling_case(end / steps, end), out), 0);
    auto columns = read_columns(out / "trajectories.csv");
    const std::vector<double> t = numbers(columns["t"]);
    ASSERT_EQ(t.size(), static_cast<std::size_t>(steps + 1));
    const double te = t.back(), e = std::exp(-te / tau);
    v_errors.push_back(std::abs(numbers(columns["vz"]).back() + vt * (1 - e)));
    z_errors.push_back(std::abs(numbers(columns["z"]).back() + vt * (te - tau * (1 - e))));
  }
  std::printf("settling: |Δv| %.3e %.3e %.3e, |Δz| %.3e %.3e %.3e m\n", v_errors[0], v_errors[1],
              v_errors[2], z_errors[0], z_errors[1], z_errors[2]);
  for (const auto& errors : {v_errors, z_errors}) {
    // Adams–Bashforth 2 with a first-order start: second order (measured 2.0).
    EXPECT_GT(std::log2(errors[0] / errors[1]), 1.8) << errors[0] << " " << errors[1];
    EXPECT_GT(std::log2(errors[1] / errors[2]), 1.8) << errors[1] << " " << errors[2];
  }
  // Δt = τ/83 at the finest: the velocity within 1e-4 of v_t.
  EXPECT_LT(v_errors[2], 1e-4 * vt);
}

// ---- dem -------------------------------------------------------------------------------------
TEST(RunTypes, DemSphereReboundsWithTheSetRestitution) {
  const fs::path out = sim_scratch("restitution");
  std::ifstream in(source_directory() / "examples/dem/restitution.toml");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_EQ(run_in_process(text, out, {"dem.restitution=0.5"}), 0);
  const std::vector<double> vz = numbers(read_columns(out / "trajectories.csv")["vz"]);
  const auto impact = std::min_element(vz.begin(), vz.end());
  const auto rebound = std::max_element(impact, vz.end());
  // Thesis §A.1.1: within 1 %, as tests/dem/test_dem_cli.cpp: gravity's impulse during the
  // contact is g t_c ≈ 1.6e-3 m/s (0.3 % of the rebound speed), the time discretization ≤ 0.5 %
  // at 40 steps per contact (test_dem_impacts). Measured: 0.4988.
  std::printf("restitution set 0.5, measured %.5f\n", -*rebound / *impact);
  EXPECT_NEAR(-*rebound / *impact, 0.5, 0.01 * 0.5);
  // The DEM records: one contact with the floor during the bounce, at least one row.
  const auto dem = read_columns(out / "dem.csv");
  ASSERT_FALSE(dem.at("wall_contacts").empty());
  EXPECT_TRUE(fs::exists(out / "impacts.h5"));
  EXPECT_TRUE(fs::exists(out / "statistics.csv"));
}

// ---- fluid -----------------------------------------------------------------------------------
constexpr double kU = 0.1;

std::string moving_box_faces() {
  std::string s;
  for (const char* face : {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"}) {
    s += std::string("[fluid.boundaries.") + face +
         "]\ntype = \"velocity\"\nvalue = { x = \"0.1 * sin(2 * pi * t)\" }\n";
  }
  return s;
}

TEST(RunTypes, FluidHoldsTheUniformOscillatingFlowExactly) {
  const fs::path out = sim_scratch("fluid_box");
  const std::string text = "[simulation]\ntype = \"fluid\"\n[mesh]\nfile = \"" +
                           cube_mesh(2).string() +
                           "\"\n[time]\nend = 0.25\nstep = 0.025\n[fluid]\ndensity = 1000.0\n"
                           "viscosity = 1e-6\n" +
                           moving_box_faces() +
                           "[fluid.solver]\npicard_tolerance = 1e-12\n"
                           "[[output.probes]]\nname = \"c\"\nposition = [0.3, 0.6, 0.45]\n";
  ASSERT_EQ(run_in_process(text, out), 0);
  const auto probes = read_columns(out / "probes.csv");
  const std::vector<double> t = numbers(probes.at("t")), ux = numbers(probes.at("ux"));
  ASSERT_EQ(t.size(), 10u);  // every step (forces_every = 1)
  double largest = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    // The discrete equations hold the uniform flow: only the solver's tolerance is left.
    EXPECT_NEAR(ux[k], kU * std::sin(2 * M_PI * t[k]), 1e-9) << "t = " << t[k];
    largest = std::max(largest, std::abs(ux[k] - kU * std::sin(2 * M_PI * t[k])));
  }
  std::printf("uniform oscillating flow: largest probe error %.2e m/s\n", largest);
  EXPECT_TRUE(fs::exists(out / "fluid" / "fluid_00000010.vtu"));
}

// ---- frozen_flow -----------------------------------------------------------------------------
TEST(RunTypes, FrozenFlowTracersLeaveAfterTheirTransitTime) {
  const fs::path out = sim_scratch("frozen_tracers");
  const std::string text = R"([simulation]
type = "frozen_flow"
[time]
end = 0.5
step = 0.01
[fluid]
density = 1000.0
viscosity = 1e-6
[mesh.box]
cells = [4, 4, 4]
jitter = 0.2
[fluid.flow]
type = "uniform"
velocity = [4.0, 0.0, 0.0]
[boundaries]
x_min = "inlet"
x_max = "outlet"
y_min = "wall"
y_max = "wall"
z_min = "wall"
z_max = "wall"
[forces]
gravity = [0.0, 0.0, 0.0]
[forces.history]
method = "none"
[[particles.release]]
positions = [[0.1, 0.5, 0.5], [0.55, 0.3, 0.7]]
radius = 1e-3
density = 1000.0
time = 0.05
[output]
counts = 5
vtp = 0
)";
  ASSERT_EQ(run_in_process(text, out), 0);
  const auto particles = read_columns(out / "particles.csv");
  ASSERT_EQ(particles.at("status").size(), 2u);
  for (std::size_t p = 0; p < 2; ++p) {
    EXPECT_EQ(particles.at("status")[p], "exited");
    EXPECT_EQ(particles.at("boundary")[p], "x_max");
    const double x0 = std::stod(particles.at("x0")[p]);
    // A tracer moves with the stream: it crosses x = 1 at 0.05 + (1 − x₀)/4 s, found at the end
    // of that step (particles.csv: the time of the step, the point of the crossing).
    const double crossing = 0.05 + (1 - x0) / 4.0, t = std::stod(particles.at("t")[p]);
    EXPECT_GE(t, crossing - 1e-12);
    EXPECT_LT(t, crossing + 0.01);
    EXPECT_NEAR(std::stod(particles.at("x")[p]), 1.0, 1e-12);
    EXPECT_NEAR(std::stod(particles.at("y")[p]), std::stod(particles.at("y0")[p]), 1e-12);
    EXPECT_NEAR(std::stod(particles.at("z")[p]), std::stod(particles.at("z0")[p]), 1e-12);
  }
  // fates.csv: the start and every 5 steps to the 50th, which is the last (written once): 11 rows.
  const auto fates = read_columns(out / "fates.csv");
  ASSERT_EQ(fates.at("t").size(), 11u);
  EXPECT_EQ(fates.at("exited:x_max").back(), "2");
}

TEST(RunTypes, FrozenFlowRecordsTheDemContactsAndFluxes) {
  // 64 spheres (a = 4 mm) on a 4 × 4 × 4 lattice settle in still water onto the floor of a
  // 10 cm box whose walls are contact walls; a flux plane at z = 5 cm counts the 48 that start
  // above it (lattice layers at z = 37.5, 52.5, 67.5, 82.5 mm) as they fall through; they
  // cannot rise back above it (a rebound reaches e² h < 2 cm).
  const fs::path out = sim_scratch("frozen_dem");
  const std::string text = R"([simulation]
type = "frozen_flow"
[time]
end = 0.4
step = 2e-5
[fluid]
density = 1000.0
viscosity = 1e-6
[mesh.box]
cells = [4, 4, 4]
upper = [0.1, 0.1, 0.1]
[fluid.flow]
type = "uniform"
)" + riley::test::box_walls() +
                           R"([particles]
walls = "contact"
[[particles.release]]
lattice = { min = [0.02, 0.02, 0.03], max = [0.08, 0.08, 0.09], counts = [4, 4, 4] }
radius = 0.004
density = 2500.0
[forces]
drag = "schiller_naumann"
[forces.history]
method = "none"
[dem]
young_modulus = 1e7
restitution = 0.5
friction = 0.3
max_impact_speed = 1.0
analytic_every = 16
[dem.output]
summary = 1000
[[dem.flux]]
name = "mid"
center = [0.05, 0.05, 0.05]
half_u = [0.05, 0.0, 0.0]
half_v = [0.0, 0.05, 0.0]
[output]
counts = 5000
vtp = 0
)";
  ASSERT_EQ(run_in_process(text, out), 0);
  const auto dem = read_columns(out / "dem.csv");
  ASSERT_EQ(dem.at("t").size(), 21u);  // steps 0, 1000, …, 20000
  EXPECT_GT(std::stol(dem.at("wall_contacts").back()), 0);
  const auto fluxes = read_columns(out / "fluxes.csv");
  EXPECT_EQ(fluxes.at("surface").back(), "mid");
  EXPECT_EQ(fluxes.at("crossings_negative").back(), "48");
  EXPECT_EQ(fluxes.at("crossings_positive").back(), "0");
  EXPECT_TRUE(fs::exists(out / "impacts.h5"));
  EXPECT_TRUE(fs::exists(out / "fluxes.h5"));
  // Every sphere is still inside (the walls held them).
  EXPECT_EQ(read_columns(out / "fates.csv").at("inside").back(), "64");
}

TEST(RunTypes, FrozenFlowRecordsImpactsAndWearOnADemWall) {
  // Spheres settle in still water onto a triangulated [[dem.walls]] floor (a meshed square at
  // z = 0, wear recorded) above the deposit floor of the box: every sphere lands (impact speed
  // ≈ its settling speed), the analytic ones' impacts are recorded against the wall by name,
  // and the wear map has the impacts' total: Σ ρ_p d_p U_n over the impacts of all particles
  // (thesis Eq. A.3) spread on the faces' nodes, so its nodal values are positive where they land.
  const fs::path floor = riley::test::sim_directory() / "floor.msh";
  if (!fs::exists(floor)) {
    riley::mesh::GmshJob job;
    job.geo_file = source_directory() / "examples" / "recovery" / "square.geo";
    job.msh_file = floor;
    job.dimension = 2;
    job.numbers = {{"L", 0.1}, {"n", 4.0}};
    riley::mesh::run_gmsh(job);
  }
  const fs::path out = sim_scratch("frozen_wear");
  const std::string text = R"([simulation]
type = "frozen_flow"
[time]
end = 0.3
step = 2e-5
[fluid]
density = 1000.0
viscosity = 1e-6
[mesh.box]
cells = [4, 4, 4]
lower = [0.0, 0.0, -0.01]
upper = [0.1, 0.1, 0.09]
[fluid.flow]
type = "uniform"
)" + riley::test::box_walls() +
                           R"([[particles.release]]
lattice = { min = [0.02, 0.02, 0.02], max = [0.08, 0.08, 0.04], counts = [3, 3, 1] }
radius = 0.004
density = 2500.0
[forces]
drag = "schiller_naumann"
[forces.history]
method = "none"
[dem]
young_modulus = 1e7
restitution = 0.5
friction = 0.3
max_impact_speed = 1.0
particle_contacts = false
analytic_every = 1
[[dem.walls]]
name = "floor"
type = "mesh"
file = ")" + floor.string() +
                           R"("
wear = true
[output]
counts = 5000
vtp = 0
)";
  ASSERT_EQ(run_in_process(text, out), 0);
  const std::vector<riley::dem::ImpactRecord> impacts =
      riley::dem::read_impacts_hdf5(out / "impacts.h5");
  std::set<std::int64_t> landed;
  for (const riley::dem::ImpactRecord& r : impacts) {
    EXPECT_EQ(r.partner_id, -1);  // the wall of index 0, "floor"
    EXPECT_GT(r.normal_velocity, 0.0);
    landed.insert(r.particle_id);
  }
  std::printf("wear run: %zu impacts of %zu particles on the floor\n", impacts.size(),
              landed.size());
  EXPECT_EQ(landed.size(), 9u);  // every analytic particle hit the floor
  const riley::io::VtkFileContents wear = riley::io::read_vtk_xml(out / "wear_floor.vtu");
  ASSERT_EQ(wear.point_data.size(), 1u);
  const auto& values = std::get<std::vector<double>>(wear.point_data[0].values);
  EXPECT_GT(*std::max_element(values.begin(), values.end()), 0.0);
  // Held by the wall: all nine are still inside, none deposited on the box's floor.
  EXPECT_EQ(read_columns(out / "fates.csv").at("inside").back(), "9");
}

// ---- coupled ---------------------------------------------------------------------------------
TEST(RunTypes, CoupledParticlesFollowTheOscillatingFlow) {
  // tests/coupling/test_coupled_cli.cpp: with Stokes drag, added mass and the undisturbed-flow
  // force, no gravity and no history, in u = (U sin ωt, 0, 0), ω = 2π:
  //   x(t) − x₀ = R U (1 − cos ωt)/ω + k(1 − R)U/(k² + ω²) (k(1 − cos ωt)/ω − sin ωt
  //               + ω(1 − e^{−kt})/k),  k = 9μ/(2a²(ρ_p + ρ_f/2)), R = 3ρ_f/(2ρ_p + ρ_f).
  const double a = 1e-3, rho_p = 150.0, mu = kRhoF * kNu, w = 2 * M_PI, t = 1.0;
  const double k = 9 * mu / (2 * a * a * (rho_p + kRhoF / 2));
  const double r = 3 * kRhoF / (2 * rho_p + kRhoF);
  const double dx =
      r * kU * (1 - std::cos(w * t)) / w +
      k * (1 - r) * kU / (k * k + w * w) *
          (k * (1 - std::cos(w * t)) / w - std::sin(w * t) + w * (1 - std::exp(-k * t)) / k);
  const fs::path out = sim_scratch("coupled_box");
  std::string text = "[simulation]\ntype = \"coupled\"\n[mesh]\nfile = \"" + cube_mesh(2).string() +
                     "\"\n[time]\nend = 1.0\nstep = 0.0125\n[fluid]\ndensity = 1000.0\n"
                     "viscosity = 1e-6\n" +
                     moving_box_faces() + "[fluid.solver]\npicard_tolerance = 1e-10\n";
  text += riley::test::box_walls() + R"([particles]
substeps = 20
[[particles.release]]
positions = [[0.5, 0.5, 0.5]]
radius = 1e-3
density = 150.0
[forces]
gravity = [0.0, 0.0, 0.0]
drag = "stokes"
[forces.history]
method = "none"
[output]
counts = 0
vtp = 0
)";
  ASSERT_EQ(run_in_process(text, out), 0);
  const auto particles = read_columns(out / "particles.csv");
  const double x = std::stod(particles.at("x")[0]), x0 = std::stod(particles.at("x0")[0]);
  // 80 fluid steps per period, 20 particle substeps: measured 3.4e-3 of the displacement (the
  // error is second order in the fluid step, test_coupled_cli.cpp); 5e-3 leaves a margin.
  std::printf("coupled: x − x0 = %.6e m, closed form %.6e m, relative error %.2e\n", x - x0, dx,
              std::abs(x - x0 - dx) / std::abs(dx));
  EXPECT_NEAR(x - x0, dx, 5e-3 * std::abs(dx));
  // fates.csv: the start and the end (counts = 0), not twice the end.
  EXPECT_EQ(read_columns(out / "fates.csv").at("t").size(), 2u);
}

}  // namespace
