// The default block evaluation: one virtual sample() per point. Flows with a vectorizable
// kernel override sample_block() (see flow_point.hpp).
#include "flows/flow_field.hpp"

#include <stdexcept>

namespace riley::flows {

void FlowField::sample_block(std::size_t count, const double* x, const double* y, const double* z,
                             double t, const FlowNeeds& needs, FlowBlock& out) const {
  if (count > FlowBlock::capacity) {
    throw std::length_error("FlowField::sample_block: more points than FlowBlock::capacity");
  }
  for (std::size_t i = 0; i < count; ++i) {
    const FlowSample s = sample(Vec3(x[i], y[i], z[i]), t);
    for (int c = 0; c < 3; ++c) {
      out.u[c][i] = s.velocity(c);
      out.dudt[c][i] = s.time_derivative(c);
      out.du_dt[c][i] = s.material_derivative(c);
      if (needs.laplacian) {
        out.lap[c][i] = s.laplacian(c);
        out.dlap_dt[c][i] = s.laplacian_material_derivative(c);
      }
      if (needs.gradient) {
        for (int j = 0; j < 3; ++j) out.grad[3 * c + j][i] = s.gradient(c, j);
      }
    }
  }
}

void FlowField::sample_block_hosted(std::size_t count, const double* x, const double* y,
                                    const double* z, double t, const FlowNeeds& needs,
                                    FlowBlock& out, const PointHosts&) const {
  sample_block(count, x, y, z, t, needs, out);
}

}  // namespace riley::flows
