#pragma once
// Coefficients of the exponential tail kernel K_T(τ) = Σ a_i K_i(τ), K_i(τ) =
// √(e/t_i)·e^{−τ/(2t_i)}, t_i = t̃_i t_w (thesis Eq. 3.13–3.15, 3.38): tables F.1 (cost I_1) and F.2
// (cost I_2t), m = 1…10.
#include <string>
#include <string_view>
#include <vector>

namespace riley::history {

struct KernelTable {
  std::string name;                  // "I1", "I2t", or "file:<path>"
  std::vector<double> a;             // weights a_i
  std::vector<double> t_normalized;  // t̃_i = t_i / t_w
  std::size_t size() const { return a.size(); }
};

// Names of the built-in tables.
std::vector<std::string> kernel_table_names();
// The table `name` with `exponentials` terms; throws std::invalid_argument if there is none.
KernelTable kernel_table(std::string_view name, int exponentials);

}  // namespace riley::history
