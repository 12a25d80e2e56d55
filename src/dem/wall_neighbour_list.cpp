#include "dem/wall_neighbour_list.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace riley::dem {

WallFrame wall_frame(const Wall& wall, const Placement& place) {
  return {place.to_world(wall.point), place.direction_to_world(wall.direction)};
}

bool wall_within_reach(const Wall& wall, const Placement& place, const WallFrame& frame,
                       const Vec3& x, double a, double skin) {
  const double reach = a + skin;
  switch (wall.kind) {
    case WallKind::plane: {
      // Contacts from either side: |d| < a (contact_model.cpp).
      const double d = (x - frame.point).dot(frame.direction);
      return d < reach && d > -reach;
    }
    case WallKind::cylinder: {
      const Vec3& e = frame.direction;
      const double s = (x - frame.point).dot(e);
      if (s < wall.axial_min - skin || s > wall.axial_max + skin) return false;
      const double r = (x - frame.point - s * e).norm();
      const double overlap = wall.inside ? a + r - wall.radius : wall.radius + a - r;
      return overlap > -skin && overlap < 2 * a + skin;
    }
    case WallKind::triangles: {
      const TriangleSurface& surface = *wall.surface;
      const Vec3 body = place.to_body(x);
      const auto range = surface.triangles_near(body);
      const auto& v = surface.vertices();
      for (const std::int32_t* t = range.begin; t != range.end; ++t) {
        const auto& tri = surface.triangle(static_cast<std::size_t>(*t));
        const ClosestPoint cp = closest_point_on_triangle(body, v[tri[0]], v[tri[1]], v[tri[2]]);
        if ((cp.point - body).squaredNorm() < reach * reach) return true;
      }
      return false;
    }
  }
  return true;
}

namespace {

// Whether the wall's rotation maps the wall onto itself (only its translation then moves it).
bool invariant_under_rotation(const Wall& wall) {
  const Vec3& omega = wall.motion.angular_velocity;
  const double w = omega.norm();
  if (w == 0) return true;
  const bool about_direction = omega.cross(wall.direction).norm() <= 1e-12 * w;
  switch (wall.kind) {
    case WallKind::plane:  // any axis along the normal keeps the plane
      return about_direction;
    case WallKind::cylinder: {  // only its own axis keeps the cylinder
      const Vec3 offset = wall.motion.center - wall.point;
      return about_direction &&
             offset.cross(wall.direction).norm() <= 1e-12 * (offset.norm() + wall.radius);
    }
    case WallKind::triangles:
      return false;
  }
  return false;
}

}  // namespace

double WallNeighbourList::wall_displacement_bound(const Wall& wall, std::size_t w, double t) const {
  const RigidMotion& m = wall.motion;
  if (m.is_static()) return 0;
  const double tau = std::abs(t - build_time_);
  const double translation = m.velocity.norm() * tau;
  if (invariant_under_rotation(wall)) return translation;
  const double angle = std::min(m.angular_velocity.norm() * tau, std::numbers::pi);
  return translation + 2 * std::sin(0.5 * angle) * (reach_radius_[w] + translation);
}

bool WallNeighbourList::walls_moved(const std::vector<Wall>& walls, double t) const {
  if (builds_ == 0 || reach_radius_.size() != walls.size()) return true;
  for (std::size_t w = 0; w < walls.size(); ++w) {
    if (wall_displacement_bound(walls[w], w, t) > 0.5 * skin_) return true;
  }
  return false;
}

void WallNeighbourList::build(const particles::ParticleStore& s, std::size_t count,
                              const std::vector<Wall>& walls, const std::vector<Placement>& places,
                              const std::vector<WallFrame>& frames, double skin, double t) {
  const std::size_t wall_count = walls.size();
  auto in_reach = [&](std::size_t i, std::size_t w) {
    return wall_within_reach(walls[w], places[w], frames[w], Vec3(s.x[i], s.y[i], s.z[i]),
                             s.radius[i], skin);
  };
#pragma omp single
  near_count_.resize(count);
#pragma omp for schedule(static)
  for (std::size_t i = 0; i < count; ++i) {
    std::uint32_t n = 0;
    for (std::size_t w = 0; w < wall_count; ++w) n += in_reach(i, w) ? 1 : 0;
    near_count_[i] = n;
  }
#pragma omp single
  {
    skin_ = skin;
    build_time_ = t;
    row_particle_.clear();
    row_offset_.assign(1, 0);
    for (std::size_t i = 0; i < count; ++i) {
      if (near_count_[i] == 0) continue;
      row_particle_.push_back(i);
      row_offset_.push_back(row_offset_.back() + near_count_[i]);
    }
    walls_.resize(row_offset_.back());
    // R_b: from each wall's rotation centre to the farthest corner of the region the particles
    // can reach during the list's life (their box widened by a_max + skin).
    reach_radius_.assign(wall_count, 0.0);
    if (std::any_of(walls.begin(), walls.end(),
                    [](const Wall& w) { return !w.motion.is_static(); })) {
      Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
      double a_max = 0;
      for (std::size_t i = 0; i < count; ++i) {
        const Vec3 p(s.x[i], s.y[i], s.z[i]);
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
        a_max = std::max(a_max, s.radius[i]);
      }
      lo -= Vec3::Constant(a_max + skin);
      hi += Vec3::Constant(a_max + skin);
      for (std::size_t w = 0; w < wall_count && count > 0; ++w) {
        const Vec3 centre = walls[w].motion.center + walls[w].motion.velocity * t;
        const Vec3 far = (centre - lo).cwiseAbs().cwiseMax((hi - centre).cwiseAbs());
        reach_radius_[w] = far.norm();
      }
    }
    ++builds_;
  }
#pragma omp for schedule(static)
  for (std::size_t r = 0; r < row_particle_.size(); ++r) {
    std::int32_t* out = walls_.data() + row_offset_[r];
    for (std::size_t w = 0; w < wall_count; ++w) {
      if (in_reach(row_particle_[r], w)) *out++ = static_cast<std::int32_t>(w);
    }
  }
}

}  // namespace riley::dem
