// End-to-end tests of `riley run` with [simulation] type = "coupled" (src/sim/run_types/coupled_run.cpp):
// the fluid solved in time and particles carried by it, one-way.
//
// Verification: a box whose six faces move with the velocity u = (U sin ωt, 0, 0). The discrete
// fluid solution is then exactly this uniform flow (P1 holds constants and the linear pressure
// p = −ρ x dU/dt that balances it; every residual of the stabilized equations vanishes), so the
// particle sees the fluid exactly at the fluid steps, linearly interpolated in time between
// them, with Du/Dt from the nodal ∂u/∂t. A sphere with Stokes drag, added mass and the
// undisturbed-flow force, without gravity and history, obeys
//   (ρ_p + ρ_f/2) dv/dt = (9μ/2a²)(u − v) + (3/2) ρ_f du/dt,
// i.e. dv/dt = k (u − v) + R du/dt with k = 9μ/(2a²(ρ_p + ρ_f/2)), R = 3ρ_f/(2ρ_p + ρ_f). With
// v(0) = u(0) = 0 and w = v − R u, dw/dt = k((1 − R)u − w), so
//   v(t) = R U sin ωt + k(1 − R)U (k sin ωt − ω cos ωt + ω e^{−kt})/(k² + ω²),
//   x(t) = x₀ + R U (1 − cos ωt)/ω
//             + k(1 − R)U/(k² + ω²) (k(1 − cos ωt)/ω − sin ωt + ω(1 − e^{−kt})/k).
// With a bubble-like density ratio ρ_p/ρ_f = 0.15 (R = 2.31) the fluid-acceleration terms
// dominate. The fluid step is halved twice with a fixed number of particle substeps: the error
// of the coupled trajectory must fall at second order. (With Du/Dt from the first-order
// difference (uⁿ⁺¹ − uⁿ)/Δt, thesis Eq. 4.77, interpolated in time, the particles see the
// fluid's acceleration half a fluid step late: the observed order was 1.0 — see
// coupling/velocity_rate.hpp.)
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "mesh/gmsh_runner.hpp"
#include "support/riley_cli.hpp"

namespace fs = std::filesystem;

namespace {

using Result = riley::test::CliResult;

const riley::test::CliSandbox& sandbox() {
  static const riley::test::CliSandbox box("riley_coupled");
  return box;
}

fs::path scratch() {
  return sandbox().directory();
}

Result run(const std::string& arguments) {
  return sandbox().run(arguments);
}

fs::path write_case(const std::string& name, const std::string& text) {
  return sandbox().write(name, text);
}

// The unit cube (examples/recovery/cube.geo, L = 1, n elements per side), meshed once.
fs::path cube_mesh(int n) {
  const fs::path out = scratch() / ("cube_" + std::to_string(n) + ".msh");
  if (!fs::exists(out)) {
    riley::mesh::GmshJob job;
    job.geo_file = riley::test::source_directory() / "examples" / "recovery" / "cube.geo";
    job.msh_file = out;
    job.numbers = {{"L", 1.0}, {"n", static_cast<double>(n)}};
    riley::mesh::run_gmsh(job);
  }
  return out;
}

constexpr double kU = 0.1;                  // m/s
constexpr double kOmega = 2.0 * M_PI;       // 1/s (period 1 s)
constexpr double kFluidDensity = 1000.0;    // kg/m³
constexpr double kNu = 1e-6;                // m²/s
constexpr double kRadius = 1e-3;            // m
constexpr double kParticleDensity = 150.0;  // kg/m³
constexpr double kEnd = 1.0;                // s
constexpr int kSubsteps = 20;

std::string oscillating_case(const fs::path& mesh, double fluid_step) {
  std::ostringstream s;
  s.precision(17);
  s << "[simulation]\ntype = \"coupled\"\n\n[mesh]\nfile = \"" << mesh.string() << "\"\n\n"
    << "[time]\nend = " << kEnd << "\nstep = " << fluid_step << "\n\n"
    << "[fluid]\ndensity = " << kFluidDensity << "\nviscosity = " << kNu << "\n\n";
  for (const char* face : {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"}) {
    s << "[fluid.boundaries." << face << "]\ntype = \"velocity\"\n"
      << "value = { x = \"" << kU << " * sin(2 * pi * t)\" }\n\n";
  }
  s << "[fluid.solver]\npicard_tolerance = 1e-10\n\n"
    << "[boundaries]\nx_min = \"wall\"\nx_max = \"wall\"\ny_min = \"wall\"\ny_max = \"wall\"\n"
    << "z_min = \"wall\"\nz_max = \"wall\"\n\n"
    << "[particles]\nsubsteps = " << kSubsteps << "\n\n"
    << "[[particles.release]]\npositions = [[0.5, 0.5, 0.5], [0.4, 0.6, 0.3]]\nradius = " << kRadius
    << "\ndensity = " << kParticleDensity << "\n\n"
    << "[forces]\ngravity = [0.0, 0.0, 0.0]\ndrag = \"stokes\"\n\n"
    << "[forces.history]\nmethod = \"none\"\n\n[output]\ncounts = 0\nvtp = 0\n";
  return s.str();
}

struct ParticleEnd {
  std::array<double, 3> x, v, x0;
};

// particles.csv: id,status,boundary,t,x,y,z,vx,vy,vz,radius,x0,y0,z0
std::vector<ParticleEnd> read_particles(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<ParticleEnd> out;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = riley::test::split_csv_line(line);
    if (f.size() != 14) continue;
    ParticleEnd p;
    for (int d = 0; d < 3; ++d) {
      p.x[d] = std::stod(f[4 + d]);
      p.v[d] = std::stod(f[7 + d]);
      p.x0[d] = std::stod(f[11 + d]);
    }
    out.push_back(p);
  }
  return out;
}

// The closed form above: (x − x₀, v) along the flow at time t.
std::array<double, 2> exact_displacement_and_velocity(double t) {
  const double mu = kFluidDensity * kNu;
  const double k = 9 * mu / (2 * kRadius * kRadius * (kParticleDensity + kFluidDensity / 2));
  const double r = 3 * kFluidDensity / (2 * kParticleDensity + kFluidDensity);
  const double w = kOmega, s = std::sin(w * t), c = std::cos(w * t), e = std::exp(-k * t);
  const double a = k * (1 - r) * kU / (k * k + w * w);
  const double v = r * kU * s + a * (k * s - w * c + w * e);
  const double x = r * kU * (1 - c) / w + a * (k * (1 - c) / w - s + w * (1 - e) / k);
  return {x, v};
}

TEST(CoupledRun, ParticlesInAnOscillatingUniformFlowConvergeAtSecondOrderInTheFluidStep) {
  const fs::path mesh = cube_mesh(3);
  const auto [exact_dx, exact_v] = exact_displacement_and_velocity(kEnd);
  ASSERT_GT(std::abs(exact_dx), 1e-3);  // the particles move: the test can see an error
  std::vector<double> x_errors, v_errors;
  for (const double fluid_step : {0.025, 0.0125, 0.00625}) {  // 40, 80, 160 steps per period
    const std::string name = "oscillating_" + std::to_string(x_errors.size());
    const fs::path file = write_case(name + ".toml", oscillating_case(mesh, fluid_step));
    const Result r = run("run " + file.string() + " --quiet -o " + (scratch() / name).string());
    ASSERT_EQ(r.status, 0) << r.output;
    for (const char* output : {"fluid.pvd", "forces.csv", "solver.csv", "fates.csv",
                               "particles.csv", "case.resolved.toml"}) {
      EXPECT_TRUE(fs::exists(scratch() / name / output)) << output;
    }
    const std::vector<ParticleEnd> particles = read_particles(scratch() / name / "particles.csv");
    ASSERT_EQ(particles.size(), 2u);
    double x_error = 0, v_error = 0;
    for (const ParticleEnd& p : particles) {
      // Uniform flow: both particles move alike, along x only.
      x_error = std::max(x_error, std::abs(p.x[0] - p.x0[0] - exact_dx));
      v_error = std::max(v_error, std::abs(p.v[0] - exact_v));
      EXPECT_NEAR(p.x[1], p.x0[1], 1e-12);
      EXPECT_NEAR(p.x[2], p.x0[2], 1e-12);
    }
    x_errors.push_back(x_error);
    v_errors.push_back(v_error);
  }
  for (const auto* e : {&x_errors, &v_errors}) {
    const std::vector<double>& error = *e;
    const double order_1 = std::log2(error[0] / error[1]);
    const double order_2 = std::log2(error[1] / error[2]);
    std::printf("%s errors %.3e %.3e %.3e, orders %.2f %.2f\n", e == &x_errors ? "x" : "v",
                error[0], error[1], error[2], order_1, order_2);
    // Second order (the AB2 particle integrator, the linear-in-time flow, the second-order
    // ∂u/∂t); a first-order coupling (measured: 1.0) fails.
    EXPECT_GT(order_1, 1.8);
    EXPECT_GT(order_2, 1.8);
  }
  // The finest run: 1 % of the displacement and of the velocity at t = 1 s.
  EXPECT_LT(x_errors[2], 0.01 * std::abs(exact_dx));
  EXPECT_LT(v_errors[2], 0.01 * std::abs(exact_v));
}

// A steady uniform stream u = (1, 0, 0) through the unit cube: velocity inlet x_min, outflow
// x_max, slip on the four other faces (the discrete solution is the stream itself). Tracers
// injected on a 0.1 grid at x_min (wall gap 0.05: 9 × 9 points) five times, every 0.1 s, all
// leave through x_max one second after their release.
std::string through_flow_case(const fs::path& mesh) {
  std::string s = R"([simulation]
type = "coupled"

[mesh]
file = ")" + mesh.string() +
                  R"("

[time]
end = 1.6
step = 0.04

[fluid]
density = 1000.0
viscosity = 1e-5

[fluid.initial]
velocity = [1.0, 0.0, 0.0]

[fluid.boundaries.x_min]
type = "velocity"
value = [1.0, 0.0, 0.0]

[fluid.boundaries.x_max]
type = "outflow"
)";
  for (const char* face : {"y_min", "y_max", "z_min", "z_max"}) {
    s += std::string("\n[fluid.boundaries.") + face + "]\ntype = \"slip\"\n";
  }
  s += R"(
[boundaries]
x_min = "inlet"
x_max = "outlet"
y_min = "wall"
y_max = "wall"
z_min = "wall"
z_max = "wall"

[particles]
substeps = 10

[[injection]]
boundary = "x_min"
spacing = 0.1
wall_gap = 0.05
end = 0.45
interval = 0.1
radius = 1e-3
density = 1000.0

[forces]
gravity = [0.0, 0.0, 0.0]

[forces.history]
method = "none"

[output]
counts = 40
vtp = 100
)";
  return s;
}

TEST(CoupledRun, InjectedTracersAllLeaveThroughTheOutletOfAUniformStream) {
  const fs::path file = write_case("through.toml", through_flow_case(cube_mesh(4)));
  const Result r = run("run " + file.string() + " --quiet -o " + (scratch() / "through").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto [header, row] =
      riley::test::csv_header_and_last_row(scratch() / "through" / "fates.csv");
  ASSERT_EQ(header.size(), row.size());
  std::map<std::string, std::string> at;
  for (std::size_t i = 0; i < header.size(); ++i) at[header[i]] = row[i];
  EXPECT_EQ(at["injected"], "405");  // 5 × 81
  EXPECT_EQ(at["inside"], "0");
  EXPECT_EQ(at["lost"], "0");
  EXPECT_EQ(at["exited:x_max"], "405");
  for (const char* wall : {"y_min", "y_max", "z_min", "z_max"}) {
    EXPECT_EQ(at[std::string("deposited:") + wall], "0") << wall;
  }
  // Each tracer crosses x = 1 one second after its release: t − t_release = 1 within a particle
  // step (the crossing time is interpolated within the step).
  std::ifstream in(scratch() / "through" / "particles.csv");
  std::string line;
  std::getline(in, line);
  int rows = 0;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = riley::test::split_csv_line(line);
    ASSERT_EQ(f.size(), 14u);
    EXPECT_EQ(f[1], "exited");
    EXPECT_NEAR(std::stod(f[4]), 1.0, 1e-9);  // on the outlet plane
    const double crossing = std::stod(f[3]);
    EXPECT_NEAR(crossing - std::round(crossing * 10 - 10) / 10 - 1.0, 0.0, 0.004 + 1e-9);
    ++rows;
  }
  EXPECT_EQ(rows, 405);
  EXPECT_TRUE(fs::exists(scratch() / "through" / "particles.pvd"));
  EXPECT_TRUE(fs::exists(scratch() / "through" / "fluid.pvd"));
}

// Bad input is refused with the key before any output is written.
TEST(CoupledRun, BadInputIsRefusedBeforeTheRun) {
  const std::string good = through_flow_case(cube_mesh(4));
  struct Case {
    std::string name, from, to, expected;
  };
  const std::vector<Case> cases{
      {"steady", "[fluid.initial]", "[fluid.solver]\nsteady = true\n\n[fluid.initial]",
       "fluid.solver.steady"},
      {"steps", "step = 0.04", "step = 0.07", "whole number of fluid steps"},
      {"substeps", "substeps = 10", "substeps = 1\n", "particles.substeps"},
      {"roles", "z_max = \"wall\"\n\n[particles]", "\n[particles]", "z_max"},
      {"rheology", "viscosity = 1e-5",
       "rheology = \"power_law\"\nconsistency = 1.0\nflow_index = 0.5", "fluid.rheology"},
      {"unknown", "substeps = 10", "substeps = 10\nsubstep = 3", "particles.substep"},
      // Released at rest in the 1 m/s stream with Schiller–Naumann drag: Re_d = 200, the drag
      // relaxes the slip in τ_p/11 = 3 ms < the particle step of 4 ms (τ_p = 33 ms).
      {"slip", "density = 1000.0\n\n[forces]",
       "density = 1000.0\nvelocity = [0.0, 0.0, 0.0]\n\n[forces]\ndrag = \"schiller_naumann\"",
       "drag's response time"},
  };
  for (const Case& c : cases) {
    std::string text = good;
    const std::size_t at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.name;
    text.replace(at, c.from.size(), c.to);
    if (c.name == "substeps") {
      // Small particles, τ_p = 2ρ_p a²/(9μ) ≈ 2e-6 s, with one particle step of 0.04 s.
      text.replace(text.find("radius = 1e-3"), 13, "radius = 1e-5");
    }
    const fs::path out = scratch() / ("bad_" + c.name);
    const Result r =
        run("run " + write_case(c.name + ".toml", text).string() + " --quiet -o " + out.string());
    EXPECT_EQ(r.status, 1) << c.name << ": " << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << c.name << ": " << r.output;
    EXPECT_FALSE(fs::exists(out / "fates.csv")) << c.name;
  }
  // A 2D mesh.
  const fs::path square = scratch() / "square.msh";
  riley::mesh::GmshJob job;
  job.geo_file = riley::test::source_directory() / "examples" / "recovery" / "square.geo";
  job.msh_file = square;
  job.dimension = 2;
  riley::mesh::run_gmsh(job);
  std::string text = good;
  text.replace(text.find(cube_mesh(4).string()), cube_mesh(4).string().size(), square.string());
  const Result r = run("run " + write_case("square.toml", text).string() + " --quiet -o " +
                       (scratch() / "bad_square").string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("3D mesh"), std::string::npos) << r.output;
}

}  // namespace
