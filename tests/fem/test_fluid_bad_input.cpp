// Bad input to `riley run` of a fluid case: each is a clear error before solving, with no output
// written (exit status 1, the output directory is not created), and a failing solve stops with
// the step and the residual history and keeps the outputs written so far plus last_good.vtu
// (exit status 2). The meshes are small MSH 4.1 files written by the test: the unit square in
// N × N squares split in two, boundaries "walls" (bottom, left, right) and "lid" (top).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <fstream>
#include <string>

#include "run_case.hpp"

namespace fem = riley::fem;
namespace fs = std::filesystem;

namespace {

constexpr int kCells = 4;

// MSH 4.1 (ASCII) of the unit square; with `invert_one`, the first triangle is listed clockwise.
std::string square_msh(bool invert_one) {
  const int n = kCells + 1;
  auto node = [&](int i, int j) { return 1 + i + n * j; };
  std::string nodes, coordinates;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      nodes += fmt::format("{}\n", node(i, j));
      coordinates += fmt::format("{} {} 0\n", double(i) / kCells, double(j) / kCells);
    }
  }
  std::string walls, lid, triangles;
  int tag = 1, wall_count = 0, lid_count = 0, triangle_count = 0;
  for (int k = 0; k < kCells; ++k) {
    walls += fmt::format("{} {} {}\n", tag++, node(k, 0), node(k + 1, 0));            // bottom
    walls += fmt::format("{} {} {}\n", tag++, node(kCells, k), node(kCells, k + 1));  // right
    walls += fmt::format("{} {} {}\n", tag++, node(0, k + 1), node(0, k));            // left
    wall_count += 3;
  }
  for (int k = 0; k < kCells; ++k) {
    lid += fmt::format("{} {} {}\n", tag++, node(k + 1, kCells), node(k, kCells));
    ++lid_count;
  }
  for (int j = 0; j < kCells; ++j) {
    for (int i = 0; i < kCells; ++i) {
      const bool flip = invert_one && triangle_count == 0;
      triangles +=
          flip
              ? fmt::format("{} {} {} {}\n", tag++, node(i, j), node(i + 1, j + 1), node(i + 1, j))
              : fmt::format("{} {} {} {}\n", tag++, node(i, j), node(i + 1, j), node(i + 1, j + 1));
      triangles +=
          fmt::format("{} {} {} {}\n", tag++, node(i, j), node(i + 1, j + 1), node(i, j + 1));
      triangle_count += 2;
    }
  }
  const int total = wall_count + lid_count + triangle_count;
  return fmt::format(
      "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
      "$PhysicalNames\n3\n1 1 \"walls\"\n1 2 \"lid\"\n2 3 \"fluid\"\n$EndPhysicalNames\n"
      "$Entities\n0 2 1 0\n1 0 0 0 1 1 0 1 1 0\n2 0 1 0 1 1 0 1 2 0\n1 0 0 0 1 1 0 1 3 2 1 2\n"
      "$EndEntities\n"
      "$Nodes\n1 {0} 1 {0}\n2 1 0 {0}\n{1}{2}$EndNodes\n"
      "$Elements\n3 {3} 1 {3}\n1 1 1 {4}\n{5}1 2 1 {6}\n{7}2 1 2 {8}\n{9}$EndElements\n",
      n * n, nodes, coordinates, total, wall_count, walls, lid_count, lid, triangle_count,
      triangles);
}

// A transient lid-driven cavity on `mesh`, Re = 10, three steps of 0.1 s; `extra` is appended.
std::string cavity_case(const fs::path& mesh, const std::string& extra = "") {
  return fmt::format(R"([simulation]
type = "fluid"

[mesh]
file = "{}"

[fluid]
density = 1.0
viscosity = 0.1

[time]
end = 0.3
step = 0.1

[fluid.boundaries.walls]
type = "no_slip"

[fluid.boundaries.lid]
type = "velocity"
value = [1.0, 0.0, 0.0]

[[output.forces]]
boundary = "lid"
{}
)",
                     mesh.string(), extra);
}

struct RunResult {
  int status = -1;
  std::string log;
  fs::path out;
};

RunResult run_case(const fs::path& dir, const std::string& name, const std::string& text) {
  const fs::path case_file = dir / (name + ".toml");
  std::ofstream(case_file) << text;
  RunResult r;
  r.out = dir / ("out_" + name);
  const riley::test::CliResult run =
      riley::test::run_riley("run " + case_file.string() + " --quiet -o " + r.out.string(), dir);
  r.status = run.status;
  r.log = run.output;
  return r;
}

class FluidBadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = riley::test::scratch_directory(
        std::string("riley_fem_") +
        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    good_mesh_ = dir_ / "square.msh";
    std::ofstream(good_mesh_) << square_msh(false);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  fs::path dir_, good_mesh_;
};

}  // namespace

TEST_F(FluidBadInput, TheValidCaseRuns) {
  // The reference for the cases below: the same files without the defect run to the end.
  const RunResult r = run_case(dir_, "valid", cavity_case(good_mesh_));
  ASSERT_EQ(r.status, 0) << r.log;
  EXPECT_EQ(fem::testing::read_csv(r.out / "solver.csv").size(), 3u);
}

TEST_F(FluidBadInput, ABoundaryTheMeshDoesNotHaveIsNamedBeforeSolving) {
  std::string text = cavity_case(good_mesh_, "[fluid.boundaries.inlet]\ntype = \"no_slip\"\n");
  const RunResult r = run_case(dir_, "unknown_boundary", text);
  EXPECT_EQ(r.status, 1) << r.log;
  EXPECT_NE(r.log.find("has no boundary named 'inlet'"), std::string::npos) << r.log;
  const std::size_t listed = r.log.find("its boundaries: ");
  ASSERT_NE(listed, std::string::npos) << r.log;
  EXPECT_NE(r.log.find("walls", listed), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("lid", listed), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("fluid.boundaries.inlet"), std::string::npos) << r.log;
  EXPECT_FALSE(fs::exists(r.out)) << "no output before the input is checked";
}

TEST_F(FluidBadInput, AMeshBoundaryWithoutConditionIsNamed) {
  std::string text = cavity_case(good_mesh_);
  text.replace(text.find("[fluid.boundaries.walls]"),
               std::string("[fluid.boundaries.walls]\ntype = \"no_slip\"\n").size(), "");
  const RunResult r = run_case(dir_, "missing_condition", text);
  EXPECT_EQ(r.status, 1) << r.log;
  EXPECT_NE(r.log.find("the mesh boundary 'walls' has no condition"), std::string::npos) << r.log;
  EXPECT_FALSE(fs::exists(r.out));
}

TEST_F(FluidBadInput, AMissingMeshFileNamesTheKeyAndTheFile) {
  const RunResult r = run_case(dir_, "no_mesh", cavity_case(dir_ / "absent.msh"));
  EXPECT_EQ(r.status, 1) << r.log;
  EXPECT_NE(r.log.find("no_mesh.toml"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("'mesh.file'"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("absent.msh: cannot open the mesh file"), std::string::npos) << r.log;
  EXPECT_FALSE(fs::exists(r.out));
}

TEST_F(FluidBadInput, Msh22IsRejectedWithHowToConvert) {
  const fs::path old = dir_ / "old.msh";
  std::ofstream(old) << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 0 0 0\n$EndNodes\n";
  const RunResult r = run_case(dir_, "msh22", cavity_case(old));
  EXPECT_EQ(r.status, 1) << r.log;
  EXPECT_NE(r.log.find("2.2 is not supported"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("old.msh"), std::string::npos) << r.log;
  EXPECT_FALSE(fs::exists(r.out));
}

TEST_F(FluidBadInput, AnInvertedTriangleIsRejected) {
  const fs::path inverted = dir_ / "inverted.msh";
  std::ofstream(inverted) << square_msh(true);
  const RunResult r = run_case(dir_, "inverted", cavity_case(inverted));
  EXPECT_EQ(r.status, 1) << r.log;
  EXPECT_NE(r.log.find("is inverted"), std::string::npos) << r.log;
  EXPECT_FALSE(fs::exists(r.out));
}

TEST_F(FluidBadInput, AFailingStepStopsAndKeepsTheLastGoodOutput) {
  // The body force sqrt(0.25 − t) is finite up to t = 0.25 and NaN after: steps 1 and 2
  // (t = 0.1, 0.2) converge, step 3 (t = 0.3) has a non-finite residual.
  const std::string text =
      cavity_case(good_mesh_, "") + "\n[fluid.body_force]\nx = \"sqrt(0.25 - t)\"\n";
  const RunResult r = run_case(dir_, "diverging", text);
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_NE(r.log.find("step 3 (t = 0.3"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("not finite"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("residuals"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("last converged state (t = 0.2"), std::string::npos) << r.log;
  EXPECT_TRUE(fs::exists(r.out / "last_good.vtu"));
  EXPECT_TRUE(fs::exists(r.out / "fluid.pvd"));
  EXPECT_EQ(fem::testing::read_csv(r.out / "solver.csv").size(), 2u);
  const auto forces = fem::testing::read_csv(r.out / "forces.csv");
  ASSERT_EQ(forces.size(), 2u);
  EXPECT_NEAR(std::stod(forces.back().at("t")), 0.2, 1e-12);
}

TEST_F(FluidBadInput, ARunStartedFromTheFieldsOfAnotherContinuesIt) {
  // 0 → 0.3 s, then 0.3 → 0.6 s from its last fields, against 0 → 0.6 s in one run: the same
  // lid force at 0.6 s (the .vtu holds u, p and ∂u/∂t in Float64; ASGS with quasi-static
  // subscales has no other state; Picard converges each step to 1e-8).
  const std::string tolerance = "\n[fluid.solver]\npicard_tolerance = 1e-8\n";
  const RunResult first = run_case(dir_, "first", cavity_case(good_mesh_, tolerance));
  ASSERT_EQ(first.status, 0) << first.log;
  std::string straight_text = cavity_case(good_mesh_, tolerance);
  straight_text.replace(straight_text.find("end = 0.3"), 9, "end = 0.6");
  const RunResult straight = run_case(dir_, "straight", straight_text);
  ASSERT_EQ(straight.status, 0) << straight.log;
  std::string continued_text = straight_text;
  continued_text.replace(continued_text.find("end = 0.6"), 9, "start = 0.3\nend = 0.6");
  continued_text += fmt::format("\n[fluid.initial]\nfields = \"{}\"\n",
                                (first.out / "fluid" / "fluid_00000003.vtu").string());
  const RunResult continued = run_case(dir_, "continued", continued_text);
  ASSERT_EQ(continued.status, 0) << continued.log;
  // Its resolved case repeats it (it names the fields file, and no initial velocity).
  const riley::test::CliResult again =
      riley::test::run_riley("run " + (continued.out / "case.resolved.toml").string() +
                                 " --quiet -o " + (dir_ / "again").string(),
                             dir_);
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_EQ(riley::test::read_text(dir_ / "again" / "forces.csv"),
            riley::test::read_text(continued.out / "forces.csv"));
  const auto a = fem::testing::read_csv(straight.out / "forces.csv");
  const auto b = fem::testing::read_csv(continued.out / "forces.csv");
  ASSERT_EQ(a.size(), 6u);
  ASSERT_EQ(b.size(), 3u);
  for (const char* component : {"fx", "fy"}) {
    const double x = std::stod(a.back().at(component)), y = std::stod(b.back().at(component));
    EXPECT_NEAR(y, x, 1e-6 * std::abs(x)) << component;
  }
}

TEST_F(FluidBadInput, InitialFieldsThatCannotBeReadNameTheKeyAndTheFile) {
  RunResult r = run_case(dir_, "no_fields",
                         cavity_case(good_mesh_, "\n[fluid.initial]\nfields = \"absent.vtu\"\n"));
  EXPECT_EQ(r.status, 1) << r.log;
  EXPECT_NE(r.log.find("'fluid.initial.fields'"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("absent.vtu: not a .vtu written by Riley"), std::string::npos) << r.log;
  EXPECT_FALSE(fs::exists(r.out));

  r = run_case(dir_, "both",
               cavity_case(good_mesh_,
                           "\n[fluid.initial]\nfields = \"absent.vtu\"\n"
                           "velocity = [0.0, 0.0, 0.0]\n"));
  EXPECT_EQ(r.status, 1) << r.log;
  EXPECT_NE(r.log.find("'fluid.initial.velocity'"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("not both"), std::string::npos) << r.log;
  EXPECT_FALSE(fs::exists(r.out));
}

TEST_F(FluidBadInput, TheResolvedCaseRunsFromItsOutputDirectory) {
  // A relative mesh path is taken from the case file's directory; case.resolved.toml records it
  // as an absolute path, so the resolved case repeats the run from anywhere.
  const RunResult r = run_case(dir_, "relative", cavity_case("square.msh"));
  ASSERT_EQ(r.status, 0) << r.log;
  const std::string resolved = riley::test::read_text(r.out / "case.resolved.toml");
  EXPECT_NE(resolved.find((dir_ / "square.msh").lexically_normal().string()), std::string::npos)
      << resolved;
  const fs::path again = dir_ / "again";
  const riley::test::CliResult rerun = riley::test::run_riley(
      "run " + (r.out / "case.resolved.toml").string() + " --quiet -o " + again.string(), dir_);
  ASSERT_EQ(rerun.status, 0) << rerun.output;
  EXPECT_EQ(riley::test::read_text(again / "forces.csv"),
            riley::test::read_text(r.out / "forces.csv"));
}
