#include "recovery/error_norms.hpp"

#include <algorithm>
#include <cmath>

namespace riley::recovery {

ErrorNorms relative_errors(std::span<const double> approximate, std::span<const double> exact,
                           int components, std::span<const double> nodal_volumes) {
  double error2 = 0.0, norm2 = 0.0, volume = 0.0, max_error2 = 0.0;
  for (std::size_t a = 0; a < nodal_volumes.size(); ++a) {
    double e = 0.0, f = 0.0;
    for (int c = 0; c < components; ++c) {
      const std::size_t k = components * a + c;
      e += (approximate[k] - exact[k]) * (approximate[k] - exact[k]);
      f += exact[k] * exact[k];
    }
    error2 += e * nodal_volumes[a];
    norm2 += f * nodal_volumes[a];
    volume += nodal_volumes[a];
    max_error2 = std::max(max_error2, e);
  }
  ErrorNorms norms;
  norms.e2 = std::sqrt(error2 / norm2);
  norms.e_max = std::sqrt(max_error2) / std::sqrt(norm2 / volume);
  return norms;
}

}  // namespace riley::recovery
