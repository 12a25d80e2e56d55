// A fixed particle bed in a column through the simulation core (sim::run_case, the path of
// `riley run`), on examples/ergun/column.geo: particles released from a file, held in place
// (particles.release[].motion = "fixed"), and bed.csv ([output.bed]) measured against what the
// bed is by construction:
//  - a release `file` holds one particle per row; with a column t, the rows of the largest t;
//  - fixed particles stay where they are released, at rest, while the fluid flows through them
//    (two-way: their drag acts on the fluid, building up a pressure drop across the bed);
//  - bed.csv: the header of the contract, a row at the start, every output.forces_every steps
//    and at the end; the superficial velocity is the inlet's (α_f = 1 there); the bed height is
//    the extent of the spheres; the porosity 1 − Σ V_p / (A H);
//  - bad input (a file without x, a row that is not a number, two sources of positions, a bed
//    inlet that is not a boundary) is refused before the run, naming the key and the file line.
//  - Ergun: a lattice bed 24 layers high (ε = 1 − (π/6)(d/s)³ = 0.548, uniform up to the walls:
//    the filter's mirror images continue the lattice) with the Ergun/Wen–Yu drag: inside the
//    bed the pressure gradient is Ergun's (1952) at ε and U; across the whole bed the pressure
//    drop falls short of Ergun's by the filter's smoothing of the bed's two faces, a fixed
//    length of the order of R (the particles of the faces see an α_f between the bed's and 1,
//    and less drag): Δp = Ergun (H − δ), δ measured 0.7–0.8 R (docs/verification/coupling.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <utility>

#include "core/error.hpp"
#include "mesh/gmsh_runner.hpp"
#include "sim/run_in_process.hpp"

namespace fs = std::filesystem;
using riley::test::numbers;
using riley::test::read_columns;
using riley::test::run_in_process;
using riley::test::sim_scratch;
using riley::test::source_directory;

namespace {

constexpr double kWidth = 0.0168, kSpacing = 0.0021, kRadius = 0.001, kBottom = 0.01;
constexpr int kLayers = 4;

fs::path column_mesh(double height = 0.04, double h = 0.004) {
  const fs::path out = riley::test::sim_directory() /
                       ("fixed_bed_column_" + std::to_string(height) + ".msh");
  if (!fs::exists(out)) {
    riley::mesh::GmshJob job;
    job.geo_file = source_directory() / "examples" / "ergun" / "column.geo";
    job.msh_file = out;
    job.numbers = {{"W", kWidth}, {"H", height}, {"h", h}};
    riley::mesh::run_gmsh(job);
  }
  return out;
}

// An 8 × 8 × kLayers lattice of spheres 2.1 mm apart filling the column's cross-section, as a
// trajectories file: a first state at t = 0 (a meter above the column: never to be read) and
// the bed at t = 0.5.
fs::path bed_file() {
  const fs::path file = riley::test::sim_directory() / "bed_trajectories.csv";
  std::ofstream out(file);
  out << "t,id,x,y,z,vx\n";
  for (const double t : {0.0, 0.5}) {
    int id = 0;
    for (int k = 0; k < kLayers; ++k) {
      for (int j = 0; j < 8; ++j) {
        for (int i = 0; i < 8; ++i) {
          const double z = t == 0 ? 1.0 : kBottom + (k + 0.5) * kSpacing;
          out << t << ',' << id++ << ',' << (i + 0.5) * kSpacing << ',' << (j + 0.5) * kSpacing
              << ',' << z << ",0\n";
        }
      }
    }
  }
  return file;
}

std::string column_case(const std::string& release, const fs::path& mesh = column_mesh()) {
  return "[simulation]\ntype = \"coupled\"\n[mesh]\nfile = \"" + mesh.string() +
         R"("
[time]
end = 0.05
step = 0.01
[fluid]
density = 1000.0
viscosity = 1e-6
[fluid.boundaries.inlet]
type = "velocity"
value = [0.0, 0.0, 0.01]
[fluid.boundaries.walls]
type = "slip"
[fluid.boundaries.outlet]
type = "outflow"
[fluid.solver]
dynamic_subscales = true
picard_tolerance = 1e-4
petsc_options = "-ksp_type preonly -pc_type lu -pc_factor_mat_solver_type mumps"
[boundaries]
inlet = "inlet"
outlet = "outlet"
walls = "wall"
[coupling]
mode = "two_way"
projection = "filter"
filter_radius = 0.005
)" + release +
         R"([forces]
gravity = [0.0, 0.0, -9.81]
drag = "ergun_wen_yu"
[forces.history]
method = "none"
[output]
every = 0
forces_every = 2
counts = 0
vtp = 0
[output.bed]
inlet = "inlet"
)";
}

std::string file_release(const fs::path& file, const std::string& extra = "") {
  return "[[particles.release]]\nfile = \"" + file.string() +
         "\"\nradius = 0.001\ndensity = 2500.0\nmotion = \"fixed\"\n" + extra;
}

std::string refusal(const std::string& text) {
  try {
    run_in_process(text, sim_scratch("fixed_bed_refused"));
  } catch (const riley::core::InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST(FixedBed, ParticlesFromAFileStayInPlaceAndBedCsvMeasuresTheColumn) {
  const fs::path out = sim_scratch("fixed_bed");
  ASSERT_EQ(run_in_process(column_case(file_release(bed_file())), out), 0);

  // The rows of t = 0.5 only, each particle where the file put it, at rest.
  const auto particles = read_columns(out / "particles.csv");
  const auto z = numbers(particles.at("z")), z0 = numbers(particles.at("z0"));
  const auto x = numbers(particles.at("x")), x0 = numbers(particles.at("x0"));
  const auto vz = numbers(particles.at("vz"));
  ASSERT_EQ(z.size(), 64u * kLayers);
  for (std::size_t p = 0; p < z.size(); ++p) {
    EXPECT_EQ(z[p], z0[p]);
    EXPECT_EQ(x[p], x0[p]);
    EXPECT_EQ(vz[p], 0.0);
    EXPECT_LT(z[p], 0.03);
  }

  std::ifstream in(out / "bed.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "t,superficial_velocity,pressure_drop,bed_height,porosity");
  const auto bed = read_columns(out / "bed.csv");
  const auto t = numbers(bed.at("t"));
  // Rows at the start, every second step (0.02, 0.04) and at the last (0.05).
  ASSERT_EQ(t.size(), 4u);
  EXPECT_NEAR(t[1], 0.02, 1e-12);
  EXPECT_NEAR(t[3], 0.05, 1e-12);
  const double height = (kLayers - 1) * kSpacing + 2 * kRadius;
  const double volume = 64.0 * kLayers * 4.0 / 3.0 * std::numbers::pi * std::pow(kRadius, 3);
  const double porosity = 1 - volume / (kWidth * kWidth * height);
  const auto u = numbers(bed.at("superficial_velocity"));
  const auto dp = numbers(bed.at("pressure_drop"));
  const auto h = numbers(bed.at("bed_height"));
  const auto eps = numbers(bed.at("porosity"));
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_NEAR(h[k], height, 1e-15);
    EXPECT_NEAR(eps[k], porosity, 1e-14);
  }
  // The fluid at rest at the start; then the inlet's velocity, where α_f = 1 (the bed is 10 mm
  // above the inlet, twice the filter radius).
  EXPECT_EQ(u[0], 0.0);
  EXPECT_NEAR(u.back(), 0.01, 1e-12);
  // The bed's drag holds a pressure drop of the order of Ergun's (11.9 Pa/1.68 cm here; how
  // close it is: docs/verification/coupling.md). Without the particles' force it would be 0.
  std::printf("fixed bed: pressure drop %.4g Pa over %.4g m, porosity %.4f\n", dp.back(), h.back(),
              eps.back());
  EXPECT_GT(dp.back(), 1.0);
}

TEST(FixedBed, RefusesBadReleaseFilesAndBedKeys) {
  const fs::path bad = riley::test::sim_directory() / "no_x.csv";
  std::ofstream(bad) << "y,z\n0.008,0.011\n";
  const std::string no_x = refusal(column_case(file_release(bad)));
  EXPECT_NE(no_x.find("particles.release[0].file"), std::string::npos) << no_x;
  EXPECT_NE(no_x.find("no_x.csv:1"), std::string::npos) << no_x;
  EXPECT_NE(no_x.find("no column `x`"), std::string::npos) << no_x;

  const fs::path text = riley::test::sim_directory() / "text.csv";
  std::ofstream(text) << "x,y,z\n0.008,0.008,0.011\n0.008,zero,0.013\n";
  const std::string word = refusal(column_case(file_release(text)));
  EXPECT_NE(word.find("text.csv:3"), std::string::npos) << word;
  EXPECT_NE(word.find("not a finite number"), std::string::npos) << word;

  const std::string missing = refusal(column_case(file_release("/nonexistent/bed.csv")));
  EXPECT_NE(missing.find("cannot open"), std::string::npos) << missing;

  const std::string both =
      refusal(column_case(file_release(bed_file(), "positions = [[0.008, 0.008, 0.011]]\n")));
  EXPECT_NE(both.find("exactly one"), std::string::npos) << both;

  std::string no_inlet = column_case(file_release(bed_file()));
  no_inlet.replace(no_inlet.rfind("inlet = \"inlet\""), 15, "inlet = \"floor\"");
  const std::string floor = refusal(no_inlet);
  EXPECT_NE(floor.find("output.bed.inlet"), std::string::npos) << floor;
  EXPECT_NE(floor.find("no boundary \"floor\""), std::string::npos) << floor;

  std::string frozen = column_case(file_release(bed_file()));
  frozen.replace(frozen.find("\"fixed\""), 7, "\"frozen\"");
  const std::string motion = refusal(frozen);
  EXPECT_NE(motion.find("\"free\", \"fixed\""), std::string::npos) << motion;
}

namespace {

// Ergun's (1952) pressure gradient (Pa/m) at porosity ε and superficial velocity U, d = 2 mm in
// water.
double ergun_gradient(double porosity, double velocity) {
  const double mu = 1e-3, rho = 1000.0, d = 2 * kRadius, phi = 1 - porosity;
  const double e3 = porosity * porosity * porosity;
  return 150 * mu * velocity * phi * phi / (e3 * d * d) +
         1.75 * rho * velocity * velocity * phi / (e3 * d);
}

}  // namespace

TEST(FixedBed, LatticeBedFollowsErgunInsideAndLosesTheFilterLengthAtItsFaces) {
  constexpr int layers = 24;
  constexpr double R = 0.005;
  const double height = layers * kSpacing;  // the lattice's layers, each kSpacing thick
  const double porosity = 1 - std::numbers::pi / 6 * std::pow(2 * kRadius / kSpacing, 3);
  const fs::path mesh = column_mesh(0.08, 0.003);
  std::string release = "[[particles.release]]\nlattice = { min = [0.0, 0.0, 0.01], max = [" +
                        std::to_string(kWidth) + ", " + std::to_string(kWidth) + ", " +
                        std::to_string(kBottom + height) +
                        "], counts = [8, 8, 24] }\nradius = 0.001\ndensity = 2500.0\n"
                        "motion = \"fixed\"\n";
  for (const auto& [name, z] : {std::pair{"low", 0.025}, std::pair{"high", 0.045}}) {
    release += std::string("[[output.probes]]\nname = \"") + name + "\"\nposition = [0.0084, "
               "0.0084, " + std::to_string(z) + "]\n";
  }
  for (const double velocity : {0.01, 0.1}) {  // Re_p = U d / ν = 20 and 200
    std::string text = column_case(release, mesh);
    text.replace(text.find("end = 0.05"), 10, "end = 0.1");
    const fs::path out = sim_scratch("lattice_bed");
    ASSERT_EQ(run_in_process(text, out,
                             {"fluid.boundaries.inlet.value=[0, 0, " + std::to_string(velocity) +
                              "]"}),
              0);
    const auto probes = read_columns(out / "probes.csv");
    const auto p = numbers(probes.at("p"));
    const double gradient = (p[p.size() - 2] - p.back()) / 0.02;  // the last row's two probes
    const double ergun = ergun_gradient(porosity, velocity);
    const auto bed = read_columns(out / "bed.csv");
    const double drop = numbers(bed.at("pressure_drop")).back();
    const double shortfall = height * (1 - drop / (ergun * height));
    std::printf("U = %g m/s: inside −dp/dz = %.5g Pa/m, Ergun %.5g (ratio − 1 = %.2e); bed Δp "
                "= %.5g Pa = Ergun × (H − %.3g mm)\n",
                velocity, gradient, ergun, gradient / ergun - 1, drop, 1e3 * shortfall);
    // Measured +2.6e-3 (Re_p 20) and +2.7e-3 (200) on h = 3 mm, R = 5 mm: the resolved mass flux
    // falls ~2 % short inside the bed (the rest is the subscale's, τ₁ R_u), and the nodal α_f
    // of a lattice sampled by a mesh of another spacing scatters ±5 %. 1 % is five times that.
    EXPECT_NEAR(gradient / ergun, 1.0, 0.01);
    // Measured δ = 3.84 and 3.46 mm = 0.77 R and 0.69 R. A drag lost in the bed's middle (or
    // counted twice) would put δ far outside.
    EXPECT_GT(shortfall, 0.5 * R);
    EXPECT_LT(shortfall, 1.0 * R);
  }
}
