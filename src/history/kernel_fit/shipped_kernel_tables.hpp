#pragma once
// The fitted tables shipped with Riley (data/kernel_tables/<cost>_m<MM>.toml, produced by
// data/kernel_tables/regenerate.sh with `riley kernel-fit`), compiled into the library so that
// no data path is needed at run time. history::kernel_table(name, m) serves them:
//   "riley_I1"  — minimizers of I_1 (thesis Eq. 3.41), files i1_m01 … i1_m20;
//   "riley_I2t" — minimizers of I_2t (Eq. 3.45), files i2t_m01 … i2t_m20.
#include <string>
#include <string_view>
#include <vector>

#include "history/kernel_table.hpp"

namespace riley::history {

// The set names that have at least one shipped file, e.g. {"riley_I1", "riley_I2t"}.
std::vector<std::string> shipped_kernel_table_names();

bool is_shipped_kernel_table(std::string_view name);

// The exponential counts m available for `name`, ascending (empty if none).
std::vector<int> shipped_kernel_table_sizes(std::string_view name);

// The table `name` with m exponentials, parsed (and checked) from its embedded file; throws
// std::invalid_argument if there is none.
KernelTable shipped_kernel_table(std::string_view name, int exponentials);

}  // namespace riley::history
