#pragma once
// The history-force kernels by name (forces.history.kernel = "basset"): the registry, one line
// per kernel. A kernel is a struct in its own file that declares
//   static constexpr HistoryKernelInfo info{"name", "one-line doc"};
// and the quadrature it needs (the window weights and the tail's exponentials, thesis Ch. 3).
// Today the window + tail quadrature of this module is the Basset kernel's; finite-Re kernels
// (Mei & Adrian 1992, Dorgan & Loth 2007) join the list with their own weights.
#include <string_view>

#include "core/model_registry.hpp"

namespace riley::history {

struct HistoryKernelInfo {
  std::string_view name;  // in case files
  std::string_view doc;   // one line (`riley check` names the kernel in its report)
};

// The Boussinesq–Basset kernel K_B(s) = s^(−1/2) (thesis Eq. 2.1, Ch. 3): creeping flow,
// Re_p ≪ 1 and an unsteady Reynolds number ≪ 1.
struct BassetKernel {
  static constexpr HistoryKernelInfo info{
      "basset", "Boussinesq–Basset K_B(s) = s^(−1/2): creeping flow, Re_p ≪ 1 (thesis Ch. 3)"};
};

using HistoryKernels = core::ModelList<BassetKernel>;  // the default first
using HistoryKernel = core::ModelId<HistoryKernels>;

inline const HistoryKernelInfo& history_kernel_info(HistoryKernel kernel) {
  return kernel.visit([](auto model) -> const HistoryKernelInfo& { return decltype(model)::info; });
}

}  // namespace riley::history
