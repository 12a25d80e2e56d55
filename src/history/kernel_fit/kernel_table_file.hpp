#pragma once
// Kernel-table files: the a_i and t̃_i of an exponential tail in TOML, as written by
// `riley kernel-fit --output FILE.toml` and shipped in data/kernel_tables/, usable in a case as
// [forces.history] coefficients = "file:FILE.toml".
//
//   a = [0.25, 0.26, …]          # weights a_i ≥ 0 (thesis Eq. 3.38)
//   t = [0.19, 0.53, …]          # t̃_i = t_i / t_w > 0, same length
//   bound_i1 = 4.848389e-03      # optional: I_1 (Eq. 3.41); checked against the coefficients
//   cost = "i1"                  # optional metadata: cost, exponentials, cost_value, cost_i2t,
//   exponentials = 10            #   max_weight, restarts, seed, generated_by
//
// Any other key is an error (a misspelt key must not pass silently).
#include <string>
#include <string_view>

#include "history/kernel_fit/kernel_fit.hpp"
#include "history/kernel_table.hpp"

namespace riley::history {

// Reads the file at `path` (relative to the working directory; the case reader resolves paths
// against the case file's directory before calling it). The table is named "file:<path>".
// Throws core::InputError (where = path or path:line:column) on a missing file, invalid TOML,
// missing/ill-formed arrays, non-positive t̃, negative a, an exponentials count that differs from
// the arrays, or a bound_i1 that differs from I_1 of the coefficients by more than 1e-4 relative.
KernelTable load_kernel_table_file(const std::string& path);

// The same from TOML text; `source` names it in errors and becomes the table name.
KernelTable parse_kernel_table_toml(std::string_view text, const std::string& source);

// What kernel-fit writes: the fit with its settings as metadata, every number with 17
// significant digits (exact round trip).
struct KernelTableFileInfo {
  int restarts = 0;
  unsigned long long seed = 0;
  double max_weight = 1.0;
  std::string generated_by;  // e.g. "riley kernel-fit 0.1.0 (abc1234)"
};
std::string kernel_table_toml(const KernelFit& fit, const KernelTableFileInfo& info);

}  // namespace riley::history
