#pragma once
// What two-way coupling feeds back to the fluid (thesis §4.8, Eqs. 4.126–4.130 and the
// PERFORMBACKWARDCOUPLING step of Algorithm 7), from the particles' state at the current time
// (the time filter of Eq. 4.151):
//
//   α_f = 1 − α_p               at the nodes, α_p the projected solid fraction
//                               (coupling/particle_projection.hpp; Eq. 4.129), floored at
//                               `fluid_fraction_floor` (a linear projection of a large particle
//                               on a small element, or a DEM packing denser than the filter can
//                               resolve, gives α_p ≥ 1: the nodes floored are counted);
//   ∂α_f/∂t                     per element, the backward difference of two successive
//                               projections, (ᾱ_fⁿ − ᾱ_fⁿ⁻¹)/Δt of the element means (the P1
//                               field's rate averaged over the element; NOTES.md), 0 at the first;
//   K = Σ_i K^i w_ia            the drag per unit volume and slip (K^i = |F_D|/|u − v|), which
//                               sets the fluid's stabilization in a dense bed (fem::FluidSolver::
//                               set_drag_coefficient);
//   s = −Σ_i F^i w_ia           at the nodes (N/m³): the force the particles exert on the fluid,
//                               minus the force F^i they record (ParticleStore::drag_x..): the
//                               drag (Eq. 4.125: f_fp = β (u − v); history and lift are left out
//                               as the thesis does), or the drag and the stress force F_U.
//
// The drag alone goes with "set I" of the CFD-DEM literature (Zhou, Kuang, Chu & Yu 2010,
// model A): the fluid keeps −α_f ∇p and α_f ρ_f g, and the particles feel the pressure gradient
// (buoyancy and the undisturbed-flow force F_U) themselves — the form of thesis Eqs.
// (4.127)/(4.130). The drag and F_U go with "set II" (model B): the fluid feels the whole −∇p
// (fem::FluidSettings::whole_pressure_gradient; particles::FedBackForce).
#include <cstddef>
#include <span>
#include <vector>

#include "coupling/particle_projection.hpp"
#include "mesh/mesh.hpp"
#include "particles/particle_store.hpp"

namespace riley::coupling {

struct BackwardCouplingSettings {
  ProjectionSettings projection;
  // The smallest fluid fraction the fluid sees (0, 1): below it the volume-averaged equations
  // (α_f in the continuity equation) and the dense drag laws lose meaning.
  double fluid_fraction_floor = 0.2;
};

struct BackwardCouplingReport {
  ProjectionReport projection;
  std::size_t floored_nodes = 0;   // nodes where 1 − α_p < floor
  double smallest_fraction = 1;    // min over the nodes of 1 − α_p, before the floor
  double time = 0;                 // s
};

class BackwardCoupling {
 public:
  // core::InputError (coupling.fluid_fraction_floor, coupling.filter_radius) for bad settings.
  BackwardCoupling(const mesh::Mesh& mesh, const BackwardCouplingSettings& settings);

  // Projects the particles [0, count) of the store that are moving and have a host element:
  // their volume, and their drag (ParticleStore::drag_x.. — the store must record it) with the
  // opposite sign. `time` is the particles' time; the first call sets ∂α_f/∂t = 0.
  const BackwardCouplingReport& update(const particles::ParticleStore& particles,
                                       std::size_t count, double time);

  const BackwardCouplingSettings& settings() const { return settings_; }
  const ParticleProjection& projection() const { return projection_; }
  const BackwardCouplingReport& last_report() const { return report_; }
  long updates() const { return updates_; }

  std::span<const double> solid_fraction() const { return fields_.solid_fraction; }  // α_p^a
  std::span<const double> fluid_fraction() const { return fluid_fraction_; }  // α_f^a (floored)
  std::span<const double> element_rate() const { return element_rate_; }      // ∂α_f/∂t (1/s)
  // s^a (N/m³, 3 per node): the force per unit volume the particles exert on the fluid.
  std::span<const double> momentum_source() const { return fields_.force_density; }
  // K^a (kg/(m³ s)): the particles' drag per unit volume and unit slip (their drag rates K^i =
  // |F_D|/|u − v| projected), for the fluid's stabilization.
  std::span<const double> drag_coefficient() const { return fields_.drag_coefficient; }

 private:
  const mesh::Mesh& mesh_;
  BackwardCouplingSettings settings_;
  ParticleProjection projection_;
  NodalProjection fields_;
  std::vector<double> fluid_fraction_, previous_fraction_, element_rate_;
  // The particles as the projection reads them.
  std::vector<double> volume_, fx_, fy_, fz_;
  std::vector<mesh::Index> host_;
  BackwardCouplingReport report_;
  double report_time_ = 0;  // time of the last update (s)
  long updates_ = 0;
};

}  // namespace riley::coupling
