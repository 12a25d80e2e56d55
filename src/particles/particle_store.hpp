#pragma once
// The particles, as a structure of arrays: one contiguous array per quantity, so that the
// integrator's loops over blocks of particles stream through memory and vectorize.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace riley::particles {

// What happens to a particle (ParticleStore::status). Values 0 and 1 are those of
// flows::point_tracked and flows::point_outside; the integrator moves particles with status
// active or outside and leaves the others as they are.
enum class ParticleStatus : std::uint8_t {
  active = 0,     // integrated
  outside = 1,    // found outside the flow's domain in this step; the caller decides (retire or
                  // relocate) before the next step
  exited = 2,     // left through an outlet (or inlet) boundary
  deposited = 3,  // stuck on a wall
  lost = 4,       // outside the domain without a boundary crossing that explains it
};

struct ParticleStore {
  // State (SI units).
  std::vector<double> x, y, z;     // position r (m)
  std::vector<double> vx, vy, vz;  // velocity v (m/s)
  std::vector<double> wx, wy, wz;  // angular velocity Ω_p (rad/s); empty unless rotation is tracked
  std::vector<double> radius;      // a (m)
  std::vector<double> density;     // ρ_p (kg/m³)
  std::vector<std::int64_t> id;    // unique id, stable for the whole run
  std::vector<std::uint8_t> status;  // ParticleStatus
  std::vector<std::int32_t> host;    // host element in a mesh flow (-1: unknown)

  // Integrator state of the semi-implicit Adams–Bashforth scheme (thesis Eq. 3.55–3.56).
  std::vector<double> vx_old, vy_old, vz_old;  // v_{k−1}
  std::vector<double> fx, fy, fz;              // F_NH,k: forces without history (N)
  std::vector<double> fx_old, fy_old, fz_old;  // F_NH,k−1
  std::vector<double> ix, iy, iz;              // I_k: history integral at t_k (m/s·s^½)
  std::vector<double> ox_old, oy_old, oz_old;  // fluid vorticity at r_k (rotation only)

  // Forces and torques that do not come from the fluid (contacts, walls) at t_k, set by an
  // ExternalForces model each step; empty without one.
  std::vector<double> ext_fx, ext_fy, ext_fz;              // (N)
  std::vector<double> ext_tx, ext_ty, ext_tz;              // (N m), at t_k
  std::vector<double> ext_tx_old, ext_ty_old, ext_tz_old;  // at t_{k−1} (trapezoidal rotation)

  // The force fed back to the fluid at t_k (N), recorded for two-way coupling: the drag F_D
  // (set I: the fluid receives −F_D, thesis Eq. 4.125) or F_D + F_U (set II; MreIntegrator::
  // FedBackForce); empty unless recorded (MreIntegrator::set_record_drag).
  std::vector<double> drag_x, drag_y, drag_z;
  // Its rate K = |F_D| / |u − v| (kg/s), recorded with it: the fluid's stabilization in a dense
  // bed depends on it (coupling/backward_coupling.hpp).
  std::vector<double> drag_rate;

  std::size_t size() const { return x.size(); }
  bool tracks_rotation() const { return !wx.empty(); }
  bool has_external_forces() const { return !ext_fx.empty(); }
  bool records_drag() const { return !drag_x.empty(); }
  ParticleStatus status_of(std::size_t p) const { return static_cast<ParticleStatus>(status[p]); }
  // Integrated by the time loop (active, or outside until the caller resolves it).
  bool moving(std::size_t p) const {
    return status[p] <= static_cast<std::uint8_t>(ParticleStatus::outside);
  }
  void resize(std::size_t n, bool rotation, bool external_forces = false,
              bool record_drag = false);
};

}  // namespace riley::particles
