#pragma once
// `riley check CASE.toml [--set key=value ...] [--format text|json]`: which physics matters for
// a case — the applicability report of thesis Chapter 2 (sim/cases/validity_case.hpp,
// docs/applicability.md), on stdout.
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace riley::app {

struct CheckOptions {
  std::string case_file;
  std::vector<std::string> overrides;  // --set key=value
  std::string format = "text";         // "text" or "json"
};

// Registers `riley check` on the command line, filling `options`.
CLI::App* add_check_subcommand(CLI::App& cli, CheckOptions& options);

// Reads the case, prints the report on stdout (text or JSON). Returns 0: the report informs, it
// does not fail a case. Throws core::InputError on bad input (exit status 1 in main.cpp).
int run_check_command(const CheckOptions& options);

}  // namespace riley::app
