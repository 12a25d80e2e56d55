#pragma once
// Flux surfaces, the "analytic surfaces" of thesis §A.4.2: triangulated surfaces that do not
// touch the particles but count them as they cross. After every step the segment from each
// particle's previous position to its new one is intersected with the surface's triangles
// (Möller & Trumbore 1997); a crossing along the triangle's normal (right-hand rule of its
// vertices) counts +1, against it −1. A particle crosses a surface at most once per step (a
// segment through a shared edge would otherwise count twice).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/vec.hpp"
#include "dem/triangle_surface.hpp"
#include "particles/particle_store.hpp"

namespace riley::dem {

// A rectangle of two triangles: centre c, edge half-vectors u and v; normal u × v.
std::shared_ptr<TriangleSurface> rectangle_surface(const Vec3& centre, const Vec3& half_u,
                                                   const Vec3& half_v);

struct FluxRecord {
  double time = 0;  // t at the end of the step (s)
  std::int64_t particle_id = -1;
  int direction = 0;             // +1 along the normal, −1 against it
  Vec3 point = Vec3::Zero();     // where the segment crosses (m)
  Vec3 velocity = Vec3::Zero();  // particle velocity at t (m/s)
};

struct FluxSurface {
  std::string name;
  std::shared_ptr<TriangleSurface> surface;
  long crossings_positive = 0;
  long crossings_negative = 0;
  std::vector<FluxRecord> records;
};

class FluxCounter {
 public:
  int add_surface(std::string name, std::shared_ptr<TriangleSurface> surface);
  // After a step: counts the crossings of particles [0, count) since the previous call (the
  // first call only remembers the positions; particles released since then start there).
  void observe(const particles::ParticleStore& s, std::size_t count, double t);

  std::size_t size() const { return surfaces_.size(); }
  const FluxSurface& surface(std::size_t i) const { return surfaces_[i]; }
  std::vector<FluxSurface>& surfaces() { return surfaces_; }
  const std::vector<FluxSurface>& surfaces() const { return surfaces_; }

 private:
  std::vector<FluxSurface> surfaces_;
  std::vector<Vec3> lower_, upper_;  // bounding boxes of the surfaces
  std::vector<double> x_, y_, z_;    // previous positions
  std::size_t known_ = 0;
};

}  // namespace riley::dem
