#include "history/kernel_fit/shipped_kernel_tables.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

#include "history/kernel_fit/kernel_table_file.hpp"
#include "history/kernel_fit/shipped_kernel_tables_data.hpp"

namespace riley::history {
namespace {

struct SetName {
  std::string_view name;  // as selected in a case
  std::string_view cost;  // file prefix
};

constexpr std::array<SetName, 2> kSets{{{"riley_I1", "i1"}, {"riley_I2t", "i2t"}}};

const SetName* find_set(std::string_view name) {
  for (const SetName& set : kSets) {
    if (set.name == name) return &set;
  }
  return nullptr;
}

}  // namespace

std::vector<std::string> shipped_kernel_table_names() {
  std::vector<std::string> names;
  for (const SetName& set : kSets) {
    if (!shipped_kernel_table_sizes(set.name).empty()) names.emplace_back(set.name);
  }
  return names;
}

bool is_shipped_kernel_table(std::string_view name) {
  return find_set(name) != nullptr && !shipped_kernel_table_sizes(name).empty();
}

std::vector<int> shipped_kernel_table_sizes(std::string_view name) {
  const SetName* set = find_set(name);
  std::vector<int> sizes;
  if (set == nullptr) return sizes;
  for (const ShippedKernelTableText& entry : shipped_kernel_table_texts()) {
    if (entry.cost == set->cost) sizes.push_back(entry.exponentials);
  }
  std::sort(sizes.begin(), sizes.end());
  return sizes;
}

KernelTable shipped_kernel_table(std::string_view name, int exponentials) {
  const SetName* set = find_set(name);
  if (set != nullptr) {
    for (const ShippedKernelTableText& entry : shipped_kernel_table_texts()) {
      if (entry.cost == set->cost && entry.exponentials == exponentials) {
        KernelTable table =
            parse_kernel_table_toml(entry.text, std::string("data/kernel_tables/") + entry.file);
        table.name = std::string(name);
        return table;
      }
    }
  }
  const std::vector<int> sizes = shipped_kernel_table_sizes(name);
  std::string available;
  for (const int m : sizes) available += (available.empty() ? "" : ", ") + std::to_string(m);
  throw std::invalid_argument(
      "kernel table \"" + std::string(name) +
      "\" has no set with m = " + std::to_string(exponentials) +
      (available.empty() ? std::string(" (none shipped)") : " (shipped: m = " + available + ")"));
}

}  // namespace riley::history
