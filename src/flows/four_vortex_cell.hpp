#pragma once
// The doubly periodic array of counter-rotating vortices shared by the cellular flow (thesis
// Eq. 3.73, corrected) and the 2D Taylor–Green vortex:
//
//   ψ = (a(t)/k) sin(k x) sin(k y),   u = ∂ψ/∂y,  v = −∂ψ/∂x,
//   u = a(t) (sin kx cos ky, −cos kx sin ky, 0).
//
// Exact derivatives (s_x = sin kx, c_x = cos kx, ...):
//   G = a k [[c_x c_y, −s_x s_y, 0], [s_x s_y, −c_x c_y, 0], [0, 0, 0]]   (trace 0)
//   ∂u/∂t = ȧ (s_x c_y, −c_x s_y, 0)
//   (u·∇)u = G u = a² k (s_x c_x, s_y c_y, 0)
//   Δu = −2k² u  (each component is an eigenfunction of the Laplacian), so
//   D(Δu)/Dt = −2k² Du/Dt.
#include "flows/flow_point.hpp"
#include "flows/simd_sincos.hpp"

namespace riley::flows::detail {

[[gnu::always_inline]] inline PointValues four_vortex_cell(double amplitude, double amplitude_rate,
                                                           double wavenumber, double x, double y) {
  const SinCos ex = simd_sincos(wavenumber * x);
  const SinCos ey = simd_sincos(wavenumber * y);
  const double ak = amplitude * wavenumber;
  const double shape_x = ex.sin * ey.cos;
  const double shape_y = -ex.cos * ey.sin;
  const double minus_two_k2 = -2.0 * wavenumber * wavenumber;
  PointValues p;
  p.u[0] = amplitude * shape_x;
  p.u[1] = amplitude * shape_y;
  p.u[2] = 0.0;
  p.grad[0] = ak * ex.cos * ey.cos;
  p.grad[1] = -ak * ex.sin * ey.sin;
  p.grad[2] = 0.0;
  p.grad[3] = ak * ex.sin * ey.sin;
  p.grad[4] = -ak * ex.cos * ey.cos;
  p.grad[5] = 0.0;
  p.grad[6] = 0.0;
  p.grad[7] = 0.0;
  p.grad[8] = 0.0;
  p.dudt[0] = amplitude_rate * shape_x;
  p.dudt[1] = amplitude_rate * shape_y;
  p.dudt[2] = 0.0;
  const double a2k = amplitude * ak;
  p.du_dt[0] = p.dudt[0] + a2k * ex.sin * ex.cos;
  p.du_dt[1] = p.dudt[1] + a2k * ey.sin * ey.cos;
  p.du_dt[2] = 0.0;
  for (int c = 0; c < 3; ++c) {
    p.lap[c] = minus_two_k2 * p.u[c];
    p.dlap_dt[c] = minus_two_k2 * p.du_dt[c];
  }
  return p;
}

}  // namespace riley::flows::detail
