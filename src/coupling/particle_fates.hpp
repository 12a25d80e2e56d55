#pragma once
// What became of every particle: still inside the mesh, exited through an outlet (or an inlet),
// deposited on a wall, or lost — counted per boundary, and never silently dropped.
//
// After every step, the particles that the mesh flow found outside the mesh
// (ParticleStatus::outside) are resolved: the segment from their last host element to their new
// position is walked to the exterior face where it leaves the mesh (MeshBoundaries::
// find_crossing); the face's boundary decides: inlet or outlet → exited, wall → deposited.
// The particle is retired at the crossing point. A particle that is inside after all (round-off
// at a face) is put back with its host; one whose crossing cannot be found is lost (and
// reported).
//
// Conservation of particles (checked every step by check_conservation()):
//   injected = inside + Σ_outlets exited + Σ_walls deposited + lost.
#include <cstdint>
#include <string>
#include <vector>

#include "coupling/mesh_boundaries.hpp"
#include "particles/mre_integrator.hpp"

namespace riley::coupling {

struct FateCounts {
  std::size_t injected = 0;  // released so far
  std::size_t inside = 0;    // still integrated
  std::size_t lost = 0;
  std::vector<std::size_t> exited;     // per boundary (MeshBoundaries index)
  std::vector<std::size_t> deposited;  // per boundary
  std::size_t penetrations = 0;        // deposited on a contact wall: the DEM did not hold them

  std::size_t total_exited() const;
  std::size_t total_deposited() const;
  bool balanced() const { return injected == inside + total_exited() + total_deposited() + lost; }
};

struct FateRecord {
  std::int64_t id = -1;
  std::size_t index = 0;  // in the particle store
  double time = 0;        // s
  particles::ParticleStatus status = particles::ParticleStatus::lost;
  int boundary = -1;             // MeshBoundaries index (-1: lost)
  Vec3 position = Vec3::Zero();  // where it crossed the boundary (lost: where it was last)
  Vec3 velocity = Vec3::Zero();
};

class ParticleFates {
 public:
  // park_distance > 0: retired particles are kept in the store `park_distance` outside the mesh
  // (along the crossed face's outward normal) instead of on the face, so that they cannot touch
  // the particles still inside through DEM particle contacts. The records keep the crossing.
  explicit ParticleFates(const MeshBoundaries& boundaries, double park_distance = 0);

  // Resolves the particles marked outside in the last step (call after every step, with the
  // integrator's time).
  void resolve(particles::MreIntegrator& integrator, double time);

  // The tallies, updated by resolve() (injected and inside from the integrator).
  FateCounts counts(const particles::MreIntegrator& integrator) const;
  // The same counted from the particles' status (independent of the tallies).
  FateCounts recount(const particles::MreIntegrator& integrator) const;
  // Throws core::SolverError when the tallies and the recount differ or do not balance.
  void check_conservation(const particles::MreIntegrator& integrator) const;

  const std::vector<FateRecord>& records() const { return records_; }
  // The boundary each store index ended on (-1: none), by store index.
  int boundary_of(std::size_t index) const {
    return index < particle_boundary_.size() ? particle_boundary_[index] : -1;
  }
  const MeshBoundaries& boundaries() const { return boundaries_; }

 private:
  const MeshBoundaries& boundaries_;
  double park_distance_;
  std::vector<std::size_t> exited_, deposited_;
  std::size_t lost_ = 0, penetrations_ = 0;
  std::vector<FateRecord> records_;
  std::vector<std::int16_t> particle_boundary_;
  std::size_t scanned_to_ = 0;
  long lost_reports_ = 0;
};

}  // namespace riley::coupling
