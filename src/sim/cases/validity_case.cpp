// The applicability report of thesis Chapter 2 for a particle case: the case (particles, fluid,
// analytic flow, force selection) and the optional [validity] keys as validity::Input.
#include "sim/cases/validity_case.hpp"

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

using io::NumberRule;

ValidityHints read_validity_hints(io::CaseFile& c) {
  const std::string k = "validity.";
  ValidityHints h;
  h.velocity_scale = c.optional_number(k + "velocity_scale", NumberRule::non_negative(), "m/s");
  h.length_scale = c.optional_number(k + "length_scale", NumberRule::positive(), "m");
  h.time_scale = c.optional_number(k + "time_scale", NumberRule::positive(), "s");
  h.slip_velocity = c.optional_number(k + "slip_velocity", NumberRule::non_negative(), "m/s");
  constexpr std::array<std::string_view, 3> kPhases{"auto", "liquid", "gas"};
  h.fluid_phase = c.choice(k + "fluid_phase", "auto", kPhases);
  h.temperature = c.optional_number(k + "temperature", NumberRule::positive(), "K");
  h.mean_free_path = c.optional_number(k + "mean_free_path", NumberRule::positive(), "m");
  if (c.has(k + "gas_pressure")) {
    h.gas_pressure = c.number(k + "gas_pressure", NumberRule::positive(), "Pa");
  }
  if (c.has(k + "gas_constant")) {
    h.gas_constant = c.number(k + "gas_constant", NumberRule::positive(), "J/(kg K)");
  }
  h.domain_volume = c.optional_number(k + "domain_volume", NumberRule::positive(), "m^3");
  h.kolmogorov_length = c.optional_number(k + "kolmogorov_length", NumberRule::positive(), "m");
  h.taylor_microscale = c.optional_number(k + "taylor_microscale", NumberRule::positive(), "m");
  h.integral_length = c.optional_number(k + "integral_length", NumberRule::positive(), "m");
  h.integral_time = c.optional_number(k + "integral_time", NumberRule::positive(), "s");
  h.size_spread = c.optional_number(k + "size_spread", NumberRule::non_negative());
  h.shape_deviation = c.optional_number(k + "shape_deviation", NumberRule::non_negative());
  return h;
}

namespace {

// Re_d up to which each finite-Re drag law of particles/forces/drag_laws.hpp was fitted.
double drag_law_range(std::string_view name) {
  if (name == "schiller_naumann") return 2e5;  // with the Newton branch (Clift et al. 1978)
  if (name == "haider_levenspiel") return 2.6e5;
  if (name == "ganser") return 1e5;  // on Re* = Re_d K1 K2 (Re_d for a sphere)
  if (name == "chien") return 5000;
  return 1000;  // a law not listed here: the common range of sphere correlations
}

validity::ForceSelection force_selection(const particles::MreModel& model) {
  const particles::ForceModel& f = model.forces;
  validity::ForceSelection s;
  s.drag_name = std::string(particles::drag_law_name(f.drag));
  if (f.drag != particles::DragLaw::stokes) {
    s.drag = validity::DragModel::correlation;
    s.drag_max_reynolds_diameter = drag_law_range(s.drag_name);
  }
  s.drag_models_shape = f.drag == particles::DragLaw::ganser || f.drag == particles::DragLaw::chien;
  s.undisturbed_flow = f.undisturbed_flow;
  s.added_mass = f.added_mass;
  s.history = model.history.method != history::Method::none;
  s.shear_lift_name = std::string(particles::shear_lift_law_name(f.shear_lift));
  switch (f.shear_lift) {
    case particles::ShearLiftLaw::none:
      s.shear_lift = validity::ShearLiftModel::none;
      break;
    case particles::ShearLiftLaw::saffman:
      s.shear_lift = validity::ShearLiftModel::saffman;
      break;
    default:
      s.shear_lift = validity::ShearLiftModel::correlation;
      break;  // mei
  }
  s.spin_lift_name = std::string(particles::spin_lift_law_name(f.spin_lift));
  switch (f.spin_lift) {
    case particles::SpinLiftLaw::none:
      s.spin_lift = validity::SpinLiftModel::none;
      break;
    case particles::SpinLiftLaw::rubinow_keller:
      s.spin_lift = validity::SpinLiftModel::rubinow_keller;
      break;
    default:
      s.spin_lift = validity::SpinLiftModel::correlation;
      break;
  }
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
  c.reject_unknown_keys();
  return assess_particle_case(pc, hints);
}

}  // namespace riley::sim
