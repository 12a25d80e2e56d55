// Commands other than `run`. Each is compiled in when its implementation file is present.
#include "app/commands.hpp"

#if __has_include("app/check_command.hpp")
#include "app/check_command.hpp"
#define RILEY_HAS_CHECK 1
#endif
#if __has_include("app/recover_command.hpp")
#include "app/recover_command.hpp"
#define RILEY_HAS_RECOVER 1
#endif
#if __has_include("app/kernel_fit_command.hpp")
#include "app/kernel_fit_command.hpp"
#define RILEY_HAS_KERNEL_FIT 1
#endif

namespace riley::app {

namespace {
#ifdef RILEY_HAS_CHECK
CheckOptions check_options;
CLI::App* check_command = nullptr;
#endif
#ifdef RILEY_HAS_RECOVER
RecoverOptions recover_options;
CLI::App* recover_command = nullptr;
#endif
#ifdef RILEY_HAS_KERNEL_FIT
CLI::App* kernel_fit_command = nullptr;
#endif
}  // namespace

void register_extra_commands(CLI::App& cli) {
#ifdef RILEY_HAS_CHECK
  check_command = add_check_subcommand(cli, check_options);
#endif
#ifdef RILEY_HAS_RECOVER
  recover_command = cli.add_subcommand(
      "recover", "Recover derivatives of an analytic field on a mesh (thesis §4.4) into a .vtu");
  recover_command->add_option("mesh", recover_options.mesh_file, "gmsh mesh (.msh 4.1)")
      ->required();
  recover_command->add_option("--field", recover_options.field, "sines | ethier")
      ->capture_default_str();
  recover_command->add_option("--method", recover_options.method, "standard | l2 | ppr | ffc")
      ->capture_default_str();
  recover_command->add_option("--output,-o", recover_options.output, "Output .vtu file")
      ->required();
  recover_command->add_flag("--quiet,-q", recover_options.quiet, "No report on stderr");
  recover_command->add_option("--threads,-j", recover_options.threads, "OpenMP threads");
#endif
#ifdef RILEY_HAS_KERNEL_FIT
  kernel_fit_command = add_kernel_fit_subcommand(cli);
#endif
  (void)cli;
}

int run_extra_command(CLI::App& cli) {
  (void)cli;
#ifdef RILEY_HAS_CHECK
  if (check_command && check_command->parsed()) return run_check_command(check_options);
#endif
#ifdef RILEY_HAS_RECOVER
  if (recover_command && recover_command->parsed()) return run_recover_command(recover_options);
#endif
#ifdef RILEY_HAS_KERNEL_FIT
  if (kernel_fit_command && kernel_fit_command->parsed()) return run_kernel_fit_subcommand();
#endif
  return 0;
}

}  // namespace riley::app
