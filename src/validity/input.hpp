#pragma once
// What the applicability report (thesis Chapter 2) needs to know about a case: the particles,
// the fluid, the flow's characteristic scales and which forces the simulation includes. A plain
// struct in SI units; `riley check` fills it from a case file (src/sim/cases/validity_case.cpp).
#include <optional>
#include <string>

namespace riley::validity {

struct ParticleParameters {
  double radius = 0;            // a (m)
  double density = 0;           // ρ_p (kg/m³)
  std::optional<double> count;  // N, number of particles in the domain
  // ε of thesis Eq. (2.55): range of diameters over the mean diameter (0: monodisperse).
  double size_spread = 0;
  // ε_p of thesis Eq. (2.26): amplitude of the deviation from a sphere, r/a = 1 + ε_p f(θ, φ).
  std::optional<double> shape_deviation;
};

struct FluidParameters {
  double density = 0;                    // ρ_f (kg/m³)
  double kinematic_viscosity = 0;        // ν (m²/s)
  bool is_gas = false;                   // rarefaction (Kn) criteria apply only to gases
  std::optional<double> temperature;     // θ (K) for Brownian motion; room temperature if absent
  std::optional<double> mean_free_path;  // λ (m) of a gas (thesis Eq. 2.60)
  double dynamic_viscosity() const { return density * kinematic_viscosity; }
};

// Characteristic scales of the undisturbed flow near the particles (thesis Eq. 2.3): U/L is the
// magnitude of the velocity gradient and T the time scale; T = L/U unless the flow says
// otherwise. T may be infinite (a steady uniform flow).
struct FlowScales {
  double velocity = 0;  // U (m/s)
  double length = 0;    // L (m)
  double time = 0;      // T (s)
  std::string source;   // where they come from, e.g. "flow cellular" or "[validity]"
  // Optional finer scales (turbulence); each defaults to the single-scale flow's L or T.
  std::optional<double> kolmogorov_length;  // η (m), thesis Eq. (2.43)–(2.48)
  std::optional<double> taylor_microscale;  // λ_T (m), thesis Eq. (2.110)
  std::optional<double> integral_length;    // Λ_⊥ (m), thesis Eq. (2.57)–(2.58)
  std::optional<double> integral_time;      // eddy turnover time T_Λ (s), Eq. (2.57)
};

// The drag law of the case: Stokes drag (the MRE's) or an empirical finite-Re correlation
// (thesis §4.2) with the diameter Reynolds number up to which it was fitted.
enum class DragModel { stokes, correlation };
// Shear-induced lift: none, Saffman (1965) (thesis Eq. 2.14), or a finite-Re correlation
// (e.g. Mei 1992) that does not need Saffman's restrictions.
enum class ShearLiftModel { none, saffman, correlation };
// Spin (Magnus) lift: none, Rubinow & Keller (1961) (thesis Eq. 2.18), or a finite-Re correlation.
enum class SpinLiftModel { none, rubinow_keller, correlation };

struct ForceSelection {
  DragModel drag = DragModel::stokes;
  std::string drag_name = "stokes";
  double drag_max_reynolds_diameter = 0;  // Re_d range of a correlation (unused for Stokes)
  bool drag_models_shape = false;         // the law takes the particle's shape (sphericity)
  bool undisturbed_flow = true;           // F_U
  bool added_mass = true;                 // F_A
  bool history = true;                    // F_H (Boussinesq–Basset)
  std::string history_name = "basset";    // the history kernel
  ShearLiftModel shear_lift = ShearLiftModel::none;
  std::string shear_lift_name = "none";
  SpinLiftModel spin_lift = SpinLiftModel::none;
  std::string spin_lift_name = "none";
  bool faxen = false;  // Faxén corrections a²∇²u/6 and a²∇²u/10
};

struct Input {
  std::string label;  // which particles, e.g. "particles.release[0]" (empty: the only kind)
  ParticleParameters particle;
  FluidParameters fluid;
  double gravity = 0;  // |g| (m/s²)
  FlowScales flow;
  // Slip velocity scale W (m/s) if known; otherwise estimated (see slip_velocity.hpp).
  std::optional<double> slip_velocity;
  // Settling speed with the case's drag law (m/s); Stokes's law if absent.
  std::optional<double> terminal_velocity;
  std::optional<double> domain_volume;  // V (m³), for the solid fraction α_p = N V_p / V
  ForceSelection forces;
};

// Throws core::InputError (where = "validity input") naming the first value out of range.
void validate(const Input& input);

}  // namespace riley::validity
