#pragma once
// The particle side of the runners that track particles through a flow on a mesh
// ([simulation] type = "frozen_flow" and "coupled", thesis §4.5–4.6): the boundary roles, the
// point releases and the injections through named inlets, the explicit-drag time-step check and
// the DEM contacts. Every key is documented in docs/case-reference/coupling.md.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "coupling/injection.hpp"
#include "coupling/mesh_boundaries.hpp"
#include "coupling/particle_tracker.hpp"
#include "io/case_file.hpp"
#include "particles/mre_model.hpp"
#include "sim/cases/dem_case.hpp"
#include "sim/outputs/tracking_outputs.hpp"

namespace riley::sim {

// particles.walls: "deposit" (a particle reaching a wall stays there; the default) or "contact"
// (the mesh's walls are DEM walls with the contact law of [dem], thesis App. A). Returns true for
// "contact", which needs a [dem] table (refused otherwise).
bool read_contact_walls(io::CaseFile& c);

// [boundaries] <name> = "inlet" | "outlet" | "wall", one entry per named boundary of the mesh.
std::vector<coupling::BoundarySpec> read_boundary_roles(io::CaseFile& c, bool contact_walls);

// Where the particle time step comes from, for the messages of the time-step checks.
struct ParticleStepSource {
  std::string key = "time.step";  // the key an error is reported at
  std::string hint;               // how to change the step, e.g. "raise particles.substeps"
};

// The [[particles.release]] points and the [[injection]]s of the case, added to `tracker`
// (before tracker.prepare()), checked against the explicit-drag limit Δt < τ_p of the smallest
// particles, and the [dem] contacts (particle pairs, [[dem.walls]] that do not move, and the
// mesh's walls with contact_walls) attached to the tracker with the particles' materials and
// analytic particles. Returns the DEM case (nullptr without [dem]): it must outlive the
// tracker. `run_type` names the run in messages.
std::unique_ptr<DemCase> add_tracked_particles(io::CaseFile& c, coupling::ParticleTracker& tracker,
                                               const coupling::MeshBoundaries& boundaries,
                                               const particles::MreModel& model, double start,
                                               double end, double particle_step, bool contact_walls,
                                               std::string_view run_type,
                                               const ParticleStepSource& step_source = {});

// The explicit-drag limit again, at the fluid fraction α_f a dense drag law reads: a two-way run
// checks the particle step at the smallest α_f of its first projection (the densest part of
// the initial bed or suspension), before its first step. Without a dense law it checks nothing
// new (the lone particle's limit was checked by add_tracked_particles).
void check_time_step_in_suspension(io::CaseFile& c, const particles::MreModel& model,
                                   double particle_step, const coupling::ParticleTracker& tracker,
                                   const ParticleStepSource& step_source, double fluid_fraction);

// output.counts and output.vtp (in particle steps).
TrackingOutputSettings read_tracking_outputs(io::CaseFile& c);

// The key groups (docs/case-reference/coupling.md, `riley keys`).
const core::KeyGroup& tracking_key_group();
const core::KeyGroup& injection_key_group();

}  // namespace riley::sim
