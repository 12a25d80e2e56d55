#pragma once
// Wall neighbour list: for each particle, the walls it may touch before the list is rebuilt —
// the walls within a_i + skin of its centre at the build (the Verlet list of thesis §A.1 applied
// to walls, as LIGGGHTS' neighbour lists of primitive walls). A step then tests only those
// particle–wall pairs instead of every particle against every wall.
//
// The list stays valid while every particle has moved at most skin/2 and every wall material
// point near the particles at most skin/2 since the build (the caller's rebuild criterion:
// ContactModel rebuilds it together with the particle Verlet list, and both when
// walls_moved()): a pair farther than a + skin apart then cannot touch. A wall's displacement is
// bounded from its rigid motion (rigid_motion.hpp) over the list's life τ = t − t_build:
//   |Δx| ≤ |V| τ + 2 sin(min(|Ω| τ, π)/2) (R_b + |V| τ),
// R_b the distance from the rotation centre at the build to the farthest corner of the particles'
// bounding box widened by a_max + skin; the rotation term is dropped when the wall is invariant
// under its rotation (a plane turning about its normal, a cylinder about its own axis: a
// rotating drum keeps its list).
//
// Like NeighbourList, the member functions may be called by all threads of a parallel region.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/vec.hpp"
#include "dem/rigid_motion.hpp"
#include "dem/walls.hpp"
#include "particles/particle_store.hpp"

namespace riley::dem {

// World placement of a plane's point and normal, or a cylinder's axis point and direction, at
// one step (computed once per step from the wall's Placement).
struct WallFrame {
  Vec3 point = Vec3::Zero();
  Vec3 direction = Vec3::UnitZ();
};
WallFrame wall_frame(const Wall& wall, const Placement& place);

// Whether a sphere (centre x, radius a) is within `skin` of touching the wall. Triangulated
// walls need a candidate grid of reach ≥ a + skin.
bool wall_within_reach(const Wall& wall, const Placement& place, const WallFrame& frame,
                       const Vec3& x, double a, double skin);

class WallNeighbourList {
 public:
  void build(const particles::ParticleStore& s, std::size_t count, const std::vector<Wall>& walls,
             const std::vector<Placement>& places, const std::vector<WallFrame>& frames,
             double skin, double t);
  // Whether nothing was built yet, or some wall may have moved more than skin/2 since the build
  // (the bound above). Serial and cheap (per wall); the same answer on every thread.
  bool walls_moved(const std::vector<Wall>& walls, double t) const;
  // Bound on the displacement of wall `w`'s material points near the particles since the build.
  double wall_displacement_bound(const Wall& wall, std::size_t w, double t) const;

  bool built() const { return builds_ > 0; }
  long build_count() const { return builds_; }
  double skin() const { return skin_; }
  // Rows: the particles with at least one wall in reach, ascending; each row's walls ascending.
  std::size_t row_count() const { return row_particle_.size(); }
  std::size_t row_particle(std::size_t r) const { return row_particle_[r]; }
  const std::int32_t* walls_begin(std::size_t r) const { return walls_.data() + row_offset_[r]; }
  const std::int32_t* walls_end(std::size_t r) const { return walls_.data() + row_offset_[r + 1]; }
  std::size_t pair_count() const { return walls_.size(); }
  // The first row whose particle is ≥ i (row_count() if none).
  std::size_t first_row_from(std::size_t i) const {
    return static_cast<std::size_t>(
        std::lower_bound(row_particle_.begin(), row_particle_.end(), i) - row_particle_.begin());
  }
  // Whether particle i has a wall in reach (i < the count of the last build).
  bool has_walls(std::size_t i) const { return near_count_[i] > 0; }

 private:
  long builds_ = 0;
  double skin_ = 0;
  double build_time_ = 0;
  std::vector<double> reach_radius_;       // R_b of each wall
  std::vector<std::uint32_t> near_count_;  // walls in reach of each particle
  std::vector<std::size_t> row_particle_;
  std::vector<std::size_t> row_offset_;
  std::vector<std::int32_t> walls_;
};

}  // namespace riley::dem
