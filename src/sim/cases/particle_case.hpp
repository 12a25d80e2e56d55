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

// The points of a release lattice `key` = { min = [x, y, z], max = [x, y, z], counts = [nx, ny, nz]
// }: the centres of nx × ny × nz equal cells spanning [min, max] (m).
std::vector<Vec3> lattice_points(io::CaseFile& c, const std::string& key);

// The analytic flow of [fluid.flow].
std::unique_ptr<flows::FlowField> read_flow(io::CaseFile& c,
                                            const particles::FluidProperties& fluid);

}  // namespace riley::sim
