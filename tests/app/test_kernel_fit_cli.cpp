// End-to-end tests of `riley kernel-fit` (thesis §3.3.2, docs/kernel-fit.md) and of the table it
// writes used in a case as [forces.history] coefficients = "file:PATH.toml" (PATH relative to the
// case file's directory). Tiny fits only (m ≤ 2, well under a second): the long fits are the
// regeneration script data/kernel_tables/regenerate.sh.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "history/kernel_error.hpp"
#include "history/kernel_fit/kernel_table_file.hpp"
#include "history/kernel_table.hpp"
#include "support/riley_cli.hpp"

namespace fs = std::filesystem;

namespace {

using Result = riley::test::CliResult;
using riley::test::write_text;

fs::path scratch() {
  static const fs::path dir = riley::test::scratch_directory("riley_kernel_fit_cli");
  return dir;
}

Result run(const std::string& arguments) {
  return riley::test::run_riley(arguments, scratch());
}

// One particle settling in still water, with the window-tail history and the kernel table given.
std::string settling_case(const std::string& coefficients) {
  return R"([time]
end = 0.02
step = 0.001

[fluid]
density = 1000.0
viscosity = 1e-6

[fluid.flow]
type = "uniform"

[particles]
density = 2500.0
radius = 1e-4

[[particles.release]]
positions = [[0.0, 0.0, 0.0]]
velocity = [0.0, 0.0, 0.0]

[forces.history]
method = "window_tail"
window = 0.005
coefficients = ")" +
         coefficients + "\"\n";
}

}  // namespace

// --output writes arrays a, t and bound_i1; the file loads, and its bound is I_1 of its
// coefficients (load_kernel_table_file checks bound_i1 against history::i1_bound to 1e-4).
TEST(KernelFitCli, WritesALoadableTable) {
  const fs::path table = scratch() / "i2t_m2.toml";
  const Result r =
      run("kernel-fit --cost i2t --exponentials 2 --restarts 2 --quiet --output " + table.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("I_1 bound (Eq. 3.41)"), std::string::npos) << r.output;
  const riley::history::KernelTable k = riley::history::load_kernel_table_file(table.string());
  ASSERT_EQ(k.size(), 2u);
  // The m = 2 I_2t optimum is Table F.2's second row (the fit tests check it to 1e-6); here only
  // that the CLI wrote that fit: I_2t within 1e-9 relative of the table's.
  const double thesis = riley::history::i2t_cost(riley::history::kernel_table("I2t", 2));
  EXPECT_NEAR(riley::history::i2t_cost(k), thesis, 1e-9 * thesis);
}

TEST(KernelFitCli, FixedTimesNeedCostI2th) {
  const Result ok = run("kernel-fit --cost i2th --t-fixed 0.5,5,50 --quiet");
  EXPECT_EQ(ok.status, 0) << ok.output;
  const Result bad = run("kernel-fit --cost i2t --t-fixed 0.5,5 --quiet");
  EXPECT_EQ(bad.status, 1) << bad.output;
  EXPECT_NE(bad.output.find("--t-fixed"), std::string::npos) << bad.output;
}

// coefficients = "file:PATH" is resolved against the case's directory, not the working directory.
TEST(KernelFitCli, CaseUsesATableFileRelativeToItself) {
  const fs::path directory = scratch() / "case_dir";
  const fs::path table = directory / "tables" / "fit.toml";
  fs::create_directories(table.parent_path());
  const Result fit =
      run("kernel-fit --cost i2t --exponentials 2 --restarts 2 --quiet --output " + table.string());
  ASSERT_EQ(fit.status, 0) << fit.output;
  const fs::path file = directory / "case.toml";
  write_text(file, settling_case("file:tables/fit.toml"));
  const fs::path out = scratch() / "run_out";
  const Result r = run("run " + file.string() + " --quiet -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "case.resolved.toml"));
}

// A missing or malformed table is refused before the run, naming the key.
TEST(KernelFitCli, BadTableFilesNameTheKey) {
  const fs::path directory = scratch() / "bad_dir";
  write_text(directory / "malformed.toml", "a = [0.5, 0.2]\nt = [1.0]\n");
  for (const char* name : {"missing.toml", "malformed.toml"}) {
    const fs::path file = directory / "case.toml";
    write_text(file, settling_case(std::string("file:") + name));
    const fs::path out = scratch() / "bad_out";
    const Result r = run("run " + file.string() + " --quiet -o " + out.string());
    EXPECT_EQ(r.status, 1) << name << "\n" << r.output;
    EXPECT_NE(r.output.find("forces.history.coefficients"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(name), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out)) << name;
  }
}
