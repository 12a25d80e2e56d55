#pragma once
// Shared machinery of the analytic flows: one point's values as plain doubles, and the block
// loop that evaluates a flow's point kernel under `#pragma omp simd` and stores only what the
// caller needs. A flow writes its formulas once, as an inline kernel
//     PointValues kernel(double x, double y, double z)
// (time-dependent amplitudes are captured by the kernel), and gets both sample() and a
// vectorized sample_block() from it.
#include <cstddef>
#include <stdexcept>

#include "flows/flow_field.hpp"

namespace riley::flows {

// Everything FlowSample holds, as plain arrays (vectorizes; FlowSample's Eigen members are for
// the scalar interface).
struct PointValues {
  double u[3];
  double grad[9];  // G(i, j) = ∂u_i/∂x_j at 3 i + j
  double dudt[3];
  double du_dt[3];
  double lap[3];
  double dlap_dt[3];
};

// All values zero, written member by member (an aggregate `PointValues{}` becomes a memset that
// stops the block loop from vectorizing).
[[gnu::always_inline]] inline PointValues zero_point_values() {
  PointValues p;
  for (int c = 0; c < 3; ++c) p.u[c] = p.dudt[c] = p.du_dt[c] = p.lap[c] = p.dlap_dt[c] = 0.0;
  for (int c = 0; c < 9; ++c) p.grad[c] = 0.0;
  return p;
}

inline FlowSample to_sample(const PointValues& p) {
  FlowSample s;
  for (int i = 0; i < 3; ++i) {
    s.velocity(i) = p.u[i];
    s.time_derivative(i) = p.dudt[i];
    s.material_derivative(i) = p.du_dt[i];
    s.laplacian(i) = p.lap[i];
    s.laplacian_material_derivative(i) = p.dlap_dt[i];
    for (int j = 0; j < 3; ++j) s.gradient(i, j) = p.grad[3 * i + j];
  }
  return s;
}

namespace point_detail {

// flatten: the kernel (a lambda) must be inlined for the loop to vectorize.
template <bool Gradient, bool Laplacian, class Kernel>
[[gnu::flatten]] void block_loop(std::size_t count, const double* __restrict x,
                                 const double* __restrict y, const double* __restrict z,
                                 FlowBlock& __restrict out, const Kernel& kernel) {
#pragma omp simd
  for (std::size_t i = 0; i < count; ++i) {
    const PointValues p = kernel(x[i], y[i], z[i]);
    for (int c = 0; c < 3; ++c) {
      out.u[c][i] = p.u[c];
      out.dudt[c][i] = p.dudt[c];
      out.du_dt[c][i] = p.du_dt[c];
    }
    if constexpr (Gradient) {
      for (int c = 0; c < 9; ++c) out.grad[c][i] = p.grad[c];
    }
    if constexpr (Laplacian) {
      for (int c = 0; c < 3; ++c) {
        out.lap[c][i] = p.lap[c];
        out.dlap_dt[c][i] = p.dlap_dt[c];
      }
    }
  }
}

}  // namespace point_detail

// Evaluates `kernel` at count ≤ FlowBlock::capacity points and fills `out` as FlowNeeds asks
// (velocity, ∂u/∂t and Du/Dt always; the gradient and the Laplacian terms on request).
template <class Kernel>
void evaluate_block(std::size_t count, const double* x, const double* y, const double* z,
                    const FlowNeeds& needs, FlowBlock& out, const Kernel& kernel) {
  using point_detail::block_loop;
  if (count > FlowBlock::capacity) {
    throw std::length_error("sample_block: more points than FlowBlock::capacity");
  }
  if (needs.gradient && needs.laplacian) {
    block_loop<true, true>(count, x, y, z, out, kernel);
  } else if (needs.gradient) {
    block_loop<true, false>(count, x, y, z, out, kernel);
  } else if (needs.laplacian) {
    block_loop<false, true>(count, x, y, z, out, kernel);
  } else {
    block_loop<false, false>(count, x, y, z, out, kernel);
  }
}

}  // namespace riley::flows
