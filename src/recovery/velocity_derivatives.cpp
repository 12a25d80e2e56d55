#include "recovery/velocity_derivatives.hpp"

#include <stdexcept>

namespace riley::recovery {

void convective_term(std::span<const double> velocity, std::span<const double> gradient,
                     std::span<double> out) {
  const auto n = static_cast<std::ptrdiff_t>(velocity.size() / 3);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t a = 0; a < n; ++a) {
    const double* u = velocity.data() + 3 * a;
    const double* g = gradient.data() + 9 * a;
    for (int i = 0; i < 3; ++i)
      out[3 * a + i] = g[3 * i] * u[0] + g[3 * i + 1] * u[1] + g[3 * i + 2] * u[2];
  }
}

void vorticity(std::span<const double> gradient, std::span<double> out) {
  const auto n = static_cast<std::ptrdiff_t>(gradient.size() / 9);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t a = 0; a < n; ++a) {
    const double* g = gradient.data() + 9 * a;
    out[3 * a + 0] = g[3 * 2 + 1] - g[3 * 1 + 2];
    out[3 * a + 1] = g[3 * 0 + 2] - g[3 * 2 + 0];
    out[3 * a + 2] = g[3 * 1 + 0] - g[3 * 0 + 1];
  }
}

void material_derivative(std::span<const double> velocity,
                         std::span<const double> previous_velocity, double time_step,
                         std::span<const double> gradient, std::span<double> out) {
  if (!(time_step > 0.0))
    throw std::invalid_argument("material_derivative: the time step must be positive");
  convective_term(velocity, gradient, out);
  const auto count = static_cast<std::ptrdiff_t>(velocity.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t k = 0; k < count; ++k)
    out[k] += (velocity[k] - previous_velocity[k]) / time_step;
}

VelocityDerivatives recover_velocity_derivatives(Recovery& recovery,
                                                 std::span<const double> velocity,
                                                 bool with_laplacian,
                                                 std::optional<PreviousVelocity> previous) {
  const std::size_t n = velocity.size() / 3;
  VelocityDerivatives d;
  d.gradient.resize(9 * n);
  recovery.gradient(velocity, 3, d.gradient);
  d.convective.resize(3 * n);
  convective_term(velocity, d.gradient, d.convective);
  d.vorticity.resize(3 * n);
  vorticity(d.gradient, d.vorticity);
  if (with_laplacian) {
    d.laplacian.resize(3 * n);
    recovery.laplacian(velocity, d.gradient, 3, d.laplacian);
  }
  if (previous) {
    d.material.resize(3 * n);
    material_derivative(velocity, previous->velocity, previous->time_step, d.gradient, d.material);
  }
  return d;
}

}  // namespace riley::recovery
