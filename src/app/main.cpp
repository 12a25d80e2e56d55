// riley — the command line of Riley.
//   riley run CASE.toml [--output DIR] [--set key=value ...] [--quiet] [--threads N]
//   riley --help | --version
// Exit status: 0 success, 1 bad input, 2 the computation failed, 130/143 interrupted.
#include <fmt/format.h>
#include <omp.h>
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

#include "app/commands.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "riley/version.hpp"

int main(int argc, char** argv) {
  using namespace riley;
  CLI::App cli{
      "Riley: Euler-Lagrange simulation of particle-laden flows (Maxey-Riley particles "
      "with the Boussinesq-Basset history force, DEM contacts, stabilized FEM fluid)."};
  cli.set_version_flag("--version", fmt::format("riley {} (commit {})", kVersion, kGitCommit));
  cli.require_subcommand(1);
  cli.footer(
      "Run `riley <command> --help` for the options of a command.\n"
      "Documentation: docs/user-guide.md, docs/case-reference.md.\n");

  app::RunOptions run_options;
  CLI::App* run = cli.add_subcommand("run", "Run a simulation described by a TOML case file");
  run->add_option("case", run_options.case_file, "Case file (TOML)")->required();
  run->add_option("--output,-o", run_options.output_directory,
                  "Output directory (overrides [output] directory)");
  run->add_option("--set", run_options.overrides,
                  "Override a case key with a TOML value, e.g. --set time.step=0.005 "
                  "(repeatable)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  run->add_flag("--quiet,-q", run_options.quiet, "No report or progress on stderr");
  run->add_option("--threads,-j", run_options.threads, "OpenMP threads (default: all cores)")
      ->check(CLI::NonNegativeNumber);

  app::register_extra_commands(cli);

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; a usage error is bad input (1).
    return cli.exit(e) == 0 ? 0 : 1;
  }

  try {
    if (run->parsed()) return app::run_command(run_options);
    return app::run_extra_command(cli);
  } catch (const core::InputError& e) {
    std::fprintf(stderr, "riley: error: %s\n", e.what());
    return 1;
  } catch (const core::SolverError& e) {
    std::fprintf(stderr, "riley: the computation failed: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "riley: error: %s\n", e.what());
    return 3;
  }
}
