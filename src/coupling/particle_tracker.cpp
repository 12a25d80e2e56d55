#include "coupling/particle_tracker.hpp"

#include <algorithm>
#include <stdexcept>

namespace riley::coupling {

ParticleTracker::ParticleTracker(const MeshBoundaries& boundaries, const MeshFlow& flow,
                                 const particles::MreModel& model, double time_step,
                                 double start_time)
    : boundaries_(boundaries), flow_(flow), integrator_(flow, model, time_step, start_time) {
  if (&boundaries.mesh() != &flow.mesh()) {
    throw std::invalid_argument(
        "ParticleTracker: the boundaries and the flow are on different meshes");
  }
}

ParticleTracker::~ParticleTracker() = default;

void ParticleTracker::add_release(const particles::Release& release, const std::string& where) {
  if (prepared_) throw std::logic_error("ParticleTracker: add releases before prepare()");
  check_release_points(flow_.locator(), {release}, where);
  releases_.push_back(release);
  integrator_.add_release(release);
  planned_ += release.positions.size();
  largest_radius_ = std::max(largest_radius_, release.radius);
  for (double a : release.radii) largest_radius_ = std::max(largest_radius_, a);
}

void ParticleTracker::add_injection(const InjectionSpec& spec) {
  for (const particles::Release& r : make_injection(boundaries_, spec)) add_release(r, spec.where);
}

void ParticleTracker::set_contacts(particles::ExternalForces* contacts, bool particle_pairs) {
  if (prepared_) throw std::logic_error("ParticleTracker: set contacts before prepare()");
  contacts_ = contacts;
  particle_pairs_ = particle_pairs;
  integrator_.set_external_forces(contacts);
}

void ParticleTracker::prepare() {
  if (prepared_) return;
  // Parked retired particles stay out of reach of particle contacts: beyond two radii and the
  // Verlet skin (≤ 0.2 a_max by default) from the face.
  const double park = contacts_ != nullptr && particle_pairs_ ? 3.0 * largest_radius_ : 0.0;
  fates_.emplace(boundaries_, park);
  integrator_.prepare();
  prepared_ = true;
}

bool ParticleTracker::run(double end_time, const Observer& observer) {
  prepare();
  bool stopped = false;
  integrator_.run(end_time, [&](const particles::MreIntegrator& m) {
    fates_->resolve(integrator_, m.time());
    if (check_every_ > 0 && m.step_count() % check_every_ == 0)
      fates_->check_conservation(integrator_);
    if (observer && !observer(*this)) {
      stopped = true;
      return false;
    }
    return true;
  });
  return !stopped;
}

}  // namespace riley::coupling
