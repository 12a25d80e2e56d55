#include "app/keys_command.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>

#include "core/error.hpp"
#include "sim/case_schema.hpp"
#include "sim/run_type_registry.hpp"

namespace riley::app {

CLI::App* add_keys_subcommand(CLI::App& cli, KeysOptions& options) {
  CLI::App* keys = cli.add_subcommand(
      "keys", "List the case keys (key, type, unit, default, meaning) of a run type, or of all");
  keys->add_option("run_type", options.run_type,
                   "A [simulation] type: particles, fluid, dem, frozen_flow, coupled");
  keys->add_option("--format", options.format, "markdown (tables) or json (an array of keys)")
      ->check(CLI::IsMember({"markdown", "json"}));
  keys->add_option("--group", options.group,
                   "Only the table of this key group (the blocks of docs/case-reference)");
  return keys;
}

int run_keys_command(const KeysOptions& options) {
  std::vector<const core::KeyGroup*> groups;
  if (options.run_type.empty()) {
    groups = sim::all_key_groups();
  } else {
    const sim::RunType* type = sim::find_run_type(options.run_type);
    if (type == nullptr) {
      std::string names;
      for (const sim::RunType& t : sim::run_types()) {
        names += fmt::format("{}\"{}\"", names.empty() ? "" : ", ", t.name);
      }
      throw core::InputError(
          "riley keys",
          fmt::format("unknown run type \"{}\"; expected one of {}", options.run_type, names));
    }
    groups = sim::key_groups(*type);
  }
  if (!options.group.empty()) {
    const auto it = std::find_if(groups.begin(), groups.end(),
                                 [&](const core::KeyGroup* g) { return g->name == options.group; });
    if (it == groups.end()) {
      throw core::InputError("--group", fmt::format("no key group \"{}\"", options.group));
    }
    groups = {*it};
    if (options.format != "json") {
      std::fputs(sim::group_markdown(**it).c_str(), stdout);
      return 0;
    }
  }
  const std::string text =
      options.format == "json" ? sim::keys_json(groups) : sim::keys_markdown(groups);
  std::fputs(text.c_str(), stdout);
  return 0;
}

}  // namespace riley::app
