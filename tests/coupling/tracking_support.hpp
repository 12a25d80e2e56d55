#pragma once
// Helpers of the coupling tests: track the same particles through an analytic flow and through
// its nodal values on a mesh (MeshFlow), and compare the end positions.
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "coupling/mesh_flow.hpp"
#include "coupling/nodal_flow_state.hpp"
#include "mesh/box_mesh.hpp"
#include "particles/mre_integrator.hpp"

namespace riley::coupling::testing {

struct TrackedState {
  std::vector<Vec3> positions;
  std::vector<Vec3> velocities;
};

inline TrackedState state_of(const particles::MreIntegrator& m) {
  const particles::ParticleStore& s = m.particles();
  TrackedState state;
  for (std::size_t p = 0; p < m.active_count(); ++p) {
    state.positions.emplace_back(s.x[p], s.y[p], s.z[p]);
    state.velocities.emplace_back(s.vx[p], s.vy[p], s.vz[p]);
  }
  return state;
}

// Tracks `release` through `flow` to `end_time`.
inline TrackedState track(const flows::FlowField& flow, const particles::MreModel& model,
                          const particles::Release& release, double dt, double end_time) {
  particles::MreIntegrator integrator(flow, model, dt);
  integrator.add_release(release);
  integrator.run(end_time, [](const particles::MreIntegrator&) { return true; });
  return state_of(integrator);
}

// Tracks `release` through the nodal values of `analytic` on `mesh`: a steady MeshFlow, or
// (fluid_interval > 0) states every fluid_interval seconds, linear in time between them
// ("updated fluid": the next state is set before the particles advance to it). Every particle
// must stay inside the mesh.
inline TrackedState track_on_mesh(const flows::FlowField& analytic, const mesh::Mesh& mesh,
                                  const particles::MreModel& model,
                                  const particles::Release& release, double dt, double end_time,
                                  double fluid_interval, std::size_t* outside = nullptr) {
  MeshFlow flow(mesh);
  const bool laplacian = model.forces.faxen;
  if (fluid_interval <= 0) {
    flow.set_steady(sample_flow_state(analytic, mesh, 0.0, laplacian));
  } else {
    flow.set_interval(sample_flow_state(analytic, mesh, 0.0, laplacian),
                      sample_flow_state(analytic, mesh, fluid_interval, laplacian));
  }
  particles::MreIntegrator integrator(flow, model, dt);
  integrator.add_release(release);
  integrator.prepare();
  std::size_t left = 0;
  auto count_outside = [&](const particles::MreIntegrator& m) {
    for (std::size_t p = 0; p < m.active_count(); ++p) {
      left += m.particles().status_of(p) == particles::ParticleStatus::outside ? 1 : 0;
    }
    return true;
  };
  if (fluid_interval <= 0) {
    integrator.run(end_time, count_outside);
  } else {
    const long intervals = std::lround(end_time / fluid_interval);
    for (long n = 1; n <= intervals; ++n) {
      const double fluid_time = static_cast<double>(n) * fluid_interval;
      if (n > 1) flow.advance(sample_flow_state(analytic, mesh, fluid_time, laplacian));
      integrator.run(fluid_time, count_outside);
    }
  }
  if (outside != nullptr) *outside = left;
  return state_of(integrator);
}

inline double largest_distance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double largest = 0;
  for (std::size_t i = 0; i < a.size(); ++i) largest = std::max(largest, (a[i] - b[i]).norm());
  return largest;
}

// A jittered (irregular) Kuhn mesh of the cube [lo, hi]³ with n cells per side.
inline mesh::Mesh cube_mesh(int n, double lo, double hi, double jitter = 0.2) {
  mesh::BoxSpec spec;
  spec.cells = {n, n, n};
  spec.lower = Vec3::Constant(lo);
  spec.upper = Vec3::Constant(hi);
  spec.split = mesh::BoxSplit::kuhn_six;
  spec.jitter = jitter;
  spec.seed = 7;
  return mesh::make_box_mesh(spec);
}

}  // namespace riley::coupling::testing
