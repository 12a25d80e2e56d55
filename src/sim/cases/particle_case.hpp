#pragma once
// Interpretation of a [simulation] type = "particles" case (and of the particle keys of the other
// run types): Maxey–Riley particles in an analytic flow. Every key is documented in
// docs/case-reference.md.
#include <memory>
#include <string>
#include <vector>

#include "flows/flow_field.hpp"
#include "io/case_file.hpp"
#include "particles/mre_integrator.hpp"
#include "sim/outputs/particle_outputs.hpp"

namespace riley::sim {

struct ParticleCase {
  double start_time = 0;
  double end_time = 0;
  double time_step = 0;
  long step_count = 0;
  particles::MreModel model;
  std::unique_ptr<flows::FlowField> flow;
  std::vector<particles::Release> releases;
  ParticleOutputSettings output;
};

// Reads and checks the whole case; throws core::InputError naming the key on bad input.
// Does not reject unknown keys (the caller does, once everything is read).
ParticleCase read_particle_case(io::CaseFile& c);

// [forces] and [forces.history] (also read by the coupled and frozen-flow cases).
particles::ForceModel read_forces(io::CaseFile& c);
history::Settings read_history(io::CaseFile& c, double time_step);

// The positions of [[particles.release]] number `r`: its `positions`, or the points of its
// `lattice` (exactly one of them; refused otherwise), and the key they come from (for messages).
std::vector<Vec3> release_positions(io::CaseFile& c, std::size_t r);
std::string release_positions_key(const io::CaseFile& c, std::size_t r);

// The points of the lattice of [[particles.release]] number `release`: lattice = { min = [x, y, z],
// max = [x, y, z], counts = [nx, ny, nz] }, the centres of nx × ny × nz equal cells spanning
// [min, max] (m).
std::vector<Vec3> lattice_points(io::CaseFile& c, std::size_t release);
// The keys of a release's positions and lattice (for the groups of the other run types).
std::vector<core::KeySpec> lattice_key_specs();

// A key that is "fluid" (the default: of_fluid stays true) or a vector (of_fluid = false).
void read_fluid_or_vector(io::CaseFile& c, const core::OtherKey& key, bool& of_fluid, Vec3& value);

// The key groups of the particle keys (docs/case-reference.md, `riley keys`).
const core::KeyGroup& forces_key_group();
const core::KeyGroup& history_key_group();
const core::KeyGroup& particle_key_group();
const core::KeyGroup& particle_output_key_group();
const core::ChoiceKey& flow_type_key();  // fluid.flow.type (flow_case.cpp)

// The analytic flow of [fluid.flow].
std::unique_ptr<flows::FlowField> read_flow(io::CaseFile& c,
                                            const particles::FluidProperties& fluid);

}  // namespace riley::sim
