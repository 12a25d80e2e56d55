#include "sim/cases/two_way_case.hpp"

#include <fmt/format.h>

#include <string>
#include <vector>

#include "core/log.hpp"

namespace riley::sim {

using core::NumberRule;

namespace {

const core::ChoiceKey& mode_key() {
  static const core::ChoiceKey key{
      "coupling.mode", core::names_of(coupling_modes.names), "one_way",
      "\"two_way\": the particles' volume and drag act on the fluid (volume-averaged equations, "
      "thesis §4.8, Algorithm 7); \"one_way\": they do not"};
  return key;
}
const core::ChoiceKey& projection_key() {
  static const core::ChoiceKey key{
      "coupling.projection", core::names_of(coupling::projection_methods.names), "linear",
      "how particle volume and force reach the nodes: the host element's shape functions "
      "(Eq. 4.147) or the normalized polynomial filter of radius coupling.filter_radius "
      "(Eqs. 4.152–4.154)"};
  return key;
}
const core::NumberKey& filter_radius_key() {
  static const core::NumberKey key{
      "coupling.filter_radius", core::computed_default("required with projection = \"filter\""),
      NumberRule::positive(), "m",
      "R of the filter, independent of the mesh: ≥ the largest particle radius; a few element "
      "sizes smooth the fields (nodes within R share a particle)"};
  return key;
}
const core::IntegerKey& every_key() {
  static const core::IntegerKey key{
      "coupling.back_coupling_every", core::computed_default("particles.substeps"), 1,
      1'000'000, "",
      "N_back: particle substeps between projections (must divide particles.substeps); the "
      "particles' α_f and the drag density their pressure-gradient force reads are updated at "
      "each, the fluid receives the one at its own time. A moving dense bed needs N_back "
      "particle steps well below its response time (examples/ergun/fluidization.toml: 10)"};
  return key;
}
const core::NumberKey& floor_key() {
  static const core::NumberKey key{
      "coupling.fluid_fraction_floor", 0.2, NumberRule::positive(), "",
      "smallest α_f the fluid and the drag laws see, in (0, 1); the nodes below it are counted "
      "in the run's summary"};
  return key;
}

const core::ChoiceKey& drag_exchange_key() {
  static const core::ChoiceKey key{
      "coupling.drag_exchange", core::names_of(drag_exchanges.names), "semi_implicit",
      "how the fluid receives the particles' drag over a step: \"semi_implicit\" adds its "
      "linearized change with the fluid velocity, −K (u − u*), u* the velocity the particles "
      "saw (the fluid's relaxation toward the particles is then backward Euler); \"explicit\" "
      "the force the particles felt, unchanged"};
  return key;
}

const core::ChoiceKey& fluid_force_key() {
  static const core::ChoiceKey key{
      "coupling.fluid_force", core::names_of(fed_back_forces.names), "drag",
      "what the fluid receives back: \"drag\" (set I, the thesis's Eq. 4.125: the fluid keeps "
      "−α_f ∇p) or \"drag_and_stress\" (set II: the drag and the particles' undisturbed-flow "
      "force V_p ∇·σ_f, the fluid feels the whole −∇p; the mixture's momentum balance is then "
      "exact, whatever the projection)"};
  return key;
}

const core::TextKey& bed_inlet_key() {
  static const core::TextKey key{
      "output.bed.inlet", core::computed_default("required in [output.bed]"),
      "the plane inlet of a column holding a particle bed: bed.csv gets the superficial "
      "velocity through it, the pressure drop across the bed (between the inlet's section moved "
      "along its inward normal to the bed's bottom and top, widened by coupling.filter_radius), "
      "the bed height and its porosity, every output.forces_every steps"};
  return key;
}

}  // namespace

std::optional<TwoWaySettings> read_two_way(io::CaseFile& c, long substeps) {
  const CouplingMode mode = coupling_modes.from_name(c.get(mode_key()), c.where(mode_key().key));
  if (mode == CouplingMode::one_way) return std::nullopt;
  TwoWaySettings s;
  s.backward.projection.method = coupling::projection_methods.from_name(
      c.get(projection_key()), c.where(projection_key().key));
  if (s.backward.projection.method == coupling::ProjectionMethod::filter) {
    if (!c.has(filter_radius_key().key)) {
      c.fail(filter_radius_key().key,
             "coupling.projection = \"filter\" needs the filter radius R (m): the particles' "
             "volume is spread over the nodes within R");
    }
    s.backward.projection.filter_radius = c.get(filter_radius_key(), 0.0);
  }
  s.backward.fluid_fraction_floor = c.get(floor_key());
  if (!(s.backward.fluid_fraction_floor < 1)) {
    c.fail(floor_key().key, fmt::format("the fluid fraction floor must be in (0, 1), got {}",
                                        s.backward.fluid_fraction_floor));
  }
  s.drag_exchange =
      drag_exchanges.from_name(c.get(drag_exchange_key()), c.where(drag_exchange_key().key));
  s.fluid_force =
      fed_back_forces.from_name(c.get(fluid_force_key()), c.where(fluid_force_key().key));
  s.back_coupling_every = c.get(every_key(), substeps);
  if (substeps % s.back_coupling_every != 0) {
    c.fail(every_key().key,
           fmt::format("{} does not divide particles.substeps = {}: the last substep of every "
                       "fluid step must project the particles, so the fluid receives their state "
                       "at its own time",
                       s.back_coupling_every, substeps));
  }
  return s;
}

void check_two_way_particles(io::CaseFile& c, const TwoWaySettings& settings,
                             double largest_radius, double diameter_to_element) {
  const coupling::ProjectionSettings& p = settings.backward.projection;
  if (p.method == coupling::ProjectionMethod::filter && p.filter_radius < largest_radius) {
    c.fail(filter_radius_key().key,
           fmt::format("the filter radius {} m is below the largest particle radius {} m: a "
                       "particle's volume would be put on nodes inside the particle only",
                       p.filter_radius, largest_radius));
  }
  if (p.method == coupling::ProjectionMethod::linear && diameter_to_element > 1) {
    core::warn(
        "riley: warning: coupling.projection = \"linear\": a particle is {:.3g} times larger than "
        "its element; its whole volume goes to that element's nodes (α_f jumps, and may hit "
        "coupling.fluid_fraction_floor). Use coupling.projection = \"filter\" with "
        "coupling.filter_radius of a few element sizes",
        diameter_to_element);
  }
}

void refuse_two_way(io::CaseFile& c, std::string_view run_type) {
  if (!c.has(mode_key().key)) return;
  const std::string mode = c.get(mode_key());
  if (mode == coupling_modes.name(CouplingMode::two_way)) {
    c.fail(mode_key().key,
           fmt::format("two-way coupling needs the fluid solved with the particles ([simulation] "
                       "type = \"coupled\"); a {} run's flow is given and cannot receive the "
                       "particles' volume and force",
                       run_type));
  }
}

const core::KeyGroup& two_way_key_group() {
  static const core::KeyGroup group{
      "two_way",
      "[coupling]: one-way or two-way coupling of a coupled run (thesis §4.8)",
      {mode_key().spec(), projection_key().spec(), filter_radius_key().spec(), every_key().spec(),
       floor_key().spec(), drag_exchange_key().spec(), fluid_force_key().spec()}};
  return group;
}

std::optional<std::string> read_bed_inlet(io::CaseFile& c) {
  if (!c.has("output.bed")) return std::nullopt;
  if (!c.has(bed_inlet_key().key)) {
    c.fail(bed_inlet_key().key, "[output.bed] needs the name of the column's inlet boundary");
  }
  return c.get(bed_inlet_key(), "");
}

const core::KeyGroup& bed_key_group() {
  static const core::KeyGroup group{
      "bed", "[output.bed]: bed.csv, a particle bed in a column (fixed bed, fluidization)",
      {bed_inlet_key().spec()}};
  return group;
}

}  // namespace riley::sim
