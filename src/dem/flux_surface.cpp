#include "dem/flux_surface.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace riley::dem {

std::shared_ptr<TriangleSurface> rectangle_surface(const Vec3& c, const Vec3& u, const Vec3& v) {
  std::vector<Vec3> vertices{c - u - v, c + u - v, c + u + v, c - u + v};
  return std::make_shared<TriangleSurface>(
      std::move(vertices), std::vector<std::array<int, 3>>{{0, 1, 2}, {0, 2, 3}}, "rectangle");
}

namespace {

// Segment p0 → p1 against triangle (a, b, c): the parameter s ∈ [0, 1) of the crossing, or none.
// Half-open in s so that a particle resting exactly on the surface is not counted twice.
std::optional<double> segment_crosses(const Vec3& p0, const Vec3& p1, const Vec3& a, const Vec3& b,
                                      const Vec3& c) {
  const Vec3 d = p1 - p0, e1 = b - a, e2 = c - a;
  const Vec3 q = d.cross(e2);
  const double det = e1.dot(q);
  if (std::abs(det) < 1e-300) return std::nullopt;  // parallel
  const double inv = 1.0 / det;
  const Vec3 r = p0 - a;
  const double u = r.dot(q) * inv;
  if (u < 0 || u > 1) return std::nullopt;
  const Vec3 w = r.cross(e1);
  const double v = d.dot(w) * inv;
  if (v < 0 || u + v > 1) return std::nullopt;
  const double s = e2.dot(w) * inv;
  if (s < 0 || s >= 1) return std::nullopt;
  return s;
}

}  // namespace

int FluxCounter::add_surface(std::string name, std::shared_ptr<TriangleSurface> surface) {
  Vec3 lo = surface->vertices().front(), hi = lo;
  for (const Vec3& v : surface->vertices()) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  lower_.push_back(lo);
  upper_.push_back(hi);
  surfaces_.push_back({std::move(name), std::move(surface), 0, 0, {}});
  return static_cast<int>(surfaces_.size() - 1);
}

void FluxCounter::observe(const particles::ParticleStore& s, std::size_t count, double t) {
  // Particles seen for the first time start at their current position.
  x_.resize(count);
  y_.resize(count);
  z_.resize(count);
  for (std::size_t i = known_; i < count; ++i) {
    x_[i] = s.x[i];
    y_[i] = s.y[i];
    z_[i] = s.z[i];
  }
  double largest_move = 0;
  for (std::size_t i = 0; i < known_ && i < count; ++i) {
    largest_move = std::max(largest_move, std::abs(s.x[i] - x_[i]) + std::abs(s.y[i] - y_[i]) +
                                              std::abs(s.z[i] - z_[i]));
  }
  for (std::size_t k = 0; k < surfaces_.size(); ++k) {
    FluxSurface& f = surfaces_[k];
    TriangleSurface& surface = *f.surface;
    if (!surface.has_grid() || surface.grid_reach() < largest_move) {
      surface.build_grid(std::max(2 * largest_move, 0.05 * surface.longest_edge()));
    }
    const Vec3 lo = lower_[k] - Vec3::Constant(largest_move);
    const Vec3 hi = upper_[k] + Vec3::Constant(largest_move);
    for (std::size_t i = 0; i < known_ && i < count; ++i) {
      const Vec3 p1(s.x[i], s.y[i], s.z[i]);
      if ((p1.array() < lo.array()).any() || (p1.array() > hi.array()).any()) continue;
      const Vec3 p0(x_[i], y_[i], z_[i]);
      // Every triangle within `largest_move` of p1 is in its cell (the segment is that short).
      const auto range = surface.triangles_near(p1);
      for (const std::int32_t* tri = range.begin; tri != range.end; ++tri) {
        const auto& n = surface.triangle(static_cast<std::size_t>(*tri));
        const auto& v = surface.vertices();
        const auto hit = segment_crosses(p0, p1, v[n[0]], v[n[1]], v[n[2]]);
        if (!hit) continue;
        const Vec3 normal = (v[n[1]] - v[n[0]]).cross(v[n[2]] - v[n[0]]);
        const int direction = (p1 - p0).dot(normal) > 0 ? 1 : -1;
        (direction > 0 ? f.crossings_positive : f.crossings_negative) += 1;
        f.records.push_back(
            {t, s.id[i], direction, p0 + *hit * (p1 - p0), Vec3(s.vx[i], s.vy[i], s.vz[i])});
        break;  // once per surface and step
      }
    }
  }
  for (std::size_t i = 0; i < count; ++i) {
    x_[i] = s.x[i];
    y_[i] = s.y[i];
    z_[i] = s.z[i];
  }
  known_ = count;
}

}  // namespace riley::dem
