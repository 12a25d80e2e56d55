#pragma once
// `riley kernel-fit --exponentials M --cost i1|i2|i2t|i2th [--t-fixed T1,T2,...] [--restarts R]
//  [--seed S] [--max-weight A] [--output FILE.toml] [--table-directory DIR] [--quiet]`:
// optimal a_i, t̃_i of the exponential tail of the Basset kernel (thesis §3.3.2, problem 3.42;
// src/history/kernel_fit, docs/kernel-fit.md). Prints the a_i, t̃_i, the minimized cost and the
// I_1 bound (Eq. 3.41) on stdout; progress per m on stderr. --output writes the table as TOML
// (arrays a, t and bound_i1), usable as [forces.history] coefficients = "file:FILE.toml";
// --table-directory writes every m = 1 … M of the sequence as DIR/<cost>_m<MM>.toml.
#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace riley::app {

struct KernelFitOptions {
  int exponentials = 0;             // M (0: for i2th, the number of --t-fixed values; else 10)
  std::string cost = "i2t";         // i1, i2, i2t, i2th
  std::vector<double> fixed_times;  // --t-fixed, for i2th
  int restarts = 24;                // random starts per m
  std::uint64_t seed = 1;
  double max_weight = 1.0;      // 0 ≤ a_i ≤ max_weight (Eq. 3.42: 1)
  std::string output;           // FILE.toml (optional)
  std::string table_directory;  // DIR (optional)
  bool quiet = false;
};

// Runs the fit. Returns 0. Bad options throw core::InputError.
int run_kernel_fit_command(const KernelFitOptions& options);

// Registers `riley kernel-fit` on the command line, filling `options`.
CLI::App* add_kernel_fit_command(CLI::App& cli, KernelFitOptions& options);

// The same with options held by this file, as extra_commands.cpp calls them.
CLI::App* add_kernel_fit_subcommand(CLI::App& cli);
int run_kernel_fit_subcommand();

}  // namespace riley::app
