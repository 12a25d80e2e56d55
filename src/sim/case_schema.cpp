#include "sim/case_schema.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "flows/flow_kind.hpp"
#include "io/run_keys.hpp"
#include "sim/cases/particle_case.hpp"

namespace riley::sim {

namespace {

std::vector<std::string> run_type_names() {
  std::vector<std::string> names;
  for (const RunType& t : run_types()) names.emplace_back(t.name);
  return names;
}

const core::ChoiceKey& simulation_type_key() {
  static const core::ChoiceKey key{"simulation.type", run_type_names(), "particles",
                                   "the run type: what is simulated and which keys it reads"};
  return key;
}

// Whether `group` declares `key`, or a key whose value is a table that holds it (the
// components of an expression table, {x = "…", y = "…"}).
bool declares(const core::KeyGroup& group, std::string_view key) {
  for (const core::KeySpec& spec : group.keys) {
    if (core::key_matches(spec.key, key)) return true;
    for (std::size_t dot = key.find('.'); dot != std::string_view::npos;
         dot = key.find('.', dot + 1)) {
      if (core::key_matches(spec.key, key.substr(0, dot))) return true;
    }
  }
  return false;
}

const core::KeySpec* find_spec(const core::KeyGroup& group, std::string_view key) {
  for (const core::KeySpec& spec : group.keys) {
    if (core::key_matches(spec.key, key)) return &spec;
  }
  return nullptr;
}

std::string quoted_names(const std::vector<std::string_view>& names) {
  std::string text;
  for (std::string_view n : names) text += fmt::format("{}\"{}\"", text.empty() ? "" : ", ", n);
  return text;
}

// Markdown cells: a '|' would end the cell, a '<' start an HTML tag.
std::string cell(std::string_view text) {
  std::string out;
  for (char ch : text) {
    if (ch == '|') {
      out += "\\|";
    } else if (ch == '<') {
      out += "&lt;";
    } else {
      out += ch;
    }
  }
  return out;
}

std::string json_string(std::string_view text) {
  std::string out = "\"";
  for (char ch : text) {
    switch (ch) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      default:
        out += ch;
    }
  }
  return out + "\"";
}

}  // namespace

const core::KeyGroup& run_key_group() {
  static const core::KeyGroup group{
      "run",
      "[simulation] and [output] directory",
      {simulation_type_key().spec(), io::output_directory_key().spec()}};
  return group;
}

const core::KeyGroup& time_key_group() {
  static const core::KeyGroup group{
      "time",
      "[time]",
      {io::time_start_key().spec(), io::time_end_key().spec(), io::time_step_key().spec()}};
  return group;
}

const core::KeyGroup& fluid_properties_key_group() {
  static const core::KeyGroup group{
      "fluid_properties",
      "[fluid]: density and viscosity",
      {io::fluid_density_key().spec(), io::fluid_viscosity_key().spec()}};
  return group;
}

const core::KeyGroup& analytic_flow_key_group() {
  static const core::KeyGroup group = [] {
    core::KeyGroup g{"analytic_flow",
                     "[fluid.flow]: the analytic flow; `type` selects it, the other keys are the "
                     "chosen flow's (their doc names the flow)",
                     {flow_type_key().spec()}};
    for (core::KeySpec& k : flows::flow_parameter_keys()) g.keys.push_back(std::move(k));
    return g;
  }();
  return group;
}

std::vector<const core::KeyGroup*> key_groups(const RunType& type) {
  std::vector<const core::KeyGroup*> groups{&run_key_group(), &time_key_group()};
  for (const core::KeyGroup* g : type.key_groups()) {
    if (std::find(groups.begin(), groups.end(), g) == groups.end()) groups.push_back(g);
  }
  if (std::find(groups.begin(), groups.end(), &fluid_properties_key_group()) == groups.end()) {
    groups.insert(groups.begin() + 2, &fluid_properties_key_group());
  }
  return groups;
}

std::vector<const core::KeyGroup*> all_key_groups() {
  std::vector<const core::KeyGroup*> all;
  for (const RunType& type : run_types()) {
    for (const core::KeyGroup* g : key_groups(type)) {
      if (std::find(all.begin(), all.end(), g) == all.end()) all.push_back(g);
    }
  }
  return all;
}

std::vector<std::string_view> run_types_of(const core::KeyGroup& group) {
  std::vector<std::string_view> names;
  for (const RunType& type : run_types()) {
    const auto groups = key_groups(type);
    if (std::find(groups.begin(), groups.end(), &group) != groups.end()) {
      names.push_back(type.name);
    }
  }
  return names;
}

void reject_unused_keys(const io::CaseFile& c, const RunType& type) {
  const std::vector<const core::KeyGroup*> own = key_groups(type);
  // Every key the run type asked for must be declared by it.
  for (const std::string& key : c.queried_keys()) {
    const bool declared =
        std::any_of(own.begin(), own.end(), [&](const auto* g) { return declares(*g, key); });
    if (!declared) {
      throw std::logic_error(fmt::format(
          "the run type \"{}\" read the case key '{}', which none of its key groups declares",
          type.name, key));
    }
  }
  c.reject_unknown_keys([&](std::string_view key) -> std::string {
    for (const core::KeyGroup* g : own) {
      if (const core::KeySpec* spec = find_spec(*g, key)) {
        return fmt::format("has no effect in this case ({})", spec->doc);
      }
    }
    std::vector<std::string_view> readers;
    for (const RunType& other : run_types()) {
      if (other.name == type.name) continue;
      for (const core::KeyGroup* g : key_groups(other)) {
        if (find_spec(*g, key) != nullptr) {
          readers.push_back(other.name);
          break;
        }
      }
    }
    if (readers.empty()) return "";
    return fmt::format(
        "has no effect in a [simulation] type = \"{}\" run: it is read by type = {} (see `riley "
        "keys {}`)",
        type.name, quoted_names(readers), type.name);
  });
}

std::string group_markdown(const core::KeyGroup& group) {
  std::string text =
      "| key | type | unit | default | values | meaning |\n|---|---|---|---|---|---|\n";
  for (const core::KeySpec& k : group.keys) {
    const std::string fallback =
        k.default_is_value ? fmt::format("`{}`", k.default_text) : cell(k.default_text);
    text += fmt::format("| `{}` | {} | {} | {} | {} | {} |\n", k.key, core::key_type_name(k.type),
                        cell(k.unit), fallback, cell(k.rule), cell(k.doc));
  }
  return text;
}

std::string keys_markdown(const std::vector<const core::KeyGroup*>& groups) {
  std::string text;
  for (const core::KeyGroup* g : groups) {
    text += fmt::format("## {}\n\nRun types: {}.\n\n", g->title, quoted_names(run_types_of(*g)));
    text += group_markdown(*g) + "\n";
  }
  return text;
}

std::string keys_json(const std::vector<const core::KeyGroup*>& groups) {
  std::string text = "[";
  bool first = true;
  for (const core::KeyGroup* g : groups) {
    std::string types;
    for (std::string_view t : run_types_of(*g)) {
      if (!types.empty()) types += ',';
      types += json_string(t);
    }
    for (const core::KeySpec& k : g->keys) {
      text += first ? "\n" : ",\n";
      first = false;
      text += fmt::format(
          "{{\"key\":{},\"type\":{},\"unit\":{},\"default\":{},\"rule\":{},\"doc\":{},"
          "\"group\":{},\"run_types\":[{}]}}",
          json_string(k.key), json_string(core::key_type_name(k.type)), json_string(k.unit),
          json_string(k.default_text), json_string(k.rule), json_string(k.doc),
          json_string(g->name), types);
    }
  }
  return text + "\n]\n";
}

}  // namespace riley::sim
