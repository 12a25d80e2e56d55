// The applicability report of thesis Chapter 2 for a particle case: the case (particles, fluid,
// analytic flow, force selection) and the optional [validity] keys as validity::Input.
#include "sim/cases/validity_case.hpp"
#include "sim/case_schema.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <string_view>
#include <utility>

#include "core/error.hpp"
#include "validity/conventions.hpp"
#include "validity/rarefaction.hpp"

namespace riley::sim {

using core::NumberRule;

namespace {

const core::NumberKey velocity_scale_key{
    "validity.velocity_scale", core::computed_default("the flow's U"), NumberRule::non_negative(),
    "m/s",
    "U: velocity scale of the flow near the particles; U/L is the velocity-gradient scale "
    "(thesis Eq. 2.3)"};
const core::NumberKey length_scale_key{
    "validity.length_scale", core::computed_default("the flow's L"), NumberRule::positive(), "m",
    "L: the smallest scale of the flow the particles see"};
const core::NumberKey time_scale_key{
    "validity.time_scale",
    core::computed_default("the flow's T, or L/U if velocity_scale or length_scale is given"),
    NumberRule::positive(), "s", "T"};
const core::NumberKey slip_key{
    "validity.slip_velocity", core::computed_default("estimated"), NumberRule::non_negative(),
    "m/s",
    "W = |u − v| if known; otherwise the larger of the flow-driven drift (thesis Eq. "
    "2.89/2.97) and the Stokes settling velocity (Eq. 2.76)"};
const core::ChoiceKey phase_key{
    "validity.fluid_phase",
    {"auto", "liquid", "gas"},
    "auto",
    "\"auto\": a gas when ρ_f < 100 kg/m³; rarefaction (Kn) is checked only for gases"};
const core::NumberKey temperature_key{
    "validity.temperature", core::computed_default("293.15 (stated in the report)"),
    NumberRule::positive(), "K",
    "θ, for Brownian diffusion D = kθ/(6πμa) (Eq. 2.69) and the gas mean free path"};
const core::NumberKey free_path_key{
    "validity.mean_free_path", core::computed_default("from kinetic theory for a gas"),
    NumberRule::positive(), "m", "λ of the gas, Kn = λ/a (Eq. 2.60)"};
const ValidityHints kHints{};
const core::NumberKey gas_pressure_key{
    "validity.gas_pressure", kHints.gas_pressure, NumberRule::positive(), "Pa",
    "p, for λ = (μ/p)√(πRθ/2) (thesis footnote to Eq. 2.63) when mean_free_path is absent"};
const core::NumberKey gas_constant_key{"validity.gas_constant", kHints.gas_constant,
                                       NumberRule::positive(), "J/(kg K)",
                                       "specific gas constant R for λ (dry air by default)"};
const core::NumberKey volume_key{
    "validity.domain_volume",
    core::computed_default("the periodic box of a flow periodic in x, y and z; else unknown"),
    NumberRule::positive(), "m^3", "V, for the solid fraction α_p = Σ N (4/3)πa³ / V"};
const core::NumberKey kolmogorov_key{
    "validity.kolmogorov_length", core::computed_default("L"), NumberRule::positive(), "m",
    "η: smallest (Kolmogorov) length of a turbulent flow, for the clustering settling "
    "coefficient (Eq. 2.43–2.50)"};
const core::NumberKey taylor_key{
    "validity.taylor_microscale", core::computed_default("L"), NumberRule::positive(), "m",
    "λ_T, for the Faxén estimate of nearly neutrally buoyant particles (Eq. 2.110)"};
const core::NumberKey integral_length_key{
    "validity.integral_length", core::computed_default("L"), NumberRule::positive(), "m",
    "Λ_⊥, lateral integral scale, for flow-driven collisions (Eq. 2.57–2.58)"};
const core::NumberKey integral_time_key{"validity.integral_time", core::computed_default("T"),
                                        NumberRule::positive(), "s",
                                        "eddy turnover time T_Λ; St_Λ = τ_p/T_Λ (Eq. 2.57–2.58)"};
const core::NumberKey size_spread_key{
    "validity.size_spread",
    core::computed_default("range of the case's radii over their mean (0 for one radius)"),
    NumberRule::non_negative(), "",
    "ε of Eq. (2.55): range of diameters over the mean diameter, for collisions from "
    "differential settling"};
const core::NumberKey shape_key{
    "validity.shape_deviation", core::computed_default("unknown"), NumberRule::non_negative(), "",
    "ε_p of Eq. (2.26), r/a = 1 + ε_p f(θ, φ): nonsphericity bound E(F_D) ≤ ε_p (Eq. 2.29)"};

}  // namespace

const core::KeyGroup& validity_key_group() {
  static const core::KeyGroup group{
      "validity",
      "[validity]: what the applicability report (riley check, and the report that opens a "
      "particles run) cannot read from the case; every key is optional",
      {velocity_scale_key.spec(), length_scale_key.spec(), time_scale_key.spec(), slip_key.spec(),
       phase_key.spec(), temperature_key.spec(), free_path_key.spec(), gas_pressure_key.spec(),
       gas_constant_key.spec(), volume_key.spec(), kolmogorov_key.spec(), taylor_key.spec(),
       integral_length_key.spec(), integral_time_key.spec(), size_spread_key.spec(),
       shape_key.spec()}};
  return group;
}

ValidityHints read_validity_hints(io::CaseFile& c) {
  ValidityHints h;
  h.velocity_scale = c.get_optional(velocity_scale_key);
  h.length_scale = c.get_optional(length_scale_key);
  h.time_scale = c.get_optional(time_scale_key);
  h.slip_velocity = c.get_optional(slip_key);
  h.fluid_phase = c.get(phase_key);
  h.temperature = c.get_optional(temperature_key);
  h.mean_free_path = c.get_optional(free_path_key);
  h.gas_pressure = c.get(gas_pressure_key);
  h.gas_constant = c.get(gas_constant_key);
  h.domain_volume = c.get_optional(volume_key);
  h.kolmogorov_length = c.get_optional(kolmogorov_key);
  h.taylor_microscale = c.get_optional(taylor_key);
  h.integral_length = c.get_optional(integral_length_key);
  h.integral_time = c.get_optional(integral_time_key);
  h.size_spread = c.get_optional(size_spread_key);
  h.shape_deviation = c.get_optional(shape_key);
  return h;
}

namespace {

validity::ShearLiftModel shear_lift_model(particles::LiftTheory theory) {
  switch (theory) {
    case particles::LiftTheory::none:
      return validity::ShearLiftModel::none;
    case particles::LiftTheory::low_reynolds:
      return validity::ShearLiftModel::saffman;
    case particles::LiftTheory::correlation:
      return validity::ShearLiftModel::correlation;
  }
  return validity::ShearLiftModel::correlation;
}

validity::SpinLiftModel spin_lift_model(particles::LiftTheory theory) {
  switch (theory) {
    case particles::LiftTheory::none:
      return validity::SpinLiftModel::none;
    case particles::LiftTheory::low_reynolds:
      return validity::SpinLiftModel::rubinow_keller;
    case particles::LiftTheory::correlation:
      return validity::SpinLiftModel::correlation;
  }
  return validity::SpinLiftModel::correlation;
}

// What the report knows of the chosen models comes from their registries (the law's info).
validity::ForceSelection force_selection(const particles::MreModel& model) {
  const particles::ForceModel& f = model.forces;
  validity::ForceSelection s;
  const particles::DragLawInfo& drag = particles::drag_law_info(f.drag);
  s.drag_name = std::string(drag.name);
  if (!f.drag.is<particles::StokesDrag>()) {
    s.drag = validity::DragModel::correlation;
    s.drag_max_reynolds_diameter = drag.max_reynolds;
  }
  s.drag_models_shape = drag.uses_shape;
  s.undisturbed_flow = f.undisturbed_flow;
  s.added_mass = f.added_mass;
  s.history = model.history.method != history::Method::none;
  s.history_name = std::string(history::history_kernel_info(model.history.kernel_kind).name);
  const particles::LiftLawInfo& shear = particles::lift_law_info(f.shear_lift);
  s.shear_lift_name = std::string(shear.name);
  s.shear_lift = shear_lift_model(shear.theory);
  const particles::LiftLawInfo& spin = particles::lift_law_info(f.spin_lift);
  s.spin_lift_name = std::string(spin.name);
  s.spin_lift = spin_lift_model(spin.theory);
  s.faxen = f.faxen;
  return s;
}

// U, L, T of the flow (flows::FlowField::scales), replaced by [validity] keys where given.
validity::FlowScales flow_scales(const flows::FlowField& flow, const ValidityHints& h) {
  const flows::FlowScales from_flow = flow.scales();
  validity::FlowScales s;
  s.velocity = h.velocity_scale.value_or(from_flow.velocity);
  s.length = h.length_scale.value_or(from_flow.length);
  if (h.time_scale) {
    s.time = *h.time_scale;
  } else if (h.velocity_scale || h.length_scale) {
    s.time = s.velocity > 0 ? s.length / s.velocity : std::numeric_limits<double>::infinity();
  } else {
    s.time = from_flow.time;
  }
  const bool given = h.velocity_scale || h.length_scale || h.time_scale;
  s.source = "flow " + flow.name() + (given ? " and [validity]" : "");
  s.kolmogorov_length = h.kolmogorov_length;
  s.taylor_microscale = h.taylor_microscale;
  s.integral_length = h.integral_length;
  s.integral_time = h.integral_time;
  return s;
}

// The volume of a flow periodic along all three axes, if it is.
std::optional<double> periodic_volume(const flows::FlowField& flow) {
  const flows::Periodicity p = flow.periodicity();
  if ((p.period.array() > 0).all()) return p.period.prod();
  return std::nullopt;
}

struct ParticleKind {
  double radius = 0;
  double density = 0;
  double count = 0;
  std::vector<std::size_t> releases;
};

std::vector<ParticleKind> particle_kinds(const std::vector<particles::Release>& releases) {
  std::map<std::pair<double, double>, ParticleKind> kinds;
  for (std::size_t r = 0; r < releases.size(); ++r) {
    ParticleKind& k = kinds[{releases[r].radius, releases[r].density}];
    k.radius = releases[r].radius;
    k.density = releases[r].density;
    k.count += static_cast<double>(releases[r].positions.size());
    k.releases.push_back(r);
  }
  std::vector<ParticleKind> list;
  for (auto& [key, kind] : kinds) list.push_back(std::move(kind));
  return list;
}

// ε of thesis Eq. (2.55): range of radii over the count-weighted mean radius.
double size_spread(const std::vector<ParticleKind>& kinds) {
  double lo = kinds.front().radius, hi = lo, sum = 0, count = 0;
  for (const ParticleKind& k : kinds) {
    lo = std::min(lo, k.radius);
    hi = std::max(hi, k.radius);
    sum += k.radius * k.count;
    count += k.count;
  }
  return (hi - lo) / (sum / count);
}

std::string label(const ParticleKind& kind, std::size_t kind_count) {
  if (kind_count == 1) return "";
  std::string releases;
  for (std::size_t r : kind.releases)
    releases += fmt::format("{}{}", releases.empty() ? "" : ", ", r);
  return fmt::format("particles.release[{}]", releases);
}

}  // namespace

std::vector<validity::Report> assess_particle_case(const ParticleCase& pc, const ValidityHints& h) {
  const std::vector<ParticleKind> kinds = particle_kinds(pc.releases);
  validity::Input base;
  base.fluid.density = pc.model.fluid.density;
  base.fluid.kinematic_viscosity = pc.model.fluid.kinematic_viscosity;
  base.fluid.is_gas =
      h.fluid_phase == "gas" || (h.fluid_phase == "auto" && pc.model.fluid.density < 100.0);
  base.fluid.temperature = h.temperature;
  base.fluid.mean_free_path = h.mean_free_path;
  if (base.fluid.is_gas && !h.mean_free_path) {
    // λ = (μ/p)√(πRθ/2), thesis footnote to Eq. (2.63), at the case's (or room) temperature.
    base.fluid.mean_free_path = validity::kinetic_mean_free_path(
        pc.model.fluid.dynamic_viscosity(), h.gas_pressure, h.gas_constant,
        h.temperature.value_or(validity::room_temperature));
  }
  base.gravity = pc.model.forces.gravity.norm();
  base.flow = flow_scales(*pc.flow, h);
  base.slip_velocity = h.slip_velocity;
  base.domain_volume = h.domain_volume ? h.domain_volume : periodic_volume(*pc.flow);
  base.forces = force_selection(pc.model);
  base.particle.size_spread = h.size_spread.value_or(kinds.empty() ? 0.0 : size_spread(kinds));
  base.particle.shape_deviation = h.shape_deviation;

  std::vector<validity::Report> reports;
  for (const ParticleKind& k : kinds) {
    validity::Input in = base;
    in.label = label(k, kinds.size());
    in.particle.radius = k.radius;
    in.particle.density = k.density;
    // All kinds share the domain: the count of particles of this radius with the volume of all
    // of them, Σ N_j (a_j/a)³, so that α_p is the total solid fraction.
    double equivalent = 0;
    for (const ParticleKind& j : kinds) equivalent += j.count * std::pow(j.radius / k.radius, 3);
    in.particle.count = equivalent;
    reports.push_back(validity::assess(in));
  }
  return reports;
}

std::string validity_text(const std::vector<validity::Report>& reports) {
  std::string text;
  for (const validity::Report& r : reports) text += validity::render_text(r);
  return text;
}

std::vector<validity::Report> check_particle_case(io::CaseFile& c) {
  const std::string type = c.text("simulation.type", "particles");
  if (type != "particles") {
    c.fail("simulation.type",
           fmt::format("riley check supports [simulation] type = \"particles\" so far, not "
                       "\"{}\"",
                       type));
  }
  c.text("output.directory", "");  // read by `riley run`, accepted here
  const ParticleCase pc = read_particle_case(c);
  const ValidityHints hints = read_validity_hints(c);
  reject_unused_keys(c, particles_run_type());
  return assess_particle_case(pc, hints);
}

}  // namespace riley::sim
