#pragma once
// The [dem] table of a case: contacts between the particles and with walls (thesis App. A),
// attached to the particle engine as its ExternalForces, and the records of the contacts
// (impacts of analytic particles, wear, flux surfaces: sim/outputs/dem_records.hpp). Every key
// is documented in docs/case-reference/dem.md.
//
// Use from a run type (in this order):
//   auto dem = read_dem_case(c, model);                   // nullptr when the case has no [dem]
//   set_dem_particles(*dem, releases, release_keys);      // materials, analytic particles
//   integrator.set_external_forces(dem->model.get());     // (or ParticleTracker::set_contacts)
//   integrator.prepare();
//   check_dem_start(*dem, integrator, c, time_step);      // refuses bad input
// then the DemRecords output stage.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "dem/contact_model.hpp"
#include "dem/flux_surface.hpp"
#include "dem/hertz_theory.hpp"
#include "io/case_file.hpp"
#include "particles/mre_integrator.hpp"

namespace riley::sim {

struct DemCase {
  std::unique_ptr<dem::ContactModel> model;
  dem::FluxCounter fluxes;
  double max_impact_speed = 1;          // m/s, for the time-step check (thesis §A.2)
  dem::TimeStepRule rule;               // steps per contact, safety factor
  double overlap_tolerance = 0.01;      // initial overlaps allowed, × radius
  std::vector<int> release_materials;   // material of each [[particles.release]]
  std::vector<long long> analytic_ids;  // [dem] analytic_particles
  long analytic_every = 0;              // [dem] analytic_every: every N-th particle
  long summary_every = 100;             // particle steps between rows of dem.csv
  // (key of the release, particle count) in store order, set by set_dem_particles: names the
  // release of a particle in messages.
  std::vector<std::pair<std::string, std::size_t>> store_releases;
};

// The key groups (docs/case-reference/dem.md, `riley keys`).
const core::KeyGroup& dem_key_group();
const core::KeyGroup& dem_materials_key_group();
const core::KeyGroup& dem_walls_key_group();
const core::KeyGroup& dem_flux_key_group();
// All four, for the run types that read [dem].
std::vector<const core::KeyGroup*> dem_key_groups();

// Reads [dem] for particles of `model`; nullptr when the case has none. Throws
// core::InputError naming the key.
std::unique_ptr<DemCase> read_dem_case(io::CaseFile& c, const particles::MreModel& model);

// Particle materials and analytic particles of the releases, given in the order they were added
// to the integrator, with the key of each (for messages): release r has the material that
// [[dem.materials]] releases gives [[particles.release]] r, releases beyond those (injections)
// the default one. Store order is the integrator's: releases sorted by time, stably.
void set_dem_particles(DemCase& dem, const std::vector<particles::Release>& releases,
                       const std::vector<std::string>& release_keys);

// After integrator.prepare(): refuses (core::InputError at the key) initial overlaps above the
// tolerance among the particles present at the start (at their release key) and a time step
// above the Hertz limit (shortest contact at max_impact_speed / 15, at time.step), naming the
// numbers; warns when the step is above the recommended one (shortest contact /
// steps_per_contact × safety_factor). `step_key` is where the particle time step comes from.
void check_dem_start(const DemCase& dem, const particles::MreIntegrator& integrator,
                     const io::CaseFile& c, double time_step,
                     std::string_view step_key = "time.step");

}  // namespace riley::sim
