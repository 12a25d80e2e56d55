#include "flows/abc_flow.hpp"

#include <cmath>
#include <numbers>

#include "flows/flow_point.hpp"
#include "flows/parameter_checks.hpp"
#include "flows/simd_sincos.hpp"

namespace riley::flows {
namespace {

// Amplitudes already multiplied by F(t); `decay_rate` = Ḟ/F (0 or −νk²).
[[gnu::always_inline]] inline PointValues abc_point(double a, double b, double c, double k,
                                                    double decay_rate, double x, double y,
                                                    double z) {
  const SinCos ex = simd_sincos(k * x);
  const SinCos ey = simd_sincos(k * y);
  const SinCos ez = simd_sincos(k * z);
  const double minus_k2 = -k * k;
  PointValues p;
  p.u[0] = a * ez.sin + c * ey.cos;
  p.u[1] = b * ex.sin + a * ez.cos;
  p.u[2] = c * ey.sin + b * ex.cos;
  // G = k [[0, −C s_y, A c_z], [B c_x, 0, −A s_z], [−B s_x, C c_y, 0]]
  p.grad[0] = 0.0;
  p.grad[1] = -k * c * ey.sin;
  p.grad[2] = k * a * ez.cos;
  p.grad[3] = k * b * ex.cos;
  p.grad[4] = 0.0;
  p.grad[5] = -k * a * ez.sin;
  p.grad[6] = -k * b * ex.sin;
  p.grad[7] = k * c * ey.cos;
  p.grad[8] = 0.0;
  for (int i = 0; i < 3; ++i) {
    p.dudt[i] = decay_rate * p.u[i];
    p.du_dt[i] = p.dudt[i] + p.grad[3 * i] * p.u[0] + p.grad[3 * i + 1] * p.u[1] +
                 p.grad[3 * i + 2] * p.u[2];
    p.lap[i] = minus_k2 * p.u[i];
    p.dlap_dt[i] = minus_k2 * p.du_dt[i];
  }
  return p;
}

}  // namespace

AbcFlow::AbcFlow(const AbcFlowParameters& parameters) : parameters_(parameters) {
  detail::require_finite(parameters.a, "abc", "A");
  detail::require_finite(parameters.b, "abc", "B");
  detail::require_finite(parameters.c, "abc", "C");
  detail::require_positive(std::sqrt(parameters.a * parameters.a + parameters.b * parameters.b +
                                     parameters.c * parameters.c),
                           "abc", "√(A² + B² + C²)");
  detail::require_positive(parameters.wavenumber, "abc", "k (wavenumber)");
  detail::require_non_negative(parameters.kinematic_viscosity, "abc", "ν (kinematic viscosity)");
}

double AbcFlow::decay(double t) const {
  if (!parameters_.decaying) return 1.0;
  const double k = parameters_.wavenumber;
  return std::exp(-parameters_.kinematic_viscosity * k * k * t);
}

FlowSample AbcFlow::sample(const Vec3& x, double t) const {
  const auto& p = parameters_;
  const double f = decay(t);
  const double rate = p.decaying ? -p.kinematic_viscosity * p.wavenumber * p.wavenumber : 0.0;
  return to_sample(abc_point(f * p.a, f * p.b, f * p.c, p.wavenumber, rate, x(0), x(1), x(2)));
}

void AbcFlow::sample_block(std::size_t count, const double* x, const double* y, const double* z,
                           double t, const FlowNeeds& needs, FlowBlock& out) const {
  const auto& p = parameters_;
  const double f = decay(t);
  const double a = f * p.a, b = f * p.b, c = f * p.c, k = p.wavenumber;
  const double rate = p.decaying ? -p.kinematic_viscosity * k * k : 0.0;
  evaluate_block(count, x, y, z, needs, out, [=](double px, double py, double pz) {
    return abc_point(a, b, c, k, rate, px, py, pz);
  });
}

double AbcFlow::kinematic_pressure(const Vec3& x, double t) const {
  return -0.5 * sample(x, t).velocity.squaredNorm();
}

Periodicity AbcFlow::periodicity() const {
  const double side = 2.0 * std::numbers::pi / parameters_.wavenumber;
  return {Vec3::Zero(), Vec3::Constant(side)};
}

FlowScales AbcFlow::scales() const {
  const auto& p = parameters_;
  const double velocity = std::sqrt(p.a * p.a + p.b * p.b + p.c * p.c);
  const double length = 1.0 / p.wavenumber;
  return {velocity, length, length / velocity};
}

namespace {
const AbcFlowParameters kDefaults{};
const core::NumberKey a_key{"fluid.flow.a", kDefaults.a, core::NumberRule::any(), "m/s",
                            "(abc) A of the Arnold–Beltrami–Childress flow"};
const core::NumberKey b_key{"fluid.flow.b", kDefaults.b, core::NumberRule::any(), "m/s", "(abc) B"};
const core::NumberKey c_key{"fluid.flow.c", kDefaults.c, core::NumberRule::any(), "m/s", "(abc) C"};
const core::NumberKey wavenumber_key{"fluid.flow.wavenumber", kDefaults.wavenumber,
                                     core::NumberRule::positive(), "1/m",
                                     "(abc) k; periodic box of side 2π/k"};
const core::FlagKey decaying_key{
    "fluid.flow.decaying", kDefaults.decaying,
    "(abc) multiply by e^{−νk²t} (then an exact Navier–Stokes solution)"};
}  // namespace

std::vector<core::KeySpec> AbcFlowParameters::keys() {
  return {a_key.spec(), b_key.spec(), c_key.spec(), wavenumber_key.spec(), decaying_key.spec()};
}

AbcFlowParameters AbcFlowParameters::read(core::CaseReader& c, const FlowContext& context) {
  AbcFlowParameters p;
  p.a = c.get(a_key);
  p.b = c.get(b_key);
  p.c = c.get(c_key);
  p.wavenumber = c.get(wavenumber_key);
  p.decaying = c.get(decaying_key);
  p.kinematic_viscosity = context.kinematic_viscosity;
  return p;
}

}  // namespace riley::flows
