#pragma once
// The run types of `riley run` ([simulation] type), LAMMPS-style: each is one file in
// sim/run_types/ that composes a Simulation from a case, plus one registration line in
// run_type_registry.cpp.
//
// A run type's compose function reads and checks the whole case (refusing unknown keys) before it
// writes anything, then calls Simulation::write_resolved_case() and adds the output stages.
#include <memory>
#include <string_view>
#include <vector>

#include "io/case_file.hpp"
#include "sim/run_context.hpp"
#include "sim/simulation.hpp"

namespace riley::sim {

struct RunType {
  std::string_view name;  // the [simulation] type
  std::string_view doc;   // one line for `riley --help`, `riley keys` and the docs
  std::unique_ptr<Simulation> (*compose)(io::CaseFile& c, const RunContext& context);
  // The groups of keys it reads (besides [time], simulation.type and output.directory, which
  // every run type reads): `riley keys`, the reference, and the refusal of the others.
  std::vector<const core::KeyGroup*> (*key_groups)();
};

// Every run type, the default ("particles") first.
const std::vector<RunType>& run_types();
// The run type called `name`; nullptr if there is none.
const RunType* find_run_type(std::string_view name);

// The run types, one file each (sim/run_types/<name>_run.cpp).
const RunType& particles_run_type();
const RunType& dem_run_type();
const RunType& fluid_run_type();
const RunType& frozen_flow_run_type();
const RunType& coupled_run_type();

}  // namespace riley::sim
