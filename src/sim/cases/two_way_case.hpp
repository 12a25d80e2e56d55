#pragma once
// The [coupling] keys of a coupled run (thesis §4.8, Algorithm 7): one-way (the default: the
// particles do not act on the fluid) or two-way, with the projection of the particles onto the
// mesh (coupling/particle_projection.hpp) and the fluid-fraction floor
// (coupling/backward_coupling.hpp). Every key is documented in docs/case-reference/coupling.md.
#include <optional>

#include "coupling/backward_coupling.hpp"
#include "core/case_keys.hpp"
#include "core/named_choice.hpp"
#include "fem/fluid_solver.hpp"
#include "particles/mre_integrator.hpp"
#include "io/case_file.hpp"

namespace riley::sim {

enum class CouplingMode { one_way, two_way };
inline constexpr core::NamedChoices<CouplingMode, 2> coupling_modes{"coupling mode",
                                                                    {"one_way", "two_way"}};

// coupling.drag_exchange, in the order of fem::DragExchange.
inline constexpr core::NamedChoices<fem::DragExchange, 2> drag_exchanges{
    "drag exchange", {"explicit", "semi_implicit"}};

// coupling.fluid_force, in the order of particles::FedBackForce: set I and set II.
inline constexpr core::NamedChoices<particles::FedBackForce, 2> fed_back_forces{
    "fluid force", {"drag", "drag_and_stress"}};

struct TwoWaySettings {
  coupling::BackwardCouplingSettings backward;
  long back_coupling_every = 1;  // N_back: particle substeps between projections
  fem::DragExchange drag_exchange = fem::DragExchange::semi_implicit;
  particles::FedBackForce fluid_force = particles::FedBackForce::drag;  // set I
};

// nullopt for coupling.mode = "one_way". `substeps` is particles.substeps: N_back must divide it
// (so the fluid always receives the particles' state at its own time), and is its default.
std::optional<TwoWaySettings> read_two_way(io::CaseFile& c, long substeps);

// The checks that need the particles: a filter radius below the largest particle radius is an
// error; with the linear projection, a particle larger than its element gets a warning that
// names the filter. `largest_radius` is the largest radius of the case's particles (m) and
// `diameter_to_element` the largest diameter / host element size of the released ones.
void check_two_way_particles(io::CaseFile& c, const TwoWaySettings& settings,
                             double largest_radius, double diameter_to_element);

// Refuses coupling.mode = "two_way" in a run whose fluid is not solved with the particles.
void refuse_two_way(io::CaseFile& c, std::string_view run_type);

const core::KeyGroup& two_way_key_group();

// [output.bed] of a coupled run: the name of the column's plane inlet (bed.csv,
// sim/outputs/bed_records.hpp), or nullopt without the table.
std::optional<std::string> read_bed_inlet(io::CaseFile& c);
const core::KeyGroup& bed_key_group();

}  // namespace riley::sim
