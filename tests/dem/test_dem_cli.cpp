// End-to-end tests of `riley run` on a [simulation] type = "dem" case (src/sim/run_types/dem_run.cpp):
// examples/dem/restitution.toml drops one sphere on a plane and the restitution measured from
// its trajectories.csv is the set one; bad input (an initial overlap, a time step above the
// Hertz limit) is refused with the key and the numbers, before any output is written.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/riley_cli.hpp"

namespace fs = std::filesystem;

namespace {

using Result = riley::test::CliResult;

fs::path scratch() {
  static const fs::path dir = riley::test::scratch_directory("riley_dem_cli");
  return dir;
}

std::string read(const fs::path& file) {
  return riley::test::read_text(file);
}

Result run(const std::string& arguments) {
  return riley::test::run_riley(arguments, scratch());
}

fs::path example() {
  const char* source = std::getenv("RILEY_SOURCE_DIR");
  return fs::path(source ? source : RILEY_SOURCE_DIR_FALLBACK) / "examples/dem/restitution.toml";
}

// The vz column of trajectories.csv (header t,id,x,y,z,vx,vy,vz,...), one particle.
std::vector<double> vertical_velocities(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.substr(0, 16), "t,id,x,y,z,vx,vy") << line;
  std::vector<double> vz;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string field;
    for (int column = 0; column <= 7 && std::getline(row, field, ','); ++column) {
      if (column == 7) vz.push_back(std::stod(field));
    }
  }
  return vz;
}

// Restitution of the first bounce: the largest upward velocity after the impact over the
// impact velocity (the most negative one). Sampled every step: the velocity at the sample next
// to the touch differs from the one at the touch by at most g Δt = 4e-5 m/s (4e-3 %).
double measured_restitution(const std::vector<double>& vz) {
  const auto impact = std::min_element(vz.begin(), vz.end());
  const auto rebound = std::max_element(impact, vz.end());
  return -*rebound / *impact;
}

fs::path write_case(const std::string& name, const std::string& from, const std::string& to) {
  std::string text = read(example());
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  const fs::path file = scratch() / name;
  std::ofstream(file) << text;
  return file;
}

}  // namespace

TEST(DemCli, DroppedSphereReboundsWithTheSetRestitution) {
  // Thesis App. A, §A.1.1: 0.1 ≤ e ≤ 1 within 1 %. Two values keep the test short (each run is
  // 32 500 steps of one particle, 40 steps per contact). The other contributions are bounded:
  // gravity's impulse during the contact (g t_c / v ≈ 1.6e-3 of v) and the time
  // discretization (≤ 0.5 % at 30 steps per contact, test_dem_impacts). Measured values:
  // docs/verification/dem.md.
  for (const double e : {0.7, 0.3}) {
    const fs::path out = scratch() / ("restitution_" + std::to_string(e));
    const Result r = run("run " + example().string() + " --quiet -o " + out.string() +
                         " --set dem.restitution=" + std::to_string(e));
    ASSERT_EQ(r.status, 0) << r.output;
    const std::vector<double> vz = vertical_velocities(out / "trajectories.csv");
    ASSERT_GT(vz.size(), 30000u);
    // Impact speed √(2 g h) = 0.9905 m/s (drag of the air: −1e-4 relative).
    EXPECT_NEAR(*std::min_element(vz.begin(), vz.end()), -0.9905, 1e-3);
    const double measured = measured_restitution(vz);
    std::printf("set e = %.2f, measured %.5f (%+.3f %%)\n", e, measured, 100 * (measured / e - 1));
    EXPECT_NEAR(measured, e, 0.01 * e);
    EXPECT_TRUE(fs::exists(out / "dem.csv"));
    EXPECT_TRUE(fs::exists(out / "impacts.h5"));
    EXPECT_TRUE(fs::exists(out / "case.resolved.toml"));
  }
}

TEST(DemCli, TimeStepAboveTheHertzLimitIsRefusedWithTheNumbers) {
  // The shortest contact at 1 m/s lasts 1.616e-4 s: the limit is t_c / 15 = 1.077e-5 s.
  const fs::path out = scratch() / "coarse_out";
  const Result r =
      run("run " + example().string() + " -o " + out.string() + " --set time.step=2e-5");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("time.step"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("time.step = 2e-05 s"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1.077e-05 s"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out)) << r.output;
}

TEST(DemCli, InitialOverlapIsRefusedWithTheNumbers) {
  // The sphere (a = 5 mm) starts 1 mm into the plane: overlap 0.2 a above the 0.01 a allowed.
  const fs::path file = write_case("overlap.toml", "positions = [[0.0, 0.0, 0.055]]",
                                   "positions = [[0.0, 0.0, 0.004]]");
  const fs::path out = scratch() / "overlap_out";
  const Result r = run("run " + file.string() + " -o " + out.string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("particles.release[0].positions"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("0.001 m (0.2 × radius)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("dem.overlap_tolerance = 0.01"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out)) << r.output;
}

TEST(DemCli, CaseWithoutDemTableIsRefused) {
  const fs::path file = write_case("no_dem.toml", "[dem]\n", "[demm]\n");
  const Result r = run("run " + file.string() + " -o " + (scratch() / "no_dem_out").string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("dem"), std::string::npos) << r.output;
}
