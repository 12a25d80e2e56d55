#pragma once
// Which physics matters for a particle case: the applicability report of thesis Chapter 2
// (src/validity, docs/applicability.md), printed by `riley check` and at the start of a
// [simulation] type = "particles" run (silenced by --quiet):
//
//   ParticleCase pc = read_particle_case(c);
//   const ValidityHints hints = read_validity_hints(c);   // before the unknown keys are refused
//   std::fputs(validity_text(assess_particle_case(pc, hints)).c_str(), stderr);
#include <optional>
#include <string>
#include <vector>

#include "io/case_file.hpp"
#include "sim/cases/particle_case.hpp"
#include "validity/report.hpp"

namespace riley::sim {

// What the flow and the particles cannot tell: the optional [validity] keys
// (docs/case-reference/validity.md). Absent keys stay empty.
struct ValidityHints {
  std::optional<double> velocity_scale;     // U (m/s), replaces the flow's
  std::optional<double> length_scale;       // L (m)
  std::optional<double> time_scale;         // T (s); L/U if U or L is given
  std::optional<double> slip_velocity;      // W (m/s)
  std::string fluid_phase = "auto";         // "auto" (gas if ρ_f < 100 kg/m³), "liquid", "gas"
  std::optional<double> temperature;        // θ (K)
  std::optional<double> mean_free_path;     // λ (m) of a gas
  double gas_pressure = 101325;             // p (Pa), for λ when not given
  double gas_constant = 287.05;             // R (J/(kg K)), dry air
  std::optional<double> domain_volume;      // V (m³)
  std::optional<double> kolmogorov_length;  // η (m)
  std::optional<double> taylor_microscale;  // λ_T (m)
  std::optional<double> integral_length;    // Λ_⊥ (m)
  std::optional<double> integral_time;      // T_Λ (s)
  std::optional<double> size_spread;        // ε: range of diameters over the mean diameter
  std::optional<double> shape_deviation;    // ε_p of thesis Eq. (2.26)
};

// Reads [validity] (both `check` and `run` accept the keys).
ValidityHints read_validity_hints(io::CaseFile& c);
const core::KeyGroup& validity_key_group();

// One report per kind of particle (radius, density) of a particle case.
std::vector<validity::Report> assess_particle_case(const ParticleCase& pc,
                                                   const ValidityHints& hints);

// `riley check`: reads a whole [simulation] type = "particles" case (refusing other run types,
// unknown keys and bad values, as `riley run` does) and assesses it.
std::vector<validity::Report> check_particle_case(io::CaseFile& c);

// The text of several reports, one after the other.
std::string validity_text(const std::vector<validity::Report>& reports);

}  // namespace riley::sim
