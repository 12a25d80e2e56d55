#include "dem/walls.hpp"

#include <stdexcept>

namespace riley::dem {

Wall Wall::plane(const Vec3& point, const Vec3& normal, int material) {
  if (!(normal.norm() > 0)) throw std::invalid_argument("Wall::plane: zero normal");
  Wall w;
  w.kind = WallKind::plane;
  w.point = point;
  w.direction = normal.normalized();
  w.material = material;
  return w;
}

Wall Wall::cylinder(const Vec3& point, const Vec3& axis, double radius, bool inside, int material) {
  if (!(axis.norm() > 0) || !(radius > 0)) {
    throw std::invalid_argument("Wall::cylinder: the axis must be non-zero, the radius positive");
  }
  Wall w;
  w.kind = WallKind::cylinder;
  w.point = point;
  w.direction = axis.normalized();
  w.radius = radius;
  w.inside = inside;
  w.material = material;
  return w;
}

Wall Wall::triangles(std::shared_ptr<TriangleSurface> surface, int material) {
  if (!surface) throw std::invalid_argument("Wall::triangles: no surface");
  Wall w;
  w.kind = WallKind::triangles;
  w.surface = std::move(surface);
  w.material = material;
  return w;
}

}  // namespace riley::dem
