#pragma once
// One-way coupled particle tracking in a flow on a mesh (thesis Algorithm 5, §4.5): the particle
// engine (particles::MreIntegrator) sampling a MeshFlow, with
//   - releases and injections through named inlets, every release point checked to be inside
//     the mesh before the run,
//   - after every step, the particles that left the mesh resolved into exited / deposited / lost
//     (ParticleFates), and the conservation of particles checked,
//   - optionally, DEM contacts (walls of the mesh, and particle pairs) as the integrator's
//     external forces.
// The fluid is advanced by the caller: for a frozen (stored, steady) flow the MeshFlow holds one
// state and run() goes to the end at once; for a computed flow the caller advances the fluid
// one step, gives the new state to the MeshFlow, and runs the particles to the new fluid time in
// substeps ("updated fluid", thesis §4.5.2).
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coupling/injection.hpp"
#include "coupling/mesh_boundaries.hpp"
#include "coupling/mesh_flow.hpp"
#include "coupling/particle_fates.hpp"
#include "particles/mre_integrator.hpp"

namespace riley::coupling {

class ParticleTracker {
 public:
  // `boundaries` and `flow` must be on the same mesh and outlive the tracker.
  ParticleTracker(const MeshBoundaries& boundaries, const MeshFlow& flow,
                  const particles::MreModel& model, double time_step, double start_time = 0);
  ~ParticleTracker();

  // Before prepare(). Throws core::InputError (at `where`) when a point is outside the mesh.
  void add_release(const particles::Release& release, const std::string& where);
  void add_injection(const InjectionSpec& spec);
  // Contacts (walls of the mesh, particle pairs); the model must outlive the tracker. With
  // particle pairs on, retired particles are parked outside the mesh (ParticleFates).
  void set_contacts(particles::ExternalForces* contacts, bool particle_pairs);
  // Records each particle's drag at every step, for two-way coupling (before prepare()).
  void set_record_drag(bool record,
                       particles::FedBackForce fed_back = particles::FedBackForce::drag) {
    integrator_.set_record_drag(record, fed_back);
  }
  // Conservation check every `steps` steps (default 1: every step).
  void set_conservation_check_every(long steps) { check_every_ = steps; }

  // Allocates the particles (called by run() if needed).
  void prepare();
  // Before the first step: the flow at the start time has changed (MreIntegrator::
  // restart_with_new_flow; the coupled runner, after the first fluid step).
  void restart_with_new_flow() { integrator_.restart_with_new_flow(); }

  // Advances to `end_time`. After every step (fates resolved, conservation checked) `observer`
  // is called; returning false stops the run. Returns false if the observer stopped it.
  using Observer = std::function<bool(const ParticleTracker&)>;
  bool run(double end_time, const Observer& observer = {});

  const particles::MreIntegrator& integrator() const { return integrator_; }
  const ParticleFates& fates() const { return *fates_; }
  FateCounts counts() const { return fates_->counts(integrator_); }
  const MeshBoundaries& boundaries() const { return boundaries_; }
  const MeshFlow& flow() const { return flow_; }
  double time() const { return integrator_.time(); }
  // Particles of all releases and injections (released or not yet).
  std::size_t planned_count() const { return planned_; }
  double largest_radius() const { return largest_radius_; }
  const std::vector<particles::Release>& releases() const { return releases_; }

 private:
  const MeshBoundaries& boundaries_;
  const MeshFlow& flow_;
  particles::MreIntegrator integrator_;
  std::optional<ParticleFates> fates_;
  std::vector<particles::Release> releases_;
  particles::ExternalForces* contacts_ = nullptr;
  bool particle_pairs_ = false;
  long check_every_ = 1;
  std::size_t planned_ = 0;
  double largest_radius_ = 0;
  bool prepared_ = false;
};

}  // namespace riley::coupling
