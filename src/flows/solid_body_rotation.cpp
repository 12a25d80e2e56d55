#include "flows/solid_body_rotation.hpp"

#include <Eigen/Geometry>

#include "flows/flow_point.hpp"
#include "flows/parameter_checks.hpp"

namespace riley::flows {
namespace {

[[gnu::always_inline]] inline PointValues rotation_point(double wx, double wy, double wz, double rx,
                                                         double ry, double rz) {
  PointValues p = zero_point_values();
  // u = Ω × r
  p.u[0] = wy * rz - wz * ry;
  p.u[1] = wz * rx - wx * rz;
  p.u[2] = wx * ry - wy * rx;
  // G = [Ω]× = [[0, −Ωz, Ωy], [Ωz, 0, −Ωx], [−Ωy, Ωx, 0]]
  p.grad[1] = -wz;
  p.grad[2] = wy;
  p.grad[3] = wz;
  p.grad[5] = -wx;
  p.grad[6] = -wy;
  p.grad[7] = wx;
  // Du/Dt = G u = Ω × u
  p.du_dt[0] = wy * p.u[2] - wz * p.u[1];
  p.du_dt[1] = wz * p.u[0] - wx * p.u[2];
  p.du_dt[2] = wx * p.u[1] - wy * p.u[0];
  return p;
}

}  // namespace

SolidBodyRotation::SolidBodyRotation(const SolidBodyRotationParameters& parameters)
    : parameters_(parameters) {
  detail::require_finite(parameters.angular_velocity, "solid_body_rotation", "angular velocity");
  detail::require_positive(parameters.angular_velocity.norm(), "solid_body_rotation",
                           "|angular velocity|");
  detail::require_finite(parameters.axis_point, "solid_body_rotation", "axis point");
  detail::require_positive(parameters.length_scale, "solid_body_rotation", "length scale");
}

FlowSample SolidBodyRotation::sample(const Vec3& x, double) const {
  const Vec3& w = parameters_.angular_velocity;
  const Vec3 r = x - parameters_.axis_point;
  return to_sample(rotation_point(w(0), w(1), w(2), r(0), r(1), r(2)));
}

void SolidBodyRotation::sample_block(std::size_t count, const double* x, const double* y,
                                     const double* z, double, const FlowNeeds& needs,
                                     FlowBlock& out) const {
  const Vec3 w = parameters_.angular_velocity;
  const Vec3 c = parameters_.axis_point;
  evaluate_block(count, x, y, z, needs, out, [=](double px, double py, double pz) {
    return rotation_point(w(0), w(1), w(2), px - c(0), py - c(1), pz - c(2));
  });
}

double SolidBodyRotation::kinematic_pressure(const Vec3& x, double) const {
  return 0.5 * parameters_.angular_velocity.cross(x - parameters_.axis_point).squaredNorm();
}

FlowScales SolidBodyRotation::scales() const {
  const double rate = parameters_.angular_velocity.norm();
  return {rate * parameters_.length_scale, parameters_.length_scale, 1.0 / rate};
}

namespace {
const SolidBodyRotationParameters kDefaults{};
const core::VectorKey angular_velocity_key{"fluid.flow.angular_velocity",
                                           kDefaults.angular_velocity, core::NumberRule::any(),
                                           "rad/s", "(solid_body_rotation) Ω; u = Ω × (x − c)"};
const core::VectorKey center_key{"fluid.flow.center", kDefaults.axis_point, core::NumberRule::any(),
                                 "m", "(solid_body_rotation) c, a point on the axis"};
const core::NumberKey length_key{"fluid.flow.length_scale", kDefaults.length_scale,
                                 core::NumberRule::positive(), "m",
                                 "(solid_body_rotation) L (U = |Ω| L)"};
}  // namespace

std::vector<core::KeySpec> SolidBodyRotationParameters::keys() {
  return {angular_velocity_key.spec(), center_key.spec(), length_key.spec()};
}

SolidBodyRotationParameters SolidBodyRotationParameters::read(core::CaseReader& c,
                                                              const FlowContext&) {
  SolidBodyRotationParameters p;
  p.angular_velocity = c.get(angular_velocity_key);
  p.axis_point = c.get(center_key);
  p.length_scale = c.get(length_key);
  return p;
}

}  // namespace riley::flows
