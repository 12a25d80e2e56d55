#pragma once
// Geometry of one P1 simplex (triangle in the plane z = 0, or tetrahedron), from its vertices.
// Small inline functions: the builder and the point locator call them per element.
#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Geometry>  // cross products

#include "core/vec.hpp"

namespace riley::mesh {

// Signed area of the triangle (x0, x1, x2) in the xy plane: > 0 when counter-clockwise.
inline double signed_triangle_area(const Vec3& x0, const Vec3& x1, const Vec3& x2) {
  return 0.5 * ((x1.x() - x0.x()) * (x2.y() - x0.y()) - (x2.x() - x0.x()) * (x1.y() - x0.y()));
}

// Signed volume of the tetrahedron (x0..x3): > 0 when x3 is on the side of the face (x0, x1, x2)
// the right-hand rule points to (gmsh's orientation).
inline double signed_tetrahedron_volume(const Vec3& x0, const Vec3& x1, const Vec3& x2,
                                        const Vec3& x3) {
  return (x1 - x0).cross(x2 - x0).dot(x3 - x0) / 6.0;
}

// Gradients of the barycentric coordinates (P1 shape functions) of a simplex of positive
// volume. With J = [x1 - x0, ..., x_d - x0] (columns), ∇N_i (i ≥ 1) is row i - 1 of J⁻¹ and
// ∇N_0 = -Σ ∇N_i (the N_i sum to one).
template <int Dimension>
std::array<Vec3, Dimension + 1> barycentric_gradients(const std::array<Vec3, Dimension + 1>& x) {
  std::array<Vec3, Dimension + 1> g{};
  if constexpr (Dimension == 2) {
    const Vec3 a = x[1] - x[0];
    const Vec3 b = x[2] - x[0];
    const double det = a.x() * b.y() - b.x() * a.y();
    g[1] = Vec3(b.y(), -b.x(), 0.0) / det;
    g[2] = Vec3(-a.y(), a.x(), 0.0) / det;
  } else {
    const Vec3 a = x[1] - x[0];
    const Vec3 b = x[2] - x[0];
    const Vec3 c = x[3] - x[0];
    const double det = a.cross(b).dot(c);
    // Rows of J⁻¹ are the cross products of the other two columns over det(J).
    g[1] = b.cross(c) / det;
    g[2] = c.cross(a) / det;
    g[3] = a.cross(b) / det;
  }
  g[0] = Vec3::Zero();
  for (int i = 1; i <= Dimension; ++i) g[0] -= g[i];
  return g;
}

template <int Dimension>
double longest_edge(const std::array<Vec3, Dimension + 1>& x) {
  double longest2 = 0.0;
  for (int i = 0; i <= Dimension; ++i) {
    for (int j = i + 1; j <= Dimension; ++j)
      longest2 = std::max(longest2, (x[i] - x[j]).squaredNorm());
  }
  return std::sqrt(longest2);
}

// Edge of the regular simplex with the same area/volume: area = (√3/4) s², volume = s³/(6√2).
template <int Dimension>
double equal_volume_edge(double volume) {
  if constexpr (Dimension == 2) return std::sqrt(4.0 * volume / std::sqrt(3.0));
  return std::cbrt(6.0 * std::sqrt(2.0) * volume);
}

// Sum of the facet measures (perimeter in 2D, surface area in 3D).
template <int Dimension>
double facet_measure_sum(const std::array<Vec3, Dimension + 1>& x) {
  if constexpr (Dimension == 2) {
    return (x[1] - x[0]).norm() + (x[2] - x[1]).norm() + (x[0] - x[2]).norm();
  } else {
    double sum = 0.0;
    for (int k = 0; k < 4; ++k) {
      const Vec3& a = x[(k + 1) % 4];
      const Vec3& b = x[(k + 2) % 4];
      const Vec3& c = x[(k + 3) % 4];
      sum += 0.5 * (b - a).cross(c - a).norm();
    }
    return sum;
  }
}

// Normalized aspect ratio: longest edge over inradius, scaled to 1 for the regular simplex
// (inradius r = d·|Ω| / Σ|facets|; regular triangle: s / r = 2√3, regular tetrahedron: 2√6).
// Grows without bound as the simplex flattens.
template <int Dimension>
double aspect_ratio(const std::array<Vec3, Dimension + 1>& x, double volume) {
  const double inradius = Dimension * volume / facet_measure_sum<Dimension>(x);
  const double regular = Dimension == 2 ? 2.0 * std::sqrt(3.0) : 2.0 * std::sqrt(6.0);
  return longest_edge<Dimension>(x) / (regular * inradius);
}

}  // namespace riley::mesh
