#pragma once
// The rebuild criterion of a Verlet list (Verlet 1967; Allen & Tildesley 1987 §5.3): the
// positions of particles [0, count) at the last build, and whether some particle has since moved
// farther than a given distance (skin/2 for a particle list: two particles closing in from both
// sides then still cannot have come into contact unseen).
//
// Like NeighbourList, every member function may be called by all threads of a parallel region
// (orphaned `omp for`, serial parts in `omp single`, all ending with a barrier) or outside one.
#include <cstddef>
#include <vector>

#include "particles/particle_store.hpp"

namespace riley::dem {

class DisplacementTracker {
 public:
  // Remembers the positions of particles [0, count).
  void reset(const particles::ParticleStore& s, std::size_t count);
  // Whether nothing was remembered yet, count differs from the remembered one, or some particle
  // moved farther than `distance` since reset(). All threads get the same answer.
  bool moved_farther_than(const particles::ParticleStore& s, std::size_t count, double distance);
  bool empty() const { return !remembered_; }

 private:
  bool remembered_ = false;
  bool moved_ = true;
  std::vector<double> x_, y_, z_;
  std::vector<double> thread_max_;  // per-thread largest displacement²
};

}  // namespace riley::dem
