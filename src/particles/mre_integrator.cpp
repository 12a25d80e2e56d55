#include "particles/mre_integrator.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <numbers>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace riley::particles {

using flows::FlowBlock;

struct MreIntegrator::Cohort {
  std::size_t first = 0;  // index of the first particle in the store
  std::size_t count = 0;
  Release release;
  bool active = false;
  bool external_started = false;  // external forces added to F_NH at the release
  long steps_taken = 0;  // steps since release: 0 means the next step is the first-order start
  std::unique_ptr<history::HistoryIntegral> history;  // null without history force
};

namespace {
constexpr std::size_t kBlock = FlowBlock::capacity;
}

// Per-thread work space for one block of particles.
struct MreIntegrator::Scratch {
  FlowBlock flow;           // the flow at the block's positions at t_{k+1}
  double known[3][kBlock];  // K_{k+1}: history quadrature without the newest point
  double slip[3][kBlock];   // f_{k+1} = ũ_{k+1} − v_{k+1}, the newest history point
};

namespace {

flows::FlowNeeds needs_of(const ForceModel& forces) {
  flows::FlowNeeds needs;
  needs.gradient = !forces.shear_lift.is<NoLift>() || tracks_rotation(forces);
  needs.laplacian = forces.faxen;
  needs.fluid_fraction = uses_fluid_fraction(forces.drag);
  return needs;
}

Vec3 block_vorticity(const FlowBlock& b, std::size_t i) {
  return Vec3(b.grad[7][i] - b.grad[5][i], b.grad[2][i] - b.grad[6][i],
              b.grad[3][i] - b.grad[1][i]);
}

double sphere_inertia(double radius, double density) {
  return core::sphere_moment_of_inertia(radius, density);  // I_p = 2/5 m_p a²
}

}  // namespace

MreIntegrator::MreIntegrator(const flows::FlowField& flow, const MreModel& model, double time_step,
                             double start_time)
    : flow_(flow), model_(model), dt_(time_step), start_time_(start_time) {
  if (!(time_step > 0)) throw std::invalid_argument("MreIntegrator: time step must be positive");
  if (!model_.forces.spin_lift.is<NoLift>() && !tracks_rotation(model_.forces)) {
    throw std::invalid_argument("MreIntegrator: spin lift needs the torque (rotation tracking)");
  }
}

MreIntegrator::~MreIntegrator() = default;

double MreIntegrator::time() const {
  return start_time_ + static_cast<double>(step_) * dt_;
}

void MreIntegrator::relocate(std::size_t particle, std::int32_t host) {
  if (particle >= active_)
    throw std::out_of_range("MreIntegrator::relocate: not a released particle");
  if (!store_.moving(particle))
    throw std::logic_error("MreIntegrator::relocate: particle is retired");
  store_.status[particle] = static_cast<std::uint8_t>(ParticleStatus::active);
  store_.host[particle] = host;
}

void MreIntegrator::retire(std::size_t particle, ParticleStatus status, const Vec3& position) {
  if (particle >= active_)
    throw std::out_of_range("MreIntegrator::retire: not a released particle");
  if (status == ParticleStatus::active || status == ParticleStatus::outside) {
    throw std::invalid_argument("MreIntegrator::retire: status must be exited, deposited or lost");
  }
  if (!store_.moving(particle))
    throw std::logic_error("MreIntegrator::retire: particle is retired");
  store_.status[particle] = static_cast<std::uint8_t>(status);
  store_.x[particle] = position.x();
  store_.y[particle] = position.y();
  store_.z[particle] = position.z();
  ++retired_;
}

void MreIntegrator::add_release(const Release& release) {
  if (!cohorts_.empty()) throw std::logic_error("MreIntegrator: add releases before run()");
  pending_.push_back(release);
}

std::size_t MreIntegrator::history_bytes_per_particle() const {
  std::size_t bytes = 0;
  for (const auto& c : cohorts_) {
    if (c->history && c->active) bytes = std::max(bytes, c->history->bytes_per_particle());
  }
  return bytes;
}

void MreIntegrator::activate(Cohort& c) {
  const bool rotation = store_.tracks_rotation();
  const double t0 = time();
  if (model_.history.method != history::Method::none) {
    c.history = std::make_unique<history::HistoryIntegral>(model_.history, c.count, dt_);
  }
  auto w = std::make_unique<Scratch>();
  const double faxen = model_.forces.faxen ? faxen_drag_factor : 0.0;
  for (std::size_t first = 0; first < c.count; first += kBlock) {
    const std::size_t count = std::min(kBlock, c.count - first);
    const std::size_t g = c.first + first;
    for (std::size_t i = 0; i < count; ++i) {
      const Vec3& r = c.release.positions[first + i];
      store_.x[g + i] = r.x();
      store_.y[g + i] = r.y();
      store_.z[g + i] = r.z();
    }
    sample_flow(g, count, t0, *w);
    const FlowBlock& b = w->flow;
    for (std::size_t i = 0; i < count; ++i) {
      const std::size_t p = g + i;
      const Vec3 u(b.u[0][i], b.u[1][i], b.u[2][i]);
      const Vec3 v = c.release.velocity_of_fluid ? u : c.release.velocity;
      store_.vx[p] = store_.vx_old[p] = v.x();
      store_.vy[p] = store_.vy_old[p] = v.y();
      store_.vz[p] = store_.vz_old[p] = v.z();
      store_.ix[p] = store_.iy[p] = store_.iz[p] = 0.0;  // I(t0) = 0: empty interval
      if (rotation) {
        const Vec3 vorticity = block_vorticity(b, i);
        const Vec3 spin =
            c.release.spin_of_fluid ? Vec3(0.5 * vorticity) : c.release.angular_velocity;
        store_.wx[p] = spin.x();
        store_.wy[p] = spin.y();
        store_.wz[p] = spin.z();
        store_.ox_old[p] = vorticity.x();
        store_.oy_old[p] = vorticity.y();
        store_.oz_old[p] = vorticity.z();
      }
      // The first point of the history: f(t0) = ũ − v.
      const double fa = faxen * store_.radius[p] * store_.radius[p];
      for (int d = 0; d < 3; ++d) {
        w->slip[d][i] = b.u[d][i] + (model_.forces.faxen ? fa * b.lap[d][i] : 0.0) - v[d];
      }
    }
    compute_forces(g, count, *w);
    for (std::size_t p = g; p < g + count; ++p) {
      store_.fx_old[p] = store_.fx[p];
      store_.fy_old[p] = store_.fy[p];
      store_.fz_old[p] = store_.fz[p];
    }
    if (c.history) c.history->start(first, count, w->slip[0], w->slip[1], w->slip[2]);
  }
  c.active = true;
  c.steps_taken = 0;
}

void MreIntegrator::activate_due_cohorts() {
  for (auto& c : cohorts_) {
    if (!c->active && c->release.time <= time() + 0.5 * dt_) {
      activate(*c);
      active_ = c->first + c->count;
    }
  }
}

void MreIntegrator::sample_flow(std::size_t first_particle, std::size_t count, double t,
                                Scratch& w) {
  // The flow updates the hosts and may mark particles as outside its domain.
  const flows::PointHosts hosts{store_.host.data() + first_particle,
                                store_.status.data() + first_particle};
  flows::FlowNeeds needs = needs_of(model_.forces);
  // Two-way coupling (a store that records the drag): α_f and the particles' source too.
  needs.fluid_fraction = needs.fluid_fraction || store_.records_drag();
  flow_.sample_block_hosted(count, store_.x.data() + first_particle,
                            store_.y.data() + first_particle, store_.z.data() + first_particle, t,
                            needs, w.flow, hosts);
  if (needs.fluid_fraction && !flow_.provides_fluid_fraction()) {
    // A flow without a disperse phase (one-way coupling, analytic flows): α_f ≡ 1.
    std::fill_n(w.flow.fraction, count, 1.0);
    for (auto& g : w.flow.grad_fraction) std::fill_n(g, count, 0.0);
    for (auto& a : w.flow.source_acceleration) std::fill_n(a, count, 0.0);
  }
}

// Steps 1–4 of a time step for one block: position, flow, history and velocity at t_{k+1}.
void MreIntegrator::advance_motion(Cohort& c, std::size_t first, std::size_t count, double t_new,
                                   Scratch& w) {
  if (c.release.fixed) {
    hold_in_place(c, first, count, t_new, w);
    return;
  }
  const ForceModel& forces = model_.forces;
  const FluidProperties& fluid = model_.fluid;
  const std::size_t g = c.first + first;
  const double dt = dt_;
  ParticleStore& s = store_;

  // 1. Position (Eq. 3.55 for the first step, Eq. 3.56 after).
  const bool first_step = c.steps_taken == 0;
  const double now = first_step ? 1.0 : 1.5;
  const double before = first_step ? 0.0 : 0.5;
  double* x = s.x.data() + g;
  double* y = s.y.data() + g;
  double* z = s.z.data() + g;
  double* vx = s.vx.data() + g;
  double* vy = s.vy.data() + g;
  double* vz = s.vz.data() + g;
  double* vxo = s.vx_old.data() + g;
  double* vyo = s.vy_old.data() + g;
  double* vzo = s.vz_old.data() + g;
  const std::uint8_t* status = s.status.data() + g;
  constexpr std::uint8_t kLastMoving = static_cast<std::uint8_t>(ParticleStatus::outside);
  // Blocks without retired particles (the usual case) take loops without the per-particle
  // blend that keeps a retired particle's state.
  const bool all_moving =
      std::all_of(status, status + count, [](std::uint8_t st) { return st <= kLastMoving; });
  // Periodic directions wrap into [origin, origin + period); a zero inverse period leaves a
  // direction alone (floor(0) = 0).
  const flows::Periodicity periodic = flow_.periodicity();
  auto inverse = [](double period) { return period > 0 ? 1.0 / period : 0.0; };
  const double px = periodic.period.x(), py = periodic.period.y(), pz = periodic.period.z();
  const double ipx = inverse(px), ipy = inverse(py), ipz = inverse(pz);
  const double ox = periodic.origin.x(), oy = periodic.origin.y(), oz = periodic.origin.z();
  auto position_loop = [&](auto every_block_particle_moves) {
    constexpr bool all = decltype(every_block_particle_moves)::value;
#pragma omp simd
    for (std::size_t i = 0; i < count; ++i) {
      const bool moves = all || status[i] <= kLastMoving;  // retired particles keep their state
      double nx = x[i] + dt * (now * vx[i] - before * vxo[i]);
      double ny = y[i] + dt * (now * vy[i] - before * vyo[i]);
      double nz = z[i] + dt * (now * vz[i] - before * vzo[i]);
      nx -= px * std::floor((nx - ox) * ipx);
      ny -= py * std::floor((ny - oy) * ipy);
      nz -= pz * std::floor((nz - oz) * ipz);
      x[i] = moves ? nx : x[i];
      y[i] = moves ? ny : y[i];
      z[i] = moves ? nz : z[i];
    }
  };
  if (all_moving) {
    position_loop(std::true_type{});
  } else {
    position_loop(std::false_type{});
  }

  // 2. The flow at the new positions.
  sample_flow(g, count, t_new, w);

  // 3. History quadrature without the newest point, and the weight of the newest point.
  const double w0 = known_history(c, first, count, w);

  // 4. Velocity (Eq. 3.56, semi-implicit: added mass and the newest history point on the left).
  const double sqrt_pi_rho_mu =
      std::sqrt(std::numbers::pi * fluid.density * fluid.dynamic_viscosity());
  const double added_mass = forces.added_mass ? added_mass_coefficient : 0.0;
  const double faxen = forces.faxen ? faxen_drag_factor : 0.0;
  const double history_on = c.history ? 1.0 : 0.0;
  const double* radius = s.radius.data() + g;
  const double* density = s.density.data() + g;
  const double* fx = s.fx.data() + g;
  const double* fy = s.fy.data() + g;
  const double* fz = s.fz.data() + g;
  const double* fxo = s.fx_old.data() + g;
  const double* fyo = s.fy_old.data() + g;
  const double* fzo = s.fz_old.data() + g;
  double* ix = s.ix.data() + g;
  double* iy = s.iy.data() + g;
  double* iz = s.iz.data() + g;
  const FlowBlock& b = w.flow;
  const double rho_f = fluid.density;
  // One instance of the loop with the Faxén Laplacian and one without: no branch in the loop,
  // which the compiler then vectorizes.
  auto velocity_loop = [&](auto with_laplacian, auto every_block_particle_moves) {
    constexpr bool laplacian = decltype(with_laplacian)::value;
    constexpr bool all = decltype(every_block_particle_moves)::value;
#pragma omp simd
    for (std::size_t i = 0; i < count; ++i) {
      const double a = radius[i];
      const double volume = core::sphere_volume(a);
      const double mass = (density[i] + added_mass * rho_f) * volume;  // m_p + C_A m_f
      const double cb = history_on * 6.0 * a * a * sqrt_pi_rho_mu;     // C_B
      const double fa = faxen * a * a;
      const double inv = 1.0 / (mass + cb * w0);
      double utx = b.u[0][i];
      double uty = b.u[1][i];
      double utz = b.u[2][i];
      if constexpr (laplacian) {
        utx += fa * b.lap[0][i];
        uty += fa * b.lap[1][i];
        utz += fa * b.lap[2][i];
      }
      const double nvx = (mass * vx[i] + cb * (w0 * utx + w.known[0][i] - ix[i]) +
                          dt * (now * fx[i] - before * fxo[i])) *
                         inv;
      const double nvy = (mass * vy[i] + cb * (w0 * uty + w.known[1][i] - iy[i]) +
                          dt * (now * fy[i] - before * fyo[i])) *
                         inv;
      const double nvz = (mass * vz[i] + cb * (w0 * utz + w.known[2][i] - iz[i]) +
                          dt * (now * fz[i] - before * fzo[i])) *
                         inv;
      const bool moves = all || status[i] <= kLastMoving;
      w.slip[0][i] = moves ? utx - nvx : 0.0;
      w.slip[1][i] = moves ? uty - nvy : 0.0;
      w.slip[2][i] = moves ? utz - nvz : 0.0;
      ix[i] = moves ? w0 * w.slip[0][i] + w.known[0][i] : ix[i];
      iy[i] = moves ? w0 * w.slip[1][i] + w.known[1][i] : iy[i];
      iz[i] = moves ? w0 * w.slip[2][i] + w.known[2][i] : iz[i];
      vxo[i] = moves ? vx[i] : vxo[i];
      vyo[i] = moves ? vy[i] : vyo[i];
      vzo[i] = moves ? vz[i] : vzo[i];
      vx[i] = moves ? nvx : vx[i];
      vy[i] = moves ? nvy : vy[i];
      vz[i] = moves ? nvz : vz[i];
    }
  };
  if (forces.faxen) {
    if (all_moving) {
      velocity_loop(std::true_type{}, std::true_type{});
    } else {
      velocity_loop(std::true_type{}, std::false_type{});
    }
  } else if (all_moving) {
    velocity_loop(std::false_type{}, std::true_type{});
  } else {
    velocity_loop(std::false_type{}, std::false_type{});
  }
  if (c.history) c.history->store(first, count, w.slip[0], w.slip[1], w.slip[2]);
}

// The history quadrature without the newest point into w.known (0 without history), and the
// weight w_0 of the newest point, which it returns.
double MreIntegrator::known_history(Cohort& c, std::size_t first, std::size_t count, Scratch& w) {
  if (!c.history) {
    for (auto& k : w.known) std::fill_n(k, count, 0.0);
    return 0.0;
  }
  const double w0 = c.history->current_weight();
  c.history->known_part(first, count, w.known[0], w.known[1], w.known[2]);
  return w0;
}

// Steps 2–4 for a block of fixed particles (Release::fixed): r and v stay; the flow at t_{k+1}
// and the history of the slip ũ − v (I_{k+1} = w_0 (ũ_{k+1} − v) + K_{k+1}) advance as for a
// moving particle, so that the forces of step 6 are those on a particle at rest in the flow.
void MreIntegrator::hold_in_place(Cohort& c, std::size_t first, std::size_t count, double t_new,
                                  Scratch& w) {
  const std::size_t g = c.first + first;
  ParticleStore& s = store_;
  sample_flow(g, count, t_new, w);
  const double w0 = known_history(c, first, count, w);
  const bool faxen = model_.forces.faxen;
  const std::array<const double*, 3> v{s.vx.data() + g, s.vy.data() + g, s.vz.data() + g};
  const std::array<double*, 3> v_old{s.vx_old.data() + g, s.vy_old.data() + g,
                                     s.vz_old.data() + g};
  const std::array<double*, 3> integral{s.ix.data() + g, s.iy.data() + g, s.iz.data() + g};
  for (int d = 0; d < 3; ++d) {
    for (std::size_t i = 0; i < count; ++i) {
      const double a = s.radius[g + i];
      const double faxen_term = faxen ? faxen_drag_factor * a * a * w.flow.lap[d][i] : 0.0;
      w.slip[d][i] = w.flow.u[d][i] + faxen_term - v[d][i];
      integral[d][i] = w0 * w.slip[d][i] + w.known[d][i];
      v_old[d][i] = v[d][i];
    }
  }
  if (c.history) c.history->store(first, count, w.slip[0], w.slip[1], w.slip[2]);
}

// Steps 5–6 for one block: rotation, and the forces without history F_NH at t_{k+1} for the next
// step. The scratch must hold the flow at the block's positions at t_{k+1}.
void MreIntegrator::update_forces(Cohort& c, std::size_t first, std::size_t count, Scratch& w) {
  const std::size_t g = c.first + first;
  if (!c.release.fixed) rotate(g, count, w);
  compute_forces(g, count, w);
}

void MreIntegrator::rotate(std::size_t g, std::size_t count, const Scratch& w) {
  const ForceModel& forces = model_.forces;
  const FluidProperties& fluid = model_.fluid;
  const double dt = dt_;
  ParticleStore& s = store_;
  const FlowBlock& b = w.flow;
  const double* radius = s.radius.data() + g;
  const double* density = s.density.data() + g;
  const bool external = s.has_external_forces();

  // 5. Rotation: I_p dΩ/dt = E − c Ω + T_ext with the linear torque law (Rubinow–Keller:
  //    c = 8πμa³, E = c ω/2), trapezoidal rule (second order, A-stable).
  if (s.tracks_rotation()) {
    const double mu = fluid.dynamic_viscosity();
    for (std::size_t i = 0; i < count; ++i) {
      const std::size_t p = g + i;
      if (!s.moving(p)) continue;
      const Vec3 vorticity = block_vorticity(b, i);
      const Vec3 old_vorticity(s.ox_old[p], s.oy_old[p], s.oz_old[p]);
      const LinearTorque now_torque = hydrodynamic_torque(forces.torque, vorticity, radius[i], mu);
      const LinearTorque old_torque =
          hydrodynamic_torque(forces.torque, old_vorticity, radius[i], mu);
      Vec3 explicit_sum = old_torque.explicit_part + now_torque.explicit_part;
      if (external) {
        explicit_sum += Vec3(s.ext_tx_old[p] + s.ext_tx[p], s.ext_ty_old[p] + s.ext_ty[p],
                             s.ext_tz_old[p] + s.ext_tz[p]);
      }
      const double h = 0.5 * dt / sphere_inertia(radius[i], density[i]);
      const Vec3 spin = (Vec3(s.wx[p], s.wy[p], s.wz[p]) * (1.0 - h * old_torque.coefficient) +
                         h * explicit_sum) /
                        (1.0 + h * now_torque.coefficient);
      s.wx[p] = spin.x();
      s.wy[p] = spin.y();
      s.wz[p] = spin.z();
      s.ox_old[p] = vorticity.x();
      s.oy_old[p] = vorticity.y();
      s.oz_old[p] = vorticity.z();
    }
  }
}

// Inlined into its callers: with the dense drag laws the registry has 11 laws (22 instances of
// the force loop), past GCC's inlining limits, and the call costs 10 % of a history-free step at
// 10⁶ particles (bench_mre, BM_CellularFlowStep/1000000/0: 0.39–0.42 of STREAM against
// 0.45–0.46 inlined, interleaved on one host).
__attribute__((always_inline)) inline void MreIntegrator::compute_forces(std::size_t g,
                                                                         std::size_t count,
                                                                         const Scratch& w) {
  const ForceModel& forces = model_.forces;
  const FluidProperties& fluid = model_.fluid;
  ParticleStore& s = store_;
  const FlowBlock& b = w.flow;
  const double* radius = s.radius.data() + g;
  const double* density = s.density.data() + g;
  const bool external = s.has_external_forces();

  // 6. F_NH (thesis Eq. 3.50–3.51): weight and buoyancy, undisturbed flow, explicit added mass,
  //    drag with the Faxén slip; then lift. Structure of arrays, vectorizable but for the
  //    drag correlation.
  const double* vx = s.vx.data() + g;
  const double* vy = s.vy.data() + g;
  const double* vz = s.vz.data() + g;
  double* fx = s.fx.data() + g;
  double* fy = s.fy.data() + g;
  double* fz = s.fz.data() + g;
  double* fxo = s.fx_old.data() + g;
  double* fyo = s.fy_old.data() + g;
  double* fzo = s.fz_old.data() + g;
  const double rho_f = fluid.density;
  const double nu = fluid.kinematic_viscosity;
  const double mu = fluid.dynamic_viscosity();
  const double buoyancy = forces.buoyancy ? 1.0 : 0.0;
  const double undisturbed = forces.undisturbed_flow ? 1.0 : 0.0;
  const double added_mass = forces.added_mass ? 1.0 : 0.0;  // C_A is in the force's function
  const Vec3 gravity = forces.gravity;
  const ParticleShape shape{forces.sphericity, 1.0};
  // The forces of particles/forces/ (the functions the force tests check), per component. One
  // instance of the loop per drag law (the law's f(Re_d) inlined; Stokes' f = 1 vectorizes) and
  // per Faxén choice: no branch in the loop.
  double* drag_x = s.records_drag() ? s.drag_x.data() + g : nullptr;
  double* drag_y = s.records_drag() ? s.drag_y.data() + g : nullptr;
  double* drag_rate_out = s.records_drag() ? s.drag_rate.data() + g : nullptr;
  double* drag_z = s.records_drag() ? s.drag_z.data() + g : nullptr;
  // Set II: F_U goes back to the fluid too, and is α_f times set I's (see set_record_drag).
  const double stress_share = fed_back_ == FedBackForce::drag_and_stress ? 1.0 : 0.0;
  auto force_loop = [&](auto drag_law, auto with_laplacian, auto record_drag) {
    constexpr bool laplacian = decltype(with_laplacian)::value;
    constexpr bool dense = decltype(drag_law)::info.uses_fluid_fraction;
    constexpr bool record = decltype(record_drag)::value;
#pragma omp simd
    for (std::size_t i = 0; i < count; ++i) {
      const double a = radius[i];
      const double volume = core::sphere_volume(a);
      const double particle_mass = density[i] * volume;
      const double fluid_mass = rho_f * volume;
      double slip[3], force[3];
      for (int d = 0; d < 3; ++d) {
        const double u = b.u[d][i], v = d == 0 ? vx[i] : d == 1 ? vy[i] : vz[i];
        slip[d] = laplacian ? faxen_slip(u, v, a, b.lap[d][i]) : u - v;
      }
      const double speed = std::sqrt(slip[0] * slip[0] + slip[1] * slip[1] + slip[2] * slip[2]);
      const double alpha = dense ? b.fraction[i] : 1.0;  // α_f at the particle (dense laws)
      const double drag =
          drag_rate(drag_law, shape, mu, a, diameter_reynolds_number(a, speed, nu), alpha);
      // Two-way: the share of the fluid's stress divergence −∇p/ρ_f in Du/Dt − s/(α_f ρ_f):
      // 1 (set I), α_f (set II).
      const double stress_fraction = record ? 1.0 + stress_share * (b.fraction[i] - 1.0) : 1.0;
      double fed_back[3];
      for (int d = 0; d < 3; ++d) {
        const double acceleration = b.du_dt[d][i];
        // Two-way (thesis Eqs. 4.127–4.128): F_U = V_p ∇·σ_f, the fluid's stress divergence
        // from its momentum equation, without the particles' source: the pressure gradient the
        // particles' drag builds up in the fluid pushes on every particle.
        const double undisturbed_acceleration =
            record ? stress_fraction * (acceleration - b.source_acceleration[d][i]) : acceleration;
        const double stress =
            undisturbed_flow_force(undisturbed * fluid_mass, undisturbed_acceleration);
        const double added = laplacian
                                 ? added_mass_explicit_force(added_mass * fluid_mass, a,
                                                             acceleration, b.dlap_dt[d][i])
                                 : added_mass_explicit_force(added_mass * fluid_mass, acceleration);
        force[d] = weight_minus_buoyancy(particle_mass, buoyancy * fluid_mass, gravity[d]) +
                   stress + added + drag * slip[d];
        fed_back[d] = drag * slip[d] + stress_share * stress;
      }
      if constexpr (record) {
        drag_x[i] = fed_back[0];
        drag_y[i] = fed_back[1];
        drag_z[i] = fed_back[2];
        drag_rate_out[i] = drag;
      }
      fxo[i] = fx[i];
      fyo[i] = fy[i];
      fzo[i] = fz[i];
      fx[i] = force[0];
      fy[i] = force[1];
      fz[i] = force[2];
    }
  };
  forces.drag.visit([&](auto drag_law) {
    if (s.records_drag()) {
      if (forces.faxen) {
        force_loop(drag_law, std::true_type{}, std::true_type{});
      } else {
        force_loop(drag_law, std::false_type{}, std::true_type{});
      }
    } else if (forces.faxen) {
      force_loop(drag_law, std::true_type{}, std::false_type{});
    } else {
      force_loop(drag_law, std::false_type{}, std::false_type{});
    }
  });
  if (!forces.shear_lift.is<NoLift>() || !forces.spin_lift.is<NoLift>()) {
    const bool spin = s.tracks_rotation();
    for (std::size_t i = 0; i < count; ++i) {
      const std::size_t p = g + i;
      const LiftInput in{Vec3(b.u[0][i] - vx[i], b.u[1][i] - vy[i], b.u[2][i] - vz[i]),
                         block_vorticity(b, i),
                         spin ? Vec3(s.wx[p], s.wy[p], s.wz[p]) : Vec3::Zero(),
                         radius[i],
                         rho_f,
                         nu};
      const Vec3 lift = lift_force(forces.shear_lift, in) + lift_force(forces.spin_lift, in);
      fx[i] += lift.x();
      fy[i] += lift.y();
      fz[i] += lift.z();
    }
  }
  if (external) {
    for (std::size_t i = 0; i < count; ++i) {
      fx[i] += s.ext_fx[g + i];
      fy[i] += s.ext_fy[g + i];
      fz[i] += s.ext_fz[g + i];
    }
  }
}

void MreIntegrator::prepare() {
  if (!cohorts_.empty()) return;
  std::vector<Release> releases = pending_;
  std::stable_sort(releases.begin(), releases.end(),
                   [](const Release& a, const Release& b) { return a.time < b.time; });
  std::size_t total = 0;
  for (const Release& r : releases) total += r.positions.size();
  const bool rotation =
      tracks_rotation(model_.forces) || (external_ != nullptr && external_->has_torques());
  store_.resize(total, rotation, external_ != nullptr, record_drag_);
  std::size_t next = 0;
  for (const Release& r : releases) {
    auto c = std::make_unique<Cohort>();
    c->first = next;
    c->count = r.positions.size();
    c->release = r;
    if (!r.radii.empty() && r.radii.size() != r.positions.size()) {
      throw std::invalid_argument("MreIntegrator: a release has radii for " +
                                  std::to_string(r.radii.size()) + " particles and " +
                                  std::to_string(r.positions.size()) + " positions");
    }
    for (std::size_t i = 0; i < c->count; ++i) {
      store_.radius[next + i] = r.radii.empty() ? r.radius : r.radii[i];
      store_.density[next + i] = r.density;
      store_.id[next + i] = static_cast<std::int64_t>(next + i);
    }
    next += c->count;
    cohorts_.push_back(std::move(c));
  }
  activate_due_cohorts();
  if (external_) start_external_forces_serially();
}

void MreIntegrator::restart_with_new_flow() {
  prepare();
  if (step_ != 0) {
    throw std::logic_error("MreIntegrator::restart_with_new_flow: only before the first step");
  }
  for (auto& c : cohorts_) {
    if (!c->active) continue;
    activate(*c);  // the same positions: the contact forces of the start stay valid
    c->external_started = false;
  }
  if (external_) add_external_to_new_cohorts();
}

void MreIntegrator::start_external_forces_serially() {
  // Before the first step: the contact forces of the released particles join their F_NH,0.
#pragma omp parallel
  external_->compute(store_, active_, time());
  add_external_to_new_cohorts();
}

void MreIntegrator::add_external_to_new_cohorts() {
  for (auto& c : cohorts_) {
    if (!c->active || c->external_started) continue;
    for (std::size_t p = c->first; p < c->first + c->count; ++p) {
      store_.fx[p] += store_.ext_fx[p];
      store_.fy[p] += store_.ext_fy[p];
      store_.fz[p] += store_.ext_fz[p];
      store_.fx_old[p] = store_.fx[p];
      store_.fy_old[p] = store_.fy[p];
      store_.fz_old[p] = store_.fz[p];
      if (store_.tracks_rotation()) {
        store_.ext_tx_old[p] = store_.ext_tx[p];
        store_.ext_ty_old[p] = store_.ext_ty[p];
        store_.ext_tz_old[p] = store_.ext_tz[p];
      }
    }
    c->external_started = true;
  }
}

void MreIntegrator::update_blocks() {
  if (blocks_for_active_ == active_ && blocks_for_retired_ == retired_) return;
  // Blocks with a moving particle (retired particles take no time once their whole block is
  // retired).
  blocks_.clear();
  for (auto& c : cohorts_) {
    if (!c->active) continue;
    for (std::size_t f = 0; f < c->count; f += kBlock) {
      const std::size_t n = std::min(kBlock, c->count - f);
      bool any_moving = false;
      for (std::size_t p = c->first + f; p < c->first + f + n && !any_moving; ++p) {
        any_moving = store_.moving(p);
      }
      if (any_moving) blocks_.push_back({c.get(), f, n});
    }
  }
  blocks_for_active_ = active_;
  blocks_for_retired_ = retired_;
}

void MreIntegrator::run(double end_time, const StepObserver& after_step) {
  prepare();
  bool stop = false;
  std::exception_ptr failure;
  double t_new = 0;
  const bool external = external_ != nullptr;
  const bool rotation = store_.tracks_rotation();
  // A thread needs a few blocks of work per step to pay for the barriers between steps.
  const int total_blocks = static_cast<int>((store_.size() + kBlock - 1) / kBlock);
  const int threads = std::clamp(total_blocks / 4, 1, omp_get_max_threads());
  if (scratch_.size() < static_cast<std::size_t>(threads)) scratch_.resize(threads);

  // The steps, run by every thread of the team (the worksharing directives inside are orphaned:
  // they bind to the team, or to the one thread when there is no team).
  auto steps = [&] {
    // Each thread makes its own work space on first use (first touch: in its memory).
    std::unique_ptr<Scratch>& own = scratch_[static_cast<std::size_t>(omp_get_thread_num())];
    if (!own) own = std::make_unique<Scratch>();
    Scratch* scratch = own.get();
    while (true) {
#pragma omp single
      {
        try {
          stop = stop || time() >= end_time - 0.5 * dt_;
          if (!stop) {
            const std::size_t before = active_;
            activate_due_cohorts();
            if (external && active_ != before) add_external_to_new_cohorts();
            update_blocks();
            for (auto& c : cohorts_) {
              if (c->active && c->history) c->history->advance();
            }
            t_new = start_time_ + static_cast<double>(step_ + 1) * dt_;
          }
        } catch (...) {
          failure = std::current_exception();
          stop = true;
        }
      }
      if (stop) break;
      const std::vector<BlockRef>& blocks = blocks_;
      if (!external) {
        // One pass per block: everything of the step while the block is in cache.
#pragma omp for schedule(static)
        for (std::size_t k = 0; k < blocks.size(); ++k) {
          advance_motion(*blocks[k].cohort, blocks[k].first, blocks[k].count, t_new, *scratch);
          update_forces(*blocks[k].cohort, blocks[k].first, blocks[k].count, *scratch);
        }
      } else {
        // Contacts need every particle at t_{k+1}: motion of all blocks, then the external
        // forces, then F_NH (the flow is sampled again: the scratch holds one block only).
#pragma omp for schedule(static)
        for (std::size_t k = 0; k < blocks.size(); ++k) {
          advance_motion(*blocks[k].cohort, blocks[k].first, blocks[k].count, t_new, *scratch);
        }
        if (rotation) {
#pragma omp for schedule(static)
          for (std::size_t p = 0; p < active_; ++p) {
            store_.ext_tx_old[p] = store_.ext_tx[p];
            store_.ext_ty_old[p] = store_.ext_ty[p];
            store_.ext_tz_old[p] = store_.ext_tz[p];
          }
        }
        external_->compute(store_, active_, t_new);
#pragma omp barrier
#pragma omp for schedule(static)
        for (std::size_t k = 0; k < blocks.size(); ++k) {
          const BlockRef& r = blocks[k];
          sample_flow(r.cohort->first + r.first, r.count, t_new, *scratch);
          update_forces(*r.cohort, r.first, r.count, *scratch);
        }
      }
#pragma omp single
      {
        try {
          for (auto& c : cohorts_) {
            if (!c->active) continue;
            if (c->history) c->history->finish_step();
            ++c->steps_taken;
          }
          ++step_;
          if (!after_step(*this)) stop = true;
        } catch (...) {
          failure = std::current_exception();
          stop = true;
        }
      }
    }
  };
  // One thread (few particles): no parallel region to start every step.
  if (threads > 1) {
#pragma omp parallel num_threads(threads)
    steps();
  } else {
    steps();
  }
  if (failure) std::rethrow_exception(failure);
}

}  // namespace riley::particles
