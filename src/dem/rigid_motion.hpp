#pragma once
// Prescribed rigid motion of a wall (thesis Algorithm 9, "MOVE RIGID PARTS"; the drill bit of
// §4.7 rotates): constant translation velocity V and constant angular velocity Ω about a centre
// c0 that moves with the wall. A point X of the wall at t = 0 is at
//   x(t) = c(t) + R(Ω t) (X − c0),   c(t) = c0 + V t,
// and moves with the velocity V + Ω × (x − c(t)).
#include <Eigen/Geometry>

#include "core/vec.hpp"

namespace riley::dem {

struct RigidMotion {
  Vec3 velocity = Vec3::Zero();          // V (m/s)
  Vec3 angular_velocity = Vec3::Zero();  // Ω (rad/s)
  Vec3 center = Vec3::Zero();            // c0 (m), the rotation centre at t = 0

  bool is_static() const { return velocity.isZero(0) && angular_velocity.isZero(0); }
};

// The wall's placement at one time: world = c + R (body − c0).
class Placement {
 public:
  Placement() = default;
  Placement(const RigidMotion& motion, double t)
      : motion_(motion), center_(motion.center + motion.velocity * t) {
    const double angle = motion.angular_velocity.norm() * t;
    rotation_ =
        angle > 0
            ? Eigen::AngleAxisd(angle, motion.angular_velocity.normalized()).toRotationMatrix()
            : Mat3::Identity();
  }
  Vec3 to_world(const Vec3& body) const { return center_ + rotation_ * (body - motion_.center); }
  Vec3 to_body(const Vec3& world) const {
    return motion_.center + rotation_.transpose() * (world - center_);
  }
  Vec3 direction_to_world(const Vec3& body) const { return rotation_ * body; }
  Vec3 direction_to_body(const Vec3& world) const { return rotation_.transpose() * world; }
  // Velocity of the wall's material point at world position x.
  Vec3 velocity_at(const Vec3& x) const {
    return motion_.velocity + motion_.angular_velocity.cross(x - center_);
  }
  const Vec3& angular_velocity() const { return motion_.angular_velocity; }

 private:
  RigidMotion motion_;
  Vec3 center_ = Vec3::Zero();
  Mat3 rotation_ = Mat3::Identity();
};

}  // namespace riley::dem
