#include "app/kernel_fit_command.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "core/error.hpp"
#include "history/kernel_fit/kernel_fit.hpp"
#include "history/kernel_fit/kernel_table_file.hpp"
#include "io/atomic_file.hpp"
#include "riley/version.hpp"

namespace riley::app {
namespace {

using core::InputError;

KernelFitOptions subcommand_options;

history::KernelFitSettings fit_settings(const KernelFitOptions& o) {
  history::KernelFitSettings s;
  try {
    s.cost = history::parse_kernel_fit_cost(o.cost);
  } catch (const std::invalid_argument& e) {
    throw InputError("--cost", e.what());
  }
  if (s.cost == history::KernelFitCost::i2th) {
    if (o.fixed_times.empty()) {
      throw InputError("--t-fixed", "cost i2th needs the fixed times, e.g. --t-fixed 0.1,1,10,100");
    }
    for (const double t : o.fixed_times) {
      if (!(t > 0.0))
        throw InputError("--t-fixed", fmt::format("every t̃_i must be > 0, got {}", t));
    }
    if (o.exponentials != 0 && o.exponentials != static_cast<int>(o.fixed_times.size())) {
      throw InputError("--exponentials", fmt::format("{} exponentials but {} values in --t-fixed",
                                                     o.exponentials, o.fixed_times.size()));
    }
    s.fixed_times = o.fixed_times;
    s.exponentials = static_cast<int>(o.fixed_times.size());
  } else {
    if (!o.fixed_times.empty()) {
      throw InputError("--t-fixed", "fixed times are used only with --cost i2th");
    }
    s.exponentials = o.exponentials == 0 ? 10 : o.exponentials;
    if (s.exponentials < 1 || s.exponentials > 60) {
      throw InputError("--exponentials", fmt::format("expected 1 … 60, got {}", s.exponentials));
    }
  }
  if (o.restarts < 0) throw InputError("--restarts", "expected a number ≥ 0");
  if (!(o.max_weight > 0.0)) throw InputError("--max-weight", "expected a number > 0");
  s.restarts = o.restarts;
  s.seed = o.seed;
  s.max_weight = o.max_weight;
  return s;
}

std::string cost_label(history::KernelFitCost cost) {
  switch (cost) {
    case history::KernelFitCost::i1:
      return "I_1 (Eq. 3.41)";
    case history::KernelFitCost::i2:
      return "I_2 (Eq. 3.44)";
    case history::KernelFitCost::i2t:
      return "I_2t (Eq. 3.45)";
    case history::KernelFitCost::i2th:
      return "I_2tH (Eq. 3.46)";
  }
  return "";
}

history::KernelTableFileInfo file_info(const history::KernelFitSettings& s) {
  history::KernelTableFileInfo info;
  info.restarts = s.restarts;
  info.seed = s.seed;
  info.max_weight = s.max_weight;
  info.generated_by = fmt::format("riley kernel-fit {} (commit {})", kVersion, kGitCommit);
  return info;
}

void print_fit(const history::KernelFit& fit, const history::KernelFitSettings& s, double seconds) {
  std::string out =
      fmt::format("riley kernel-fit: cost {}, m = {}, 0 <= a_i <= {}",
                  history::kernel_fit_cost_name(fit.cost), fit.table.size(), s.max_weight);
  if (fit.cost != history::KernelFitCost::i2th) {
    out += fmt::format(", {} restarts per m, seed {}", s.restarts, s.seed);
  }
  out += "\n   i                    a_i                  t~_i\n";
  for (std::size_t i = 0; i < fit.table.size(); ++i) {
    out += fmt::format("  {:2d}  {:21.17f}  {:21.17g}\n", i + 1, fit.table.a[i],
                       fit.table.t_normalized[i]);
  }
  out += fmt::format("minimized cost {}: {:.10e}\n", cost_label(fit.cost), fit.cost_value);
  out += fmt::format("I_1 bound (Eq. 3.41): {:.10e}\n", fit.bound_i1);
  out += fmt::format("I_2t (Eq. 3.45): {:.10e}\n", fit.cost_i2t);
  out += fmt::format("local searches for this m: {}; total time {:.1f} s\n", fit.local_searches,
                     seconds);
  std::fputs(out.c_str(), stdout);
}

}  // namespace

int run_kernel_fit_command(const KernelFitOptions& options) {
  const history::KernelFitSettings settings = fit_settings(options);
  if (!options.table_directory.empty() && !std::filesystem::is_directory(options.table_directory)) {
    throw InputError("--table-directory", "not a directory: " + options.table_directory);
  }
  const history::KernelTableFileInfo info = file_info(settings);
  const auto start = std::chrono::steady_clock::now();
  const std::vector<history::KernelFit> fits =
      history::fit_kernel_sequence(settings, [&](const history::KernelFit& fit) {
        if (!options.quiet) {
          std::fprintf(
              stderr, "kernel-fit %s m = %2zu: cost %.6e, I_1 %.6e (%d local searches, %.1f s)\n",
              std::string(history::kernel_fit_cost_name(fit.cost)).c_str(), fit.table.size(),
              fit.cost_value, fit.bound_i1, fit.local_searches, fit.seconds);
        }
        if (!options.table_directory.empty()) {
          const std::filesystem::path path =
              std::filesystem::path(options.table_directory) /
              fmt::format("{}_m{:02d}.toml", history::kernel_fit_cost_name(fit.cost),
                          fit.table.size());
          io::write_text_atomically(path, history::kernel_table_toml(fit, info));
        }
      });
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  print_fit(fits.back(), settings, seconds);
  if (!options.output.empty()) {
    io::write_text_atomically(options.output, history::kernel_table_toml(fits.back(), info));
  }
  return 0;
}

CLI::App* add_kernel_fit_command(CLI::App& cli, KernelFitOptions& options) {
  CLI::App* command = cli.add_subcommand(
      "kernel-fit",
      "Fit the exponential tail of the Basset kernel: optimal a_i, t~_i for m exponentials "
      "(Casas 2019, Sec. 3.3.2, problem 3.42)");
  command->add_option("--exponentials,-m", options.exponentials,
                      "Number of exponentials m (default 10; for i2th the number of --t-fixed)");
  command
      ->add_option("--cost", options.cost,
                   "Cost: i1 (Eq. 3.41), i2 (3.44), i2t (3.45) or i2th (3.46, fixed t~_i)")
      ->check(CLI::IsMember({"i1", "i2", "i2t", "i2th"}))
      ->capture_default_str();
  command
      ->add_option("--t-fixed", options.fixed_times,
                   "Fixed t~_i for --cost i2th, comma separated (e.g. 0.1,1,10,100)")
      ->delimiter(',');
  command->add_option("--restarts", options.restarts, "Random starts per m besides the seeded ones")
      ->capture_default_str();
  command->add_option("--seed", options.seed, "Seed of the random starts")->capture_default_str();
  command
      ->add_option("--max-weight", options.max_weight,
                   "Upper bound of the weights a_i (Eq. 3.42: 1)")
      ->capture_default_str();
  command->add_option("--output,-o", options.output,
                      "Write the table (arrays a, t, number bound_i1) to this TOML file");
  command->add_option("--table-directory", options.table_directory,
                      "Write the table of every m = 1 ... M to DIR/<cost>_m<MM>.toml");
  command->add_flag("--quiet,-q", options.quiet, "No progress on stderr");
  return command;
}

CLI::App* add_kernel_fit_subcommand(CLI::App& cli) {
  return add_kernel_fit_command(cli, subcommand_options);
}

int run_kernel_fit_subcommand() {
  return run_kernel_fit_command(subcommand_options);
}

}  // namespace riley::app
