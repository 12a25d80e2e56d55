// Element loops of the fluid solver: the system matrix and right-hand side, the effective
// viscosities, the OSS projections and the dynamic subscales. Loops that add to nodes use the
// owner-computes partition (element_partition.hpp): race-free and deterministic.
#include <omp.h>

#include <algorithm>

#include "fem/fluid_solver_impl.hpp"
#include "fem/navier_stokes_kernel.hpp"
#include "fem/parallel.hpp"
#include "fem/quadrature.hpp"

namespace riley::fem {
namespace {

template <int Dim>
ElementGeometry<Dim> gather_geometry(const mesh::Mesh& mesh, Index e) {
  ElementGeometry<Dim> g;
  const std::size_t base = 3 * static_cast<std::size_t>(e) * (Dim + 1);
  for (int a = 0; a <= Dim; ++a) {
    for (int i = 0; i < Dim; ++i) g.gradients(i, a) = mesh.shape_gradients[base + 3 * a + i];
  }
  g.volume = mesh.element_volumes[e];
  g.size = mesh.element_sizes[e];
  return g;
}

template <int Dim>
ElementFields<Dim> gather_fields(const FluidSolver::Impl& s, Index e,
                                 std::span<const Index> nodes) {
  constexpr int B = Dim + 1;
  ElementFields<Dim> f;
  const bool oss = s.settings.stabilization == Stabilization::oss;
  for (int a = 0; a <= Dim; ++a) {
    const std::size_t node = static_cast<std::size_t>(nodes[a]);
    for (int i = 0; i < Dim; ++i) {
      f.convection(i, a) = s.unknowns[node * B + i];
      f.history(i, a) = s.history[node * Dim + i];
      f.body_force(i, a) = s.body_force[node * Dim + i];
      if (oss) f.momentum_projection(i, a) = s.projections[node * B + i];
    }
    f.fluid_fraction(a) = s.fluid_fraction[node];
    if (!s.reaction.empty()) f.reaction(a) = s.reaction[node];
    if (!s.drag_reference.empty()) {
      for (int i = 0; i < Dim; ++i) f.drag_reference(i, a) = s.drag_reference[node * Dim + i];
    }
    if (oss) f.mass_projection(a) = s.projections[node * B + Dim];
  }
  f.fluid_fraction_rate = s.fluid_fraction_rate[e];
  f.viscosity = s.element_viscosity[e];
  if (!s.viscous_divergence.empty()) {
    for (int i = 0; i < Dim; ++i) {
      f.viscous_divergence(i) = s.viscous_divergence[static_cast<std::size_t>(e) * Dim + i];
    }
  }
  if (!s.old_subscales.empty()) {
    const std::size_t per_element = degree2_rule<Dim>().size() * Dim;
    f.old_subscale = std::span<const double>(
        s.old_subscales.data() + per_element * static_cast<std::size_t>(e), per_element);
  }
  return f;
}

template <int Dim>
KernelSettings kernel_settings(const FluidSolver::Impl& s, const BossakCoefficients& c,
                               bool steady) {
  KernelSettings k;
  k.stabilization = s.settings.stabilization;
  k.dynamic_subscales = s.settings.dynamic_subscales && !steady;
  k.volume_averaged = s.settings.volume_averaged;
  k.whole_pressure_gradient = s.settings.volume_averaged && s.settings.whole_pressure_gradient;
  k.mass_factor = steady ? 0.0 : c.mass_factor;
  k.time_step = c.time_step;
  // The linearized drag σ (u − u*) of a transient step (a steady solve has no step over which
  // the particles' force would change: it keeps the explicit force).
  k.implicit_drag = s.implicit_drag && !steady && !s.reaction.empty();
  k.constants = s.settings.constants;
  return k;
}

// The nodes a thread owns in the owner-computes partition: it alone adds to their rows.
struct OwnedNodes {
  Index first, last;
  bool contains(Index node) const { return node >= first && node < last; }
};

// Calls work(e, owned) for every element, in parallel over the owner-computes partition
// (element_partition.hpp): each thread visits the elements touching its nodes and adds only to
// the nodes it owns, so no two threads write the same entry and every sum is taken in the same
// order in every run.
template <class ElementWork>
void for_each_owned_element(FluidSolver::Impl& s, ElementWork&& work) {
  s.refresh_partition();
  const ElementPartition& partition = s.partition;
#pragma omp parallel num_threads(partition.threads())
  {
    const int t = omp_get_thread_num();
    const OwnedNodes owned{partition.node_begin(t), partition.node_begin(t + 1)};
    for (const Index e : partition.elements(t)) work(e, owned);
  }
}

template <int Dim>
void assemble_navier_stokes(FluidSolver::Impl& s, const BossakCoefficients& c, bool steady) {
  constexpr int B = Dim + 1;
  const KernelSettings settings = kernel_settings<Dim>(s, c, steady);
  s.matrix.set_zero();
  std::fill(s.rhs.begin(), s.rhs.end(), 0.0);
  for_each_owned_element(s, [&](Index e, const OwnedNodes& owned) {
    const auto nodes = s.mesh.element_nodes(e);
    const ElementGeometry<Dim> geometry = gather_geometry<Dim>(s.mesh, e);
    const ElementFields<Dim> fields = gather_fields<Dim>(s, e, nodes);
    ElementSystem<Dim> system;
    navier_stokes_element<Dim>(geometry, fields, settings, system);
    s.matrix.add_element_rows(nodes, s.positions.of(e), system.matrix.data(), owned.first,
                              owned.last);
    for (int a = 0; a <= Dim; ++a) {
      if (!owned.contains(nodes[a])) continue;
      double* target = s.rhs.data() + static_cast<std::size_t>(nodes[a]) * B;
      for (int i = 0; i < B; ++i) target[i] += system.rhs(a * B + i);
    }
  });
}

template <int Dim>
void compute_viscosities(FluidSolver::Impl& s) {
  constexpr int B = Dim + 1;
  const Index count = s.mesh.element_count();
  const Rheology& rheology = s.settings.rheology;
#pragma omp parallel for schedule(static) if (static_cast <std::size_t>(count) >= kParallelElements)
  for (Index e = 0; e < count; ++e) {
    const auto nodes = s.mesh.element_nodes(e);
    Mat3 gradient = Mat3::Zero();  // G(i, j) = ∂u_i/∂x_j, constant on a P1 element
    for (int a = 0; a <= Dim; ++a) {
      const Vec3 grad_n = s.mesh.shape_gradient(e, a);
      for (int i = 0; i < Dim; ++i) {
        gradient.row(i) += s.unknowns[static_cast<std::size_t>(nodes[a]) * B + i] * grad_n;
      }
    }
    s.element_viscosity[e] = rheology.kinematic_viscosity(shear_rate(gradient));
  }
}

// π_mom = Π(a·∇u + π∇p) (π = 1, or 1/α_f with the whole pressure gradient), π_mass = Π(α_f ∇·u + u·∇α_f + ∂α_f/∂t): L² projections of the
// previous iterate (thesis Eq. (4.47), staggered). The mass residual is that of Eq. (4.132)
// whole: its source ∂α_f/∂t is constant per element, not a P1 field, and Π⊥ of it is not 0
// (navier_stokes_kernel.hpp). The loads ∫ N^a r are assembled here.
template <int Dim>
void assemble_projection_loads(FluidSolver::Impl& s) {
  constexpr int B = Dim + 1;
  std::fill(s.projection_load.begin(), s.projection_load.end(), 0.0);
  const auto rule = degree2_rule<Dim>();
  const bool whole_gradient = s.settings.volume_averaged && s.settings.whole_pressure_gradient;
  for_each_owned_element(s, [&](Index e, const OwnedNodes& owned) {
    const auto nodes = s.mesh.element_nodes(e);
    const ElementGeometry<Dim> g = gather_geometry<Dim>(s.mesh, e);
    Eigen::Matrix<double, Dim, Dim + 1> u;
    Eigen::Matrix<double, 1, Dim + 1> p, alpha;
    for (int a = 0; a <= Dim; ++a) {
      const std::size_t node = static_cast<std::size_t>(nodes[a]);
      for (int i = 0; i < Dim; ++i) u(i, a) = s.unknowns[node * B + i];
      p(a) = s.unknowns[node * B + Dim];
      alpha(a) = s.fluid_fraction[node];
    }
    const Eigen::Matrix<double, Dim, Dim> grad_u = u * g.gradients.transpose();
    const Eigen::Matrix<double, Dim, 1> grad_p = g.gradients * p.transpose();
    const Eigen::Matrix<double, Dim, 1> grad_alpha = g.gradients * alpha.transpose();
    const double alpha_rate = s.fluid_fraction_rate[e];
    Eigen::Matrix<double, Dim, Dim + 1> mom = Eigen::Matrix<double, Dim, Dim + 1>::Zero();
    Eigen::Matrix<double, 1, Dim + 1> mass = Eigen::Matrix<double, 1, Dim + 1>::Zero();
    for (const auto& point : rule) {
      Eigen::Matrix<double, Dim + 1, 1> N;
      for (int a = 0; a <= Dim; ++a) N(a) = point.barycentric[a];
      const double w = point.weight * g.volume;
      const Eigen::Matrix<double, Dim, 1> a_q = u * N;
      // π ∇p: 1/α_f with the whole pressure gradient (set II), as in the kernel's residual.
      const double pressure_factor = whole_gradient ? 1.0 / alpha.dot(N.transpose()) : 1.0;
      const Eigen::Matrix<double, Dim, 1> r_mom = grad_u * a_q + pressure_factor * grad_p;
      const double r_mass =
          alpha.dot(N.transpose()) * grad_u.trace() + a_q.dot(grad_alpha) + alpha_rate;
      mom += w * r_mom * N.transpose();
      mass += w * r_mass * N.transpose();
    }
    for (int a = 0; a <= Dim; ++a) {
      if (!owned.contains(nodes[a])) continue;
      double* load = s.projection_load.data() + static_cast<std::size_t>(nodes[a]) * B;
      for (int i = 0; i < Dim; ++i) load[i] += mom(i, a);
      load[Dim] += mass(a);
    }
  });
}

// Loads ∫ N^a 2ν∇ˢu_h of the viscous stress (constant per element: |K|/(d+1) per node).
template <int Dim>
void assemble_stress_loads(FluidSolver::Impl& s) {
  constexpr int B = Dim + 1;
  constexpr int D2 = Dim * Dim;
  std::fill(s.stress_load.begin(), s.stress_load.end(), 0.0);
  for_each_owned_element(s, [&](Index e, const OwnedNodes& owned) {
    const auto nodes = s.mesh.element_nodes(e);
    const ElementGeometry<Dim> g = gather_geometry<Dim>(s.mesh, e);
    Eigen::Matrix<double, Dim, Dim + 1> u;
    for (int a = 0; a <= Dim; ++a) {
      for (int i = 0; i < Dim; ++i)
        u(i, a) = s.unknowns[static_cast<std::size_t>(nodes[a]) * B + i];
    }
    const Eigen::Matrix<double, Dim, Dim> grad_u = u * g.gradients.transpose();
    Eigen::Matrix<double, Dim, Dim> stress = s.element_viscosity[e] * (grad_u + grad_u.transpose());
    // Volume-averaged form: the viscous stress of thesis Eq. (4.124), 2ν(∇ˢu − (1/3)(∇·u) I),
    // whose divergence is the viscous term of Eq. (4.131) (∇·u ≠ 0 where α_f varies).
    if (s.settings.volume_averaged) {
      stress.diagonal().array() -= (2.0 / 3.0) * s.element_viscosity[e] * grad_u.trace();
    }
    const double share = g.volume / (Dim + 1);
    for (int a = 0; a <= Dim; ++a) {
      if (!owned.contains(nodes[a])) continue;
      double* load = s.stress_load.data() + static_cast<std::size_t>(nodes[a]) * D2;
      for (int i = 0; i < Dim; ++i) {
        for (int j = 0; j < Dim; ++j) load[i * Dim + j] += share * stress(i, j);
      }
    }
  });
}

// ∇·S̃ per element, S̃ the projected stress: (∇·S̃)_i = Σ_a S̃_ij^a ∂_jN^a.
template <int Dim>
void compute_stress_divergence(FluidSolver::Impl& s) {
  constexpr int D2 = Dim * Dim;
  const Index count = s.mesh.element_count();
#pragma omp parallel for schedule(static) if (static_cast <std::size_t>(count) >= kParallelElements)
  for (Index e = 0; e < count; ++e) {
    const auto nodes = s.mesh.element_nodes(e);
    for (int i = 0; i < Dim; ++i) {
      double div = 0.0;
      for (int a = 0; a <= Dim; ++a) {
        const Vec3 grad_n = s.mesh.shape_gradient(e, a);
        const double* stress = s.stress_projection.data() + static_cast<std::size_t>(nodes[a]) * D2;
        for (int j = 0; j < Dim; ++j) div += stress[i * Dim + j] * grad_n[j];
      }
      s.viscous_divergence[static_cast<std::size_t>(e) * Dim + i] = div;
    }
  }
}

template <int Dim>
void compute_subscales(FluidSolver::Impl& s, const BossakCoefficients& c) {
  constexpr int B = Dim + 1;
  const KernelSettings settings = kernel_settings<Dim>(s, c, false);
  const std::size_t points = degree2_rule<Dim>().size();
  const Index count = s.mesh.element_count();
#pragma omp parallel for schedule(static) if (static_cast <std::size_t>(count) >= kParallelElements)
  for (Index e = 0; e < count; ++e) {
    const auto nodes = s.mesh.element_nodes(e);
    const ElementGeometry<Dim> g = gather_geometry<Dim>(s.mesh, e);
    const ElementFields<Dim> f = gather_fields<Dim>(s, e, nodes);
    Eigen::Matrix<double, Dim, Dim + 1> u;
    Eigen::Matrix<double, 1, Dim + 1> p;
    for (int a = 0; a <= Dim; ++a) {
      const std::size_t node = static_cast<std::size_t>(nodes[a]);
      for (int i = 0; i < Dim; ++i) u(i, a) = s.unknowns[node * B + i];
      p(a) = s.unknowns[node * B + Dim];
    }
    for (std::size_t q = 0; q < points; ++q) {
      const auto value = updated_subscale<Dim>(g, f, settings, u, p, q);
      for (int i = 0; i < Dim; ++i) {
        s.subscales[(static_cast<std::size_t>(e) * points + q) * Dim + i] = value(i);
      }
    }
  }
}

}  // namespace

void FluidSolver::Impl::assemble(const BossakCoefficients& coefficients, bool steady) {
  if (dim == 2) {
    assemble_navier_stokes<2>(*this, coefficients, steady);
  } else {
    assemble_navier_stokes<3>(*this, coefficients, steady);
  }
  add_do_nothing_terms();
}

void FluidSolver::Impl::update_viscosities() {
  if (settings.rheology.is_newtonian()) {
    std::fill(element_viscosity.begin(), element_viscosity.end(), settings.rheology.viscosity);
    return;
  }
  if (dim == 2) {
    compute_viscosities<2>(*this);
  } else {
    compute_viscosities<3>(*this);
  }
}

void FluidSolver::Impl::update_projections() {
  if (settings.stabilization != Stabilization::oss) return;
  if (dim == 2) {
    assemble_projection_loads<2>(*this);
  } else {
    assemble_projection_loads<3>(*this);
  }
  projector->project(projection_load, projections, block);
}

void FluidSolver::Impl::update_viscous_divergence() {
  if (viscous_divergence.empty()) return;
  if (dim == 2) {
    assemble_stress_loads<2>(*this);
  } else {
    assemble_stress_loads<3>(*this);
  }
  projector->project(stress_load, stress_projection, dim * dim);
  if (dim == 2) {
    compute_stress_divergence<2>(*this);
  } else {
    compute_stress_divergence<3>(*this);
  }
}

void FluidSolver::Impl::update_subscales(const BossakCoefficients& coefficients) {
  if (subscales.empty()) return;
  if (dim == 2) {
    compute_subscales<2>(*this, coefficients);
  } else {
    compute_subscales<3>(*this, coefficients);
  }
}

void FluidSolver::Impl::compute_lumped_mass() {
  lumped_mass.assign(static_cast<std::size_t>(mesh.node_count()), 0.0);
  const int n = dim + 1;
  for (Index e = 0; e < mesh.element_count(); ++e) {
    const double share = mesh.element_volumes[e] / n;
    for (const Index node : mesh.element_nodes(e)) lumped_mass[node] += share;
  }
}

}  // namespace riley::fem
