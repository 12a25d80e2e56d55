#pragma once
// `riley keys [--format markdown|json] [RUN_TYPE]`: the declared case keys (sim/case_schema.hpp)
// of one run type or of all, for editors, scripts and docs/case-reference.
#include <CLI/CLI.hpp>

#include <string>

namespace riley::app {

struct KeysOptions {
  std::string run_type;             // empty: every run type
  std::string format = "markdown";  // "markdown" or "json"
  std::string group;                // one group's table only (docs/case-reference blocks)
};

CLI::App* add_keys_subcommand(CLI::App& cli, KeysOptions& options);
// Prints the keys on stdout; core::InputError for an unknown run type or format.
int run_keys_command(const KeysOptions& options);

}  // namespace riley::app
