#include "app/check_command.hpp"

#include <fmt/format.h>

#include <cstdio>

#include "core/error.hpp"
#include "io/case_file.hpp"
#include "sim/cases/validity_case.hpp"
#include "validity/report.hpp"

namespace riley::app {

CLI::App* add_check_subcommand(CLI::App& cli, CheckOptions& options) {
  CLI::App* check =
      cli.add_subcommand("check",
                         "Report which physics matters for a case: the Maxey-Riley applicability "
                         "conditions and force sizes of Casas (2019) Chapter 2");
  check->add_option("case", options.case_file, "Case file (TOML)")->required();
  check
      ->add_option("--set", options.overrides,
                   "Override a case key with a TOML value, e.g. --set particles.radius=1e-4 "
                   "(repeatable)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  check->add_option("--format", options.format, "Output format: text (one screen) or json")
      ->check(CLI::IsMember({"text", "json"}));
  return check;
}

int run_check_command(const CheckOptions& options) {
  if (options.format != "text" && options.format != "json") {
    throw core::InputError("--format", fmt::format("'{}': expected text or json", options.format));
  }
  io::CaseFile c = io::CaseFile::load(options.case_file, options.overrides);
  const std::vector<validity::Report> reports = sim::check_particle_case(c);
  const std::string out =
      options.format == "json" ? validity::render_json(reports) : sim::validity_text(reports);
  std::fputs(out.c_str(), stdout);
  return 0;
}

}  // namespace riley::app
