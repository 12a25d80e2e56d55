// Schäfer & Turek (1996) benchmark 2D-1, steady flow around a cylinder at Re = 20, run as the
// shipped example: the mesh is made from examples/schaefer_turek/channel_2d.geo by gmsh (the
// example's defaults), the case examples/schaefer_turek/2d1.toml by `riley run`, and the drag
// and lift coefficients are read from forces.csv:
//   C_D = 2 F_x / (ρ Ū² D), C_L = 2 F_y / (ρ Ū² D), Ū = 0.2 m/s, D = 0.1 m, ρ = 1 kg/m³.
// Reference values (Schäfer & Turek 1996, Table 3, from John & Matthies' fine-grid results):
// C_D = 5.57953523, C_L = 0.0106189. Required: C_D within 1 %, C_L within 5 %. Measured on this
// mesh (14953 nodes): C_D = 5.5790 (−0.01 %), C_L = 0.010377 (−2.3 %); the lift of P1/P1 is
// converged to a few percent only on meshes of this size (docs/verification/fluid.md).
#include <gtest/gtest.h>

#include <cmath>

#include "mesh/gmsh_runner.hpp"
#include "run_case.hpp"

namespace fem = riley::fem;

TEST(SchaeferTurek, Benchmark2D1DragAndLiftFromForcesCsv) {
  if (!riley::mesh::gmsh_available()) GTEST_SKIP() << "gmsh is not installed";
  const auto example = fem::testing::source_dir() / "examples" / "schaefer_turek";
  const auto dir = riley::test::scratch_directory("riley_fem_schaefer_turek");
  riley::mesh::GmshJob job;
  job.geo_file = example / "channel_2d.geo";
  job.msh_file = dir / "channel_2d.msh";
  job.dimension = 2;
  riley::mesh::run_gmsh(job);
  const riley::test::CliResult run = riley::test::run_riley(
      "run " + (example / "2d1.toml").string() + " --quiet -o " + (dir / "out").string() +
          " --set mesh.file='\"" + job.msh_file.string() + "\"'",
      dir);
  ASSERT_EQ(run.status, 0) << run.output;
  const auto rows = fem::testing::read_csv(dir / "out" / "forces.csv");
  ASSERT_EQ(rows.size(), 1u);
  ASSERT_EQ(rows[0].at("boundary"), "cylinder");
  const double scale = 2.0 / (1.0 * 0.2 * 0.2 * 0.1);
  const double drag = scale * std::stod(rows[0].at("fx"));
  const double lift = scale * std::stod(rows[0].at("fy"));
  std::printf("2D-1: C_D = %.6f (%.3f %%), C_L = %.6f (%.2f %%)\n", drag,
              100.0 * (drag / 5.57953523 - 1.0), lift, 100.0 * (lift / 0.0106189 - 1.0));
  EXPECT_NEAR(drag / 5.57953523, 1.0, 0.01);
  EXPECT_NEAR(lift / 0.0106189, 1.0, 0.05);
  std::filesystem::remove_all(dir);
}
