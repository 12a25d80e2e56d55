#include "coupling/particle_fates.hpp"

#include <fmt/format.h>

#include <numeric>

#include "core/error.hpp"
#include "core/log.hpp"

namespace riley::coupling {

using particles::ParticleStatus;

std::size_t FateCounts::total_exited() const {
  return std::accumulate(exited.begin(), exited.end(), std::size_t{0});
}

std::size_t FateCounts::total_deposited() const {
  return std::accumulate(deposited.begin(), deposited.end(), std::size_t{0});
}

ParticleFates::ParticleFates(const MeshBoundaries& boundaries, double park_distance)
    : boundaries_(boundaries),
      park_distance_(park_distance),
      exited_(boundaries.size(), 0),
      deposited_(boundaries.size(), 0) {}

void ParticleFates::resolve(particles::MreIntegrator& integrator, double time) {
  const particles::ParticleStore& s = integrator.particles();
  const mesh::Mesh& mesh = boundaries_.mesh();
  const std::size_t released = integrator.active_count();
  if (particle_boundary_.size() < s.size()) particle_boundary_.resize(s.size(), -1);
  for (std::size_t p = 0; p < released; ++p) {
    if (s.status[p] != static_cast<std::uint8_t>(ParticleStatus::outside)) continue;
    const Vec3 position(s.x[p], s.y[p], s.z[p]);
    const Vec3 velocity(s.vx[p], s.vy[p], s.vz[p]);
    const mesh::Index host = s.host[p];
    BoundaryCrossing crossing;
    if (host >= 0) {
      // The last host held the particle before this step. The path is walked from the
      // particle's position one step back along its velocity, x − Δt v (its previous position
      // to O(Δt²)), when that point is in the mesh, so that the crossing lies on the
      // trajectory; otherwise from the centroid of the last host.
      Vec3 centroid = Vec3::Zero();
      for (const mesh::Index n : mesh.element_nodes(host)) centroid += mesh.node(n);
      centroid /= mesh.nodes_per_element();
      const Vec3 back = position - integrator.time_step() * velocity;
      const BoundaryCrossing to_back = boundaries_.find_crossing(host, centroid, back);
      crossing = to_back.kind == BoundaryCrossing::Kind::inside
                     ? boundaries_.find_crossing(to_back.element, back, position)
                     : boundaries_.find_crossing(host, centroid, position);
    }
    if (crossing.kind == BoundaryCrossing::Kind::inside) {
      integrator.relocate(p, crossing.element);
      continue;
    }
    FateRecord record;
    record.id = s.id[p];
    record.index = p;
    record.time = time;
    record.velocity = velocity;
    if (crossing.kind == BoundaryCrossing::Kind::crossed && crossing.boundary >= 0) {
      const BoundarySpec& spec = boundaries_.specs()[static_cast<std::size_t>(crossing.boundary)];
      record.boundary = crossing.boundary;
      record.position = crossing.point;
      if (spec.role == BoundaryRole::wall) {
        record.status = ParticleStatus::deposited;
        ++deposited_[static_cast<std::size_t>(crossing.boundary)];
        if (spec.interaction == WallInteraction::contact) ++penetrations_;
      } else {
        record.status = ParticleStatus::exited;
        ++exited_[static_cast<std::size_t>(crossing.boundary)];
      }
    } else {
      record.status = ParticleStatus::lost;
      record.position = position;
      ++lost_;
      if (lost_reports_++ < 10) {
        core::warn("particle {} lost at t = {} s: outside the mesh at ({}, {}, {}) {}", record.id,
                   time, position.x(), position.y(), position.z(),
                   host < 0 ? "without a known host element"
                   : crossing.kind == BoundaryCrossing::Kind::crossed
                       ? "through a boundary face of no named boundary"
                       : "and no boundary crossing was found");
      }
    }
    particle_boundary_[p] = static_cast<std::int16_t>(record.boundary);
    Vec3 kept = record.position;
    if (park_distance_ > 0 && crossing.face >= 0)
      kept += park_distance_ * mesh.face_normal(crossing.face);
    integrator.retire(p, record.status, kept);
    records_.push_back(record);
  }
}

FateCounts ParticleFates::counts(const particles::MreIntegrator& integrator) const {
  FateCounts c;
  c.injected = integrator.active_count();
  c.inside = integrator.active_count() - integrator.retired_count();
  c.lost = lost_;
  c.exited = exited_;
  c.deposited = deposited_;
  c.penetrations = penetrations_;
  return c;
}

FateCounts ParticleFates::recount(const particles::MreIntegrator& integrator) const {
  const particles::ParticleStore& s = integrator.particles();
  FateCounts c;
  c.injected = integrator.active_count();
  c.exited.assign(boundaries_.size(), 0);
  c.deposited.assign(boundaries_.size(), 0);
  c.penetrations = penetrations_;
  for (std::size_t p = 0; p < c.injected; ++p) {
    switch (s.status_of(p)) {
      case ParticleStatus::active:
      case ParticleStatus::outside:
        ++c.inside;
        break;
      case ParticleStatus::exited:
        ++c.exited.at(static_cast<std::size_t>(boundary_of(p)));
        break;
      case ParticleStatus::deposited:
        ++c.deposited.at(static_cast<std::size_t>(boundary_of(p)));
        break;
      case ParticleStatus::lost:
        ++c.lost;
        break;
    }
  }
  return c;
}

void ParticleFates::check_conservation(const particles::MreIntegrator& integrator) const {
  const FateCounts tally = counts(integrator);
  const FateCounts counted = recount(integrator);
  if (!tally.balanced() || tally.inside != counted.inside || tally.exited != counted.exited ||
      tally.deposited != counted.deposited || tally.lost != counted.lost) {
    throw core::SolverError(fmt::format(
        "particle accounting broken at step {}: injected {} = inside {} + exited {} + deposited {} "
        "+ lost {} by the tallies, inside {} + exited {} + deposited {} + lost {} by status",
        integrator.step_count(), tally.injected, tally.inside, tally.total_exited(),
        tally.total_deposited(), tally.lost, counted.inside, counted.total_exited(),
        counted.total_deposited(), counted.lost));
  }
}

}  // namespace riley::coupling
