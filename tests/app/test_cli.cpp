// End-to-end tests of `riley`: bad input is refused with the file, line and key before any output
// is written; --set and --output work; the resolved case repeats a run exactly; an interrupted
// run leaves complete files.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "io/vtk_xml.hpp"
#include "support/riley_cli.hpp"

namespace fs = std::filesystem;

namespace {

using Result = riley::test::CliResult;
using riley::test::read_text;

fs::path scratch() {
  static const fs::path dir = riley::test::scratch_directory("riley_cli");
  return dir;
}

std::string riley_executable() {
  return RILEY_EXECUTABLE_PATH;
}

Result run(const std::string& arguments) {
  return riley::test::run_riley(arguments, scratch());
}

fs::path write_case(const std::string& name, const std::string& text) {
  riley::test::write_text(scratch() / name, text);
  return scratch() / name;
}

// A small valid case: one particle settling in still water.
const char* kSettling = R"([time]
end = 0.05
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
positions = [[0.0, 0.0, 0.0], [0.01, 0.0, 0.0]]
velocity = [0.0, 0.0, 0.0]

[output]
trajectories = 1
)";

}  // namespace

TEST(Cli, HelpAndVersion) {
  const Result help = run("--help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.output.find("run"), std::string::npos);
  const Result version = run("--version");
  EXPECT_EQ(version.status, 0);
  EXPECT_NE(version.output.find("riley 0."), std::string::npos) << version.output;
}

TEST(Cli, MisspeltKeyIsRefusedWithItsLineBeforeAnyOutput) {
  std::string text = kSettling;
  text.replace(text.find("density = 2500.0"), 16, "densty = 2500.0");
  const fs::path file = write_case("misspelt.toml", text);
  const fs::path out = scratch() / "misspelt_out";
  const Result r = run("run " + file.string() + " --output " + out.string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("misspelt.toml:13:1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("unknown key 'particles.densty'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("'particles.density'"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, NonPhysicalValuesAreRefused) {
  for (const auto& [from, to, what] :
       {std::tuple{"viscosity = 1e-6", "viscosity = -1e-6", "fluid.viscosity"},
        std::tuple{"viscosity = 1e-6", "viscosity = nan", "fluid.viscosity"},
        std::tuple{"radius = 1e-4", "radius = 0.0", "particles.radius"},
        std::tuple{"step = 0.001", "step = 0.5", "time.step"}}) {
    std::string text = kSettling;
    text.replace(text.find(from), std::string(from).size(), to);
    const fs::path out = scratch() / "bad_out";
    const Result r = run("run " + write_case("bad.toml", text).string() + " -o " + out.string());
    EXPECT_EQ(r.status, 1) << to << "\n" << r.output;
    EXPECT_NE(r.output.find(what), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out)) << to;
  }
}

TEST(Cli, MissingCaseFileIsAnError) {
  const Result r = run("run /nonexistent/case.toml");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("/nonexistent/case.toml"), std::string::npos) << r.output;
}

TEST(Cli, RunWritesOutputsAndTheResolvedCaseRepeatsIt) {
  const fs::path file = write_case("settling.toml", kSettling);
  const fs::path first = scratch() / "first";
  const Result r = run("run " + file.string() + " --quiet -o " + first.string() +
                       " --set time.step=0.0005 --set forces.history.method=full");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string trajectories = read_text(first / "trajectories.csv");
  EXPECT_EQ(trajectories.substr(0, trajectories.find('\n')), "t,id,x,y,z,vx,vy,vz");
  // 101 output times × 2 particles + header.
  EXPECT_EQ(std::count(trajectories.begin(), trajectories.end(), '\n'), 1 + 2 * 101);
  const std::string resolved = read_text(first / "case.resolved.toml");
  EXPECT_NE(resolved.find("step = 0.0005"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("method = \"full\""), std::string::npos) << resolved;
  // The VTP series opens: the last file it lists has both particles.
  const std::string pvd = read_text(first / "particles.pvd");
  const std::size_t at = pvd.rfind("file=\"") + 6;
  const fs::path last_vtp = first / pvd.substr(at, pvd.find('"', at) - at);
  EXPECT_EQ(riley::io::read_vtk_xml(last_vtp).point_count, 2u);

  // Re-running the resolved case gives the same trajectories, digit for digit.
  const fs::path second = scratch() / "second";
  const Result again =
      run("run " + (first / "case.resolved.toml").string() + " --quiet -o " + second.string());
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_EQ(read_text(second / "trajectories.csv"), trajectories);
}

// Ctrl-C stops the run after the current step: exit status 130, and every file complete (the CSV
// ends with a whole row, the .pvd lists only files that exist).
TEST(Cli, InterruptedRunLeavesCompleteFiles) {
  std::string text = kSettling;
  text.replace(text.find("end = 0.05"), 10, "end = 1e4");
  const fs::path file = write_case("long.toml", text);
  const fs::path out = scratch() / "interrupted";
  const pid_t child = fork();
  if (child == 0) {
    const std::string exe = riley_executable();
    execl(exe.c_str(), exe.c_str(), "run", file.c_str(), "--quiet", "-o", out.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait until the run has produced output, then interrupt it.
  for (int i = 0; i < 200 && !fs::exists(out / "particles.pvd"); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(child, SIGINT);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const std::string csv = read_text(out / "trajectories.csv");
  ASSERT_FALSE(csv.empty());
  EXPECT_EQ(csv.back(), '\n');
  const std::string pvd = read_text(out / "particles.pvd");
  EXPECT_NE(pvd.find("</VTKFile>"), std::string::npos);
  std::size_t at = 0;
  while ((at = pvd.find("file=\"", at)) != std::string::npos) {
    at += 6;
    const fs::path vtp = out / pvd.substr(at, pvd.find('"', at) - at);
    EXPECT_TRUE(fs::exists(vtp)) << vtp;
  }
}

TEST(Cli, KeysListsTheKeysOfARunType) {
  const Result json = run("keys --format json coupled");
  ASSERT_EQ(json.status, 0) << json.output;
  EXPECT_EQ(json.output.front(), '[');
  EXPECT_NE(json.output.find("{\"key\":\"particles.substeps\",\"type\":\"integer\""),
            std::string::npos);
  EXPECT_NE(json.output.find("\"run_types\":[\"coupled\"]"), std::string::npos);
  // A key of the particle runs only is not a coupled run's.
  EXPECT_EQ(json.output.find("\"output.trajectories\""), std::string::npos);
  const Result markdown = run("keys particles");
  ASSERT_EQ(markdown.status, 0);
  EXPECT_NE(markdown.output.find("| `forces.history.window` | number | s | 10 quadrature steps |"),
            std::string::npos)
      << markdown.output;
  const Result bad = run("keys nonsense");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.output.find("unknown run type \"nonsense\""), std::string::npos) << bad.output;
}
