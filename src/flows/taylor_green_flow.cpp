#include "flows/taylor_green_flow.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "flows/flow_point.hpp"
#include "flows/four_vortex_cell.hpp"
#include "flows/parameter_checks.hpp"
#include "flows/simd_sincos.hpp"

namespace riley::flows {
namespace {

// frozen_3d: u = U (s_x c_y c_z, −c_x s_y c_z, 0), ∂u/∂t = 0; Δu = −3k² u; G u below.
[[gnu::always_inline]] inline PointValues frozen_taylor_green_3d(double velocity, double wavenumber,
                                                                 double x, double y, double z) {
  const SinCos ex = simd_sincos(wavenumber * x);
  const SinCos ey = simd_sincos(wavenumber * y);
  const double kz = wavenumber * z;
  const SinCos ez = simd_sincos(kz);
  const double uk = velocity * wavenumber;
  const double minus_three_k2 = -3.0 * wavenumber * wavenumber;
  PointValues p;
  p.u[0] = velocity * ex.sin * ey.cos * ez.cos;
  p.u[1] = -velocity * ex.cos * ey.sin * ez.cos;
  p.u[2] = 0.0;
  p.grad[0] = uk * ex.cos * ey.cos * ez.cos;
  p.grad[1] = -uk * ex.sin * ey.sin * ez.cos;
  p.grad[2] = -uk * ex.sin * ey.cos * ez.sin;
  p.grad[3] = uk * ex.sin * ey.sin * ez.cos;
  p.grad[4] = -uk * ex.cos * ey.cos * ez.cos;
  p.grad[5] = uk * ex.cos * ey.sin * ez.sin;
  p.grad[6] = 0.0;
  p.grad[7] = 0.0;
  p.grad[8] = 0.0;
  // (u·∇)u = U² k cos²kz (s_x c_x, s_y c_y, 0)
  const double u2k_cz2 = velocity * uk * ez.cos * ez.cos;
  p.dudt[0] = p.dudt[1] = p.dudt[2] = 0.0;
  p.du_dt[0] = u2k_cz2 * ex.sin * ex.cos;
  p.du_dt[1] = u2k_cz2 * ey.sin * ey.cos;
  p.du_dt[2] = 0.0;
  for (int c = 0; c < 3; ++c) {
    p.lap[c] = minus_three_k2 * p.u[c];
    p.dlap_dt[c] = minus_three_k2 * p.du_dt[c];
  }
  return p;
}

}  // namespace

TaylorGreenFlow::TaylorGreenFlow(const TaylorGreenParameters& parameters)
    : parameters_(parameters) {
  detail::require_positive(parameters.velocity, "taylor_green", "U (velocity)");
  detail::require_positive(parameters.wavenumber, "taylor_green", "k (wavenumber)");
  detail::require_non_negative(parameters.kinematic_viscosity, "taylor_green",
                               "ν (kinematic viscosity)");
}

double TaylorGreenFlow::decay(double t) const {
  const double k = parameters_.wavenumber;
  return std::exp(-2.0 * parameters_.kinematic_viscosity * k * k * t);
}

FlowSample TaylorGreenFlow::sample(const Vec3& x, double t) const {
  const auto& p = parameters_;
  if (p.form == TaylorGreenForm::frozen_3d) {
    return to_sample(frozen_taylor_green_3d(p.velocity, p.wavenumber, x(0), x(1), x(2)));
  }
  const double amplitude = p.velocity * decay(t);
  const double rate = -2.0 * p.kinematic_viscosity * p.wavenumber * p.wavenumber * amplitude;
  return to_sample(detail::four_vortex_cell(amplitude, rate, p.wavenumber, x(0), x(1)));
}

void TaylorGreenFlow::sample_block(std::size_t count, const double* x, const double* y,
                                   const double* z, double t, const FlowNeeds& needs,
                                   FlowBlock& out) const {
  const double velocity = parameters_.velocity;
  const double k = parameters_.wavenumber;
  if (parameters_.form == TaylorGreenForm::frozen_3d) {
    evaluate_block(count, x, y, z, needs, out, [=](double px, double py, double pz) {
      return frozen_taylor_green_3d(velocity, k, px, py, pz);
    });
    return;
  }
  const double amplitude = velocity * decay(t);
  const double rate = -2.0 * parameters_.kinematic_viscosity * k * k * amplitude;
  evaluate_block(count, x, y, z, needs, out, [=](double px, double py, double) {
    return detail::four_vortex_cell(amplitude, rate, k, px, py);
  });
}

double TaylorGreenFlow::kinematic_pressure(const Vec3& x, double t) const {
  if (parameters_.form != TaylorGreenForm::decaying_2d) {
    throw std::logic_error("taylor_green frozen_3d is not a Navier–Stokes solution: no pressure");
  }
  const double k = parameters_.wavenumber;
  const double amplitude = parameters_.velocity * decay(t);
  return 0.25 * amplitude * amplitude * (std::cos(2.0 * k * x(0)) + std::cos(2.0 * k * x(1)));
}

Periodicity TaylorGreenFlow::periodicity() const {
  const double side = 2.0 * std::numbers::pi / parameters_.wavenumber;
  const double z_side = parameters_.form == TaylorGreenForm::frozen_3d ? side : 0.0;
  return {Vec3::Zero(), Vec3(side, side, z_side)};
}

FlowScales TaylorGreenFlow::scales() const {
  const double velocity = parameters_.velocity;
  const double length = 1.0 / parameters_.wavenumber;
  return {velocity, length, length / velocity};
}

namespace {
const TaylorGreenParameters kDefaults{};
const core::ChoiceKey form_key{
    "fluid.flow.form", core::names_of(taylor_green_forms.names),
    std::string(taylor_green_forms.name(kDefaults.form)),
    "(taylor_green) \"decaying_2d\" (exact Navier–Stokes solution, decays with the fluid "
    "viscosity) or \"frozen_3d\""};
const core::NumberKey velocity_key{"fluid.flow.velocity_scale", kDefaults.velocity,
                                   core::NumberRule::positive(), "m/s", "(taylor_green) U"};
const core::NumberKey wavenumber_key{"fluid.flow.wavenumber", kDefaults.wavenumber,
                                     core::NumberRule::positive(), "1/m",
                                     "(taylor_green) k; periodic box of side 2π/k"};
}  // namespace

std::vector<core::KeySpec> TaylorGreenParameters::keys() {
  return {form_key.spec(), velocity_key.spec(), wavenumber_key.spec()};
}

TaylorGreenParameters TaylorGreenParameters::read(core::CaseReader& c, const FlowContext& context) {
  TaylorGreenParameters p;
  p.form = c.get(form_key, taylor_green_forms);
  p.velocity = c.get(velocity_key);
  p.wavenumber = c.get(wavenumber_key);
  p.kinematic_viscosity = context.kinematic_viscosity;
  return p;
}

}  // namespace riley::flows
