// Commands other than `run`: check, keys, recover, kernel-fit.
#include "app/check_command.hpp"
#include "app/commands.hpp"
#include "app/kernel_fit_command.hpp"
#include "app/keys_command.hpp"
#include "app/recover_command.hpp"

namespace riley::app {

namespace {
CheckOptions check_options;
CLI::App* check_command = nullptr;
KeysOptions keys_options;
CLI::App* keys_command = nullptr;
RecoverOptions recover_options;
CLI::App* recover_command = nullptr;
CLI::App* kernel_fit_command = nullptr;
}  // namespace

void register_extra_commands(CLI::App& cli) {
  check_command = add_check_subcommand(cli, check_options);
  keys_command = add_keys_subcommand(cli, keys_options);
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
  kernel_fit_command = add_kernel_fit_subcommand(cli);
}

int run_extra_command(CLI::App& cli) {
  (void)cli;
  if (check_command->parsed()) return run_check_command(check_options);
  if (keys_command->parsed()) return run_keys_command(keys_options);
  if (recover_command->parsed()) return run_recover_command(recover_options);
  if (kernel_fit_command->parsed()) return run_kernel_fit_subcommand();
  return 0;
}

}  // namespace riley::app
