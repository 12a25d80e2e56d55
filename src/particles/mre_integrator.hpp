#pragma once
// Time integration of the Maxey–Riley equation for many particles in a given flow field:
// the semi-implicit second-order Adams–Bashforth scheme of thesis §3.4 (Eq. 3.52–3.56,
// Algorithms 1 and 2), first-order start, added mass and the newest history point implicit.
//
// With m = m_p + m_f/2 (added mass on the left) and I the history integral of f = ũ − v
// (ũ = u + a²Δu/6 with Faxén terms), one step from t_k to t_{k+1} = t_k + Δt is
//   r_{k+1} = r_k + Δt (3/2 v_k − 1/2 v_{k−1})                               (Eq. 3.56)
//   (m + C_B w_0) v_{k+1} = m v_k + C_B (w_0 ũ_{k+1} + K_{k+1} − I_k)
//                           + Δt (3/2 F_NH,k − 1/2 F_NH,k−1)                 (Eq. 3.56)
//   I_{k+1} = w_0 (ũ_{k+1} − v_{k+1}) + K_{k+1}
// where K is the part of the quadrature that does not involve the newest point (history
// engine), w_0 the weight of the newest point, C_B = 6a²√(πρ_f μ), and F_NH the forces without
// history (Eq. 3.50, without F_H: NOTES.md). The first step of each particle uses Euler for the
// position and AB1 for F_NH (Eq. 3.55). Multiplying through by the mass is the form of Eq. (3.52):
// m (v_{k+1} − v_k) = C_B (I_{k+1} − I_k) + ∫ F_NH dt.
//
// Particles are released in groups ("cohorts", one per release) that share a history time grid.
// The loop over particles is OpenMP-parallel in blocks; results do not depend on the number of
// threads.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "flows/flow_field.hpp"
#include "particles/mre_model.hpp"
#include "particles/particle_store.hpp"

namespace riley::particles {

// A group of particles released together.
struct Release {
  std::vector<Vec3> positions;
  bool velocity_of_fluid = true;  // v(t_release) = u(r, t_release)
  Vec3 velocity = Vec3::Zero();   // otherwise
  bool spin_of_fluid = true;      // Ω_p = ½ ∇×u at release (rotation only)
  Vec3 angular_velocity = Vec3::Zero();
  double radius = 1e-3;       // a (m)
  std::vector<double> radii;  // per particle (a size distribution); empty: all `radius`
  double density = 2500;      // ρ_p (kg/m³)
  double time = 0;            // release time (s), rounded to the time step
  // Held in place (a fixed packed bed): position, velocity and spin stay those of the release
  // (give them zero), while the flow is sampled and the forces computed at every step, so that
  // the drag recorded for two-way coupling is that of a particle at rest in the flow.
  bool fixed = false;
};

// Forces and torques on the particles that do not come from the fluid: contacts, walls (DEM).
// They are added to F_NH (thesis Eq. 3.50, Eq. A.1–A.2: integrated by the same Adams–Bashforth
// scheme) and to the torque (trapezoidal rule with the hydrodynamic torque).
class ExternalForces {
 public:
  virtual ~ExternalForces() = default;
  // Whether the model produces torques (then the particles' rotation is tracked).
  virtual bool has_torques() const = 0;
  // Sets the force (ext_fx..) and torque (ext_tx..) of particles [0, count) of the store at time t,
  // from positions, velocities and angular velocities at t. Called once per step by EVERY thread
  // of the integrator's parallel region (share the work with orphaned `#pragma omp for`; no
  // `single` or `master` without a barrier after it), and once before the first step.
  virtual void compute(ParticleStore& particles, std::size_t count, double t) = 0;
};

// What a two-way run feeds back to the fluid (MreIntegrator::set_record_drag): the drag alone
// ("set I" of CFD-DEM, the thesis's Eq. 4.125: the fluid keeps −α_f ∇p), or the drag and the
// undisturbed-flow force F_U = V_p ∇·σ_f, the fluid's stress on the particle ("set II": the fluid
// feels the whole −∇p; fem::FluidSettings::whole_pressure_gradient).
enum class FedBackForce { drag, drag_and_stress };

class MreIntegrator {
 public:
  MreIntegrator(const flows::FlowField& flow, const MreModel& model, double time_step,
                double start_time = 0);
  ~MreIntegrator();

  // Adds particles (before run()); ids are assigned consecutively from 0 in release order.
  void add_release(const Release& release);
  // Adds a contact/wall model (before run()); it must outlive the integrator's runs.
  void set_external_forces(ExternalForces* external) { external_ = external; }
  // Two-way coupling (before prepare()): records at every step the force the fluid receives back
  // (ParticleStore::drag_x..: F_D, or F_D + F_U with FedBackForce::drag_and_stress) and the drag
  // rate, and the undisturbed-flow force takes the fluid's stress divergence from its momentum
  // equation, with the particles' source s/(α_f ρ_f) of the flow (FlowBlock::
  // source_acceleration; 0 where it has none):
  //   set I   F_U = m_f (Du/Dt − s/(α_f ρ_f))        (Eq. 4.131: −∇p/ρ_f = Du/Dt − s/(α_f ρ_f))
  //   set II  F_U = m_f α_f (Du/Dt − s/(α_f ρ_f))    (−∇p/(α_f ρ_f) = Du/Dt − s/(α_f ρ_f))
  // (g in the buoyancy; the viscous part of ∇·σ_f vanishes inside P1 elements).
  void set_record_drag(bool record, FedBackForce fed_back = FedBackForce::drag) {
    record_drag_ = record;
    fed_back_ = fed_back;
  }

  // Allocates the particles and releases those due at the start time (called by run() if
  // needed); after it, particles() holds the initial state.
  void prepare();
  // Before the first step, after the flow at the start time has changed (a computed flow whose
  // acceleration ∂u/∂t at the start is known only after its first step): the particles released
  // at the start are released again, so that their initial velocity ("fluid") and the forces
  // that start the Adams–Bashforth scheme use the new flow. Throws after the first step.
  void restart_with_new_flow();

  // Advances until `end_time`. After every step `after_step` is called by one thread with all
  // threads waiting; returning false stops the run after that step.
  using StepObserver = std::function<bool(const MreIntegrator&)>;
  void run(double end_time, const StepObserver& after_step);

  double time() const;
  long step_count() const { return step_; }
  double time_step() const { return dt_; }
  const ParticleStore& particles() const { return store_; }
  // Particles [0, active_count()) have been released (releases are sorted by time).
  std::size_t active_count() const { return active_; }

  // Particle status (ParticleStore::status). Particles with status active or outside are
  // integrated; a flow on a bounded domain marks those it cannot find as outside, and the caller
  // resolves each of them between steps (from the step observer, or between run() calls):
  // relocate() puts a particle back in the domain with its host element, retire() stops
  // integrating it for good (exited, deposited or lost) and sets its position (e.g. where it
  // crossed the boundary). A retired particle keeps its velocity and takes no more time.
  void relocate(std::size_t particle, std::int32_t host);
  void retire(std::size_t particle, ParticleStatus status, const Vec3& position);
  std::size_t retired_count() const { return retired_; }
  const MreModel& model() const { return model_; }
  const flows::FlowField& flow() const { return flow_; }
  // History state per particle now (bytes); 0 without history.
  std::size_t history_bytes_per_particle() const;

 private:
  struct Cohort;
  void activate_due_cohorts();
  void activate(Cohort& cohort);
  struct Scratch;
  void advance_motion(Cohort& cohort, std::size_t first, std::size_t count, double t_new,
                      Scratch& scratch);
  double known_history(Cohort& cohort, std::size_t first, std::size_t count, Scratch& scratch);
  void hold_in_place(Cohort& cohort, std::size_t first, std::size_t count, double t_new,
                     Scratch& scratch);
  void update_forces(Cohort& cohort, std::size_t first, std::size_t count, Scratch& scratch);
  void rotate(std::size_t first_particle, std::size_t count, const Scratch& scratch);
  void compute_forces(std::size_t first_particle, std::size_t count, const Scratch& scratch);
  void start_external_forces_serially();
  void add_external_to_new_cohorts();
  void sample_flow(std::size_t first_particle, std::size_t count, double t, Scratch& scratch);

  // The blocks of particles integrated (those with a moving particle), rebuilt when particles
  // are released or retired, and each thread's work space: kept between run() calls, so that a
  // run advanced one step per call (the simulation loop) costs what one long call does.
  struct BlockRef {
    Cohort* cohort;
    std::size_t first;
    std::size_t count;
  };
  void update_blocks();

  const flows::FlowField& flow_;
  MreModel model_;
  double dt_;
  double start_time_;
  long step_ = 0;
  ParticleStore store_;
  std::vector<Release> pending_;
  std::vector<std::unique_ptr<Cohort>> cohorts_;
  std::size_t active_ = 0;
  std::size_t retired_ = 0;
  ExternalForces* external_ = nullptr;
  bool record_drag_ = false;
  FedBackForce fed_back_ = FedBackForce::drag;
  std::vector<BlockRef> blocks_;
  std::size_t blocks_for_active_ = static_cast<std::size_t>(-1);
  std::size_t blocks_for_retired_ = static_cast<std::size_t>(-1);
  std::vector<std::unique_ptr<Scratch>> scratch_;  // per thread
};

}  // namespace riley::particles
