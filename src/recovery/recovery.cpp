#include "recovery/recovery.hpp"

#include <fmt/format.h>

#include <vector>

#include "recovery/ffc_recovery.hpp"
#include "recovery/l2_recovery.hpp"
#include "recovery/ppr_recovery.hpp"
#include "recovery/standard_recovery.hpp"

namespace riley::recovery {

void Recovery::laplacian(std::span<const double>, std::span<const double> gradient, int components,
                         std::span<double> out) {
  // Δu_c = Σ_j ∂_j (∂_j u_c): recover the gradient of the 3·components gradient fields, trace.
  const Index n = mesh_.node_count();
  std::vector<double> second(9 * static_cast<std::size_t>(components) * n);
  this->gradient(gradient, 3 * components, second);
#pragma omp parallel for schedule(static)
  for (Index a = 0; a < n; ++a) {
    for (int c = 0; c < components; ++c) {
      double trace = 0.0;
      for (int j = 0; j < 3; ++j)
        trace += second[3 * (3 * (static_cast<std::size_t>(components) * a + c) + j) + j];
      out[static_cast<std::size_t>(components) * a + c] = trace;
    }
  }
}

std::string RecoveryReport::summary() const {
  std::string text = fmt::format("recovery \"{}\" on {} nodes, {:.1f} MB", to_string(method), nodes,
                                 static_cast<double>(memory_bytes) / 1e6);
  if (method == Method::ppr) {
    text += fmt::format("; clouds: mean {:.1f} nodes, max {}; fallback to standard at {} node(s)",
                        mean_cloud_size, max_cloud_size, fallback_nodes);
  }
  if (method == Method::l2 || method == Method::ffc) {
    text += fmt::format("; {} CG solve(s), at most {} iterations, residual ≤ {:.1e}", solves,
                        max_iterations, max_relative_residual);
  }
  return text;
}

std::unique_ptr<Recovery> make_recovery(Method method, const mesh::Mesh& mesh,
                                        const RecoveryOptions& options) {
  switch (method) {
    case Method::standard:
      return std::make_unique<StandardRecovery>(mesh);
    case Method::l2:
      return std::make_unique<L2Recovery>(mesh, options.solver);
    case Method::ppr:
      return std::make_unique<PprRecovery>(mesh, options.ppr);
    case Method::ffc:
      return std::make_unique<FfcRecovery>(mesh, options.ffc, options.solver);
  }
  return nullptr;
}

}  // namespace riley::recovery
