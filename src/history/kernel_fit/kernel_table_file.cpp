#include "history/kernel_fit/kernel_table_file.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/error.hpp"
#include "history/kernel_error.hpp"

namespace riley::history {
namespace {

using core::InputError;

constexpr std::array<std::string_view, 11> kKnownKeys{
    "a",        "t",          "bound_i1", "cost", "exponentials", "cost_value",
    "cost_i2t", "max_weight", "restarts", "seed", "generated_by"};

std::string position(const std::string& source, const toml::node& node) {
  const toml::source_position& begin = node.source().begin;
  return begin.line > 0 ? fmt::format("{}:{}:{}", source, begin.line, begin.column) : source;
}

std::vector<double> number_array(const toml::table& root, std::string_view key,
                                 const std::string& source) {
  const toml::node* node = root.get(key);
  if (node == nullptr) {
    throw InputError(source, fmt::format("missing array `{}` (the {} of the tail kernel)", key,
                                         key == "a" ? "weights a_i" : "times t̃_i = t_i / t_w"));
  }
  const toml::array* array = node->as_array();
  if (array == nullptr || array->empty()) {
    throw InputError(position(source, *node),
                     fmt::format("`{}` must be a non-empty array of numbers", key));
  }
  std::vector<double> values;
  for (const toml::node& element : *array) {
    const std::optional<double> value = element.value<double>();
    if (!value || !element.is_number() || !std::isfinite(*value)) {
      throw InputError(position(source, element),
                       fmt::format("`{}` must contain finite numbers", key));
    }
    values.push_back(*value);
  }
  return values;
}

}  // namespace

KernelTable parse_kernel_table_toml(std::string_view text, const std::string& source) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    const toml::source_position& begin = e.source().begin;
    throw InputError(fmt::format("{}:{}:{}", source, begin.line, begin.column),
                     fmt::format("not valid TOML: {}", e.description()));
  }
  for (const auto& [key, node] : root) {
    bool known = false;
    for (const std::string_view k : kKnownKeys) known = known || key.str() == k;
    if (!known) {
      throw InputError(
          position(source, node),
          fmt::format("unknown key `{}` in a kernel table (expected a, t and optionally "
                      "bound_i1, cost, exponentials, cost_value, cost_i2t, max_weight, "
                      "restarts, seed, generated_by)",
                      key.str()));
    }
  }
  KernelTable table;
  table.name = source;
  table.a = number_array(root, "a", source);
  table.t_normalized = number_array(root, "t", source);
  if (table.a.size() != table.t_normalized.size()) {
    throw InputError(source, fmt::format("`a` has {} weights but `t` has {} times", table.a.size(),
                                         table.t_normalized.size()));
  }
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (table.a[i] < 0.0) {
      throw InputError(position(source, *root["a"].as_array()->get(i)),
                       "every weight a_i must be ≥ 0 (thesis Eq. 3.42)");
    }
    if (!(table.t_normalized[i] > 0.0)) {
      throw InputError(position(source, *root["t"].as_array()->get(i)),
                       "every time t̃_i must be > 0 (thesis Eq. 3.42)");
    }
  }
  if (const toml::node* node = root.get("exponentials")) {
    const std::optional<long long> count = node->value<long long>();
    if (!node->is_integer() || !count || *count != static_cast<long long>(table.size())) {
      throw InputError(position(source, *node),
                       fmt::format("`exponentials` must be the integer {} (the length of a and t)",
                                   table.size()));
    }
  }
  if (const toml::node* node = root.get("bound_i1")) {
    const std::optional<double> stated = node->value<double>();
    if (!node->is_number() || !stated) {
      throw InputError(position(source, *node), "`bound_i1` must be a number");
    }
    const double computed = i1_bound(table).value;
    if (!(std::abs(*stated - computed) <= 1e-4 * computed)) {
      throw InputError(position(source, *node),
                       fmt::format("bound_i1 = {:.6e}, but the coefficients give I_1 = {:.6e} "
                                   "(thesis Eq. 3.41): the file is inconsistent",
                                   *stated, computed));
    }
  }
  return table;
}

KernelTable load_kernel_table_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the kernel-table file");
  std::ostringstream text;
  text << in.rdbuf();
  KernelTable table = parse_kernel_table_toml(text.str(), path);
  table.name = "file:" + path;
  return table;
}

std::string kernel_table_toml(const KernelFit& fit, const KernelTableFileInfo& info) {
  const std::size_t m = fit.table.size();
  std::string out;
  out += "# Exponential tail of the Boussinesq-Basset kernel (thesis Sec. 3.3.2, Eq. 3.38):\n";
  out += "#   K_T(tau) = sum_i a_i sqrt(e / t_i) exp(-tau / (2 t_i)),  t_i = t[i] * t_w.\n";
  out +=
      fmt::format("# Minimizes the {} cost subject to 0 <= a_i <= {:.17g}, t_i > 0 (Eq. 3.42).\n",
                  kernel_fit_cost_name(fit.cost), info.max_weight);
  out += "# Use in a case: [forces.history] coefficients = \"file:<this file>\".\n";
  if (!info.generated_by.empty()) out += fmt::format("generated_by = \"{}\"\n", info.generated_by);
  out += fmt::format("cost = \"{}\"\n", kernel_fit_cost_name(fit.cost));
  out += fmt::format("exponentials = {}\n", m);
  out += fmt::format("max_weight = {:.17g}\n", info.max_weight);
  out += fmt::format("restarts = {}\n", info.restarts);
  out += fmt::format("seed = {}\n", info.seed);
  out += fmt::format("cost_value = {:.17g}\n", fit.cost_value);
  out += fmt::format("cost_i2t = {:.17g}\n", fit.cost_i2t);
  out += fmt::format("bound_i1 = {:.17g}\n", fit.bound_i1);
  auto array = [&](std::string_view key, const std::vector<double>& values) {
    out += fmt::format("{} = [\n", key);
    for (const double v : values) out += fmt::format("  {:.17g},\n", v);
    out += "]\n";
  };
  array("a", fit.table.a);
  array("t", fit.table.t_normalized);
  return out;
}

}  // namespace riley::history
