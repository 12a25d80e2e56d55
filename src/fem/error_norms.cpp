#include "fem/error_norms.hpp"
#include "fem/parallel.hpp"

#include <cmath>

#include "fem/quadrature.hpp"

namespace riley::fem {
namespace {

template <int Dim>
SolutionErrors errors(const FluidSolver& solver, const VectorExpression& velocity,
                      const Expression& pressure, double t, bool remove_mean) {
  const mesh::Mesh& mesh = solver.mesh();
  const auto rule = degree5_rule<Dim>();
  const mesh::Index count = mesh.element_count();
  // Pass 1: means of p_h and p (volume-weighted), if needed.
  double mean_h = 0.0, mean_exact = 0.0, volume = 0.0;
  if (remove_mean) {
#pragma omp parallel for schedule(static) reduction(+ : mean_h, mean_exact, volume) \
    if (static_cast<std::size_t>(count) >= kParallelElements)
    for (mesh::Index e = 0; e < count; ++e) {
      const auto nodes = mesh.element_nodes(e);
      const double vol = mesh.element_volumes[e];
      for (const auto& q : rule) {
        Vec3 x = Vec3::Zero();
        double ph = 0.0;
        for (int a = 0; a <= Dim; ++a) {
          x += q.barycentric[a] * mesh.node(nodes[a]);
          ph += q.barycentric[a] * solver.pressure(nodes[a]);
        }
        mean_h += q.weight * vol * ph;
        mean_exact += q.weight * vol * pressure.evaluate(x.x(), x.y(), x.z(), t);
      }
      volume += vol;
    }
    mean_h /= volume;
    mean_exact /= volume;
  }
  double eu = 0.0, ep = 0.0, nu = 0.0, np = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : eu, ep, nu, np) \
    if (static_cast<std::size_t>(count) >= kParallelElements)
  for (mesh::Index e = 0; e < count; ++e) {
    const auto nodes = mesh.element_nodes(e);
    const double vol = mesh.element_volumes[e];
    for (const auto& q : rule) {
      Vec3 x = Vec3::Zero(), uh = Vec3::Zero();
      double ph = 0.0;
      for (int a = 0; a <= Dim; ++a) {
        x += q.barycentric[a] * mesh.node(nodes[a]);
        uh += q.barycentric[a] * solver.velocity(nodes[a]);
        ph += q.barycentric[a] * solver.pressure(nodes[a]);
      }
      const double w = q.weight * vol;
      for (int i = 0; i < Dim; ++i) {
        const double u = velocity[i].evaluate(x.x(), x.y(), x.z(), t);
        eu += w * (uh[i] - u) * (uh[i] - u);
        nu += w * u * u;
      }
      const double p = pressure.evaluate(x.x(), x.y(), x.z(), t) - mean_exact;
      ph -= mean_h;
      ep += w * (ph - p) * (ph - p);
      np += w * p * p;
    }
  }
  return {std::sqrt(eu), std::sqrt(ep), std::sqrt(nu), std::sqrt(np)};
}

}  // namespace

SolutionErrors solution_errors(const FluidSolver& solver, const VectorExpression& velocity,
                               const Expression& pressure, double t, bool remove_pressure_mean) {
  if (solver.dimension() == 2)
    return errors<2>(solver, velocity, pressure, t, remove_pressure_mean);
  return errors<3>(solver, velocity, pressure, t, remove_pressure_mean);
}

}  // namespace riley::fem
