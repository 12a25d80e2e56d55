#include "coupling/backward_coupling.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/error.hpp"
#include "core/sphere.hpp"

namespace riley::coupling {

namespace {

const BackwardCouplingSettings& checked(const BackwardCouplingSettings& settings) {
  const double floor = settings.fluid_fraction_floor;
  if (!(floor > 0 && floor < 1)) {
    throw core::InputError("coupling.fluid_fraction_floor",
                           fmt::format("the fluid fraction floor must be in (0, 1) (got {})", floor));
  }
  return settings;
}

}  // namespace

BackwardCoupling::BackwardCoupling(const mesh::Mesh& mesh, const BackwardCouplingSettings& settings)
    : mesh_(mesh), settings_(checked(settings)), projection_(mesh, settings.projection) {
  const auto nodes = static_cast<std::size_t>(mesh.node_count());
  fluid_fraction_.assign(nodes, 1.0);
  previous_fraction_.assign(nodes, 1.0);
  element_rate_.assign(static_cast<std::size_t>(mesh.element_count()), 0.0);
}

const BackwardCouplingReport& BackwardCoupling::update(const particles::ParticleStore& particles,
                                                       std::size_t count, double time) {
  if (!particles.records_drag()) {
    throw std::logic_error("BackwardCoupling: the particle store does not record the drag");
  }
  volume_.resize(count);
  host_.resize(count);
  fx_.resize(count);
  fy_.resize(count);
  fz_.resize(count);
  // Independent per particle (any schedule gives the same arrays).
#pragma omp parallel for schedule(static) if (count >= 4096)
  for (std::size_t p = 0; p < count; ++p) {
    const bool projected = particles.moving(p) &&
                           particles.status_of(p) == particles::ParticleStatus::active &&
                           particles.host[p] >= 0;
    host_[p] = projected ? particles.host[p] : -1;
    volume_[p] = core::sphere_volume(particles.radius[p]);
    // Newton's third law: the fluid receives −F_D.
    fx_[p] = -particles.drag_x[p];
    fy_[p] = -particles.drag_y[p];
    fz_[p] = -particles.drag_z[p];
  }
  const ProjectedParticles view{std::span(particles.x).first(count),
                                std::span(particles.y).first(count),
                                std::span(particles.z).first(count),
                                volume_,
                                fx_,
                                fy_,
                                fz_,
                                host_,
                                std::span(particles.drag_rate).first(count)};
  report_ = {};
  report_.projection = projection_.project(view, fields_);
  report_.time = time;

  // α_f = max(1 − α_p, floor), then ∂α_f/∂t per element: the rate of the element mean of the
  // P1 field. Both loops are independent per node / element (static schedules; the minimum
  // and the count are exact in any order). The node loop leaves the change α_fⁿ − α_fⁿ⁻¹ in
  // previous_fraction_ (whose values are not needed after this update: the next one swaps it
  // in and overwrites it), so that the element loop gathers one value per node, not two; the
  // element's change is summed in the same order as before, to the same value.
  previous_fraction_.swap(fluid_fraction_);
  const double floor = settings_.fluid_fraction_floor;
  const double dt = time - report_time_;
  const bool rate = updates_ > 0 && dt > 0;
  const int k = mesh_.nodes_per_element();
  const auto node_count = static_cast<std::ptrdiff_t>(fluid_fraction_.size());
  const auto element_count = static_cast<std::ptrdiff_t>(mesh_.element_count());
  const double* solid = fields_.solid_fraction.data();
  double* fraction = fluid_fraction_.data();
  double* change = previous_fraction_.data();  // α_fⁿ⁻¹, then α_fⁿ − α_fⁿ⁻¹
  double* element_rate = element_rate_.data();
  const mesh::Index* elements = mesh_.elements.data();
  double smallest = report_.smallest_fraction;
  std::size_t floored = 0;
#pragma omp parallel if (node_count >= 4096)
  {
#pragma omp for schedule(static) reduction(min : smallest) reduction(+ : floored)
    for (std::ptrdiff_t n = 0; n < node_count; ++n) {
      const double value = 1.0 - solid[n];
      smallest = std::min(smallest, value);
      floored += value < floor ? 1 : 0;
      fraction[n] = std::max(value, floor);
      if (rate) change[n] = fraction[n] - change[n];
    }
    // (the implicit barrier: every change is set)
#pragma omp for schedule(static)
    for (std::ptrdiff_t e = 0; e < element_count; ++e) {
      double sum = 0;
      if (rate) {
        const mesh::Index* nodes = elements + static_cast<std::ptrdiff_t>(k) * e;
        sum = change[nodes[0]];
        for (int a = 1; a < k; ++a) sum += change[nodes[a]];
      }
      element_rate[e] = rate ? sum / (k * dt) : 0.0;
    }
  }
  report_.smallest_fraction = smallest;
  report_.floored_nodes = floored;
  report_time_ = time;
  ++updates_;
  return report_;
}

}  // namespace riley::coupling
