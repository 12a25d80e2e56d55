#pragma once
// Neighbour search for particle–particle contacts (thesis §A.1, Algorithm 9 "SEARCH
// NEIGHBOURS"): a cell list (uniform bins of side ≥ 2 a_max + skin, counting sort) builds a
// Verlet list of the pairs closer than a_i + a_j + skin; the list is rebuilt only when some
// particle has moved more than skin/2 since the last build (then no pair can have come into
// contact unseen; Verlet 1967, Allen & Tildesley 1987 §5.3).
//
// The list is a half list in compressed rows: pair (i, j) with j > i is stored once, in row i,
// rows sorted by j. Each pair carries the state of its contact: the tangential history ξ and
// whether it touched at the previous step (in arrays beside the partners'). On a rebuild the state
// of pairs present in both lists is carried over (merge of the sorted rows).
//
// Every member function may be called by all threads of a parallel region (it shares its work
// with orphaned `omp for` and serial parts with `omp single`, all ending with a barrier) or
// outside of one.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/vec.hpp"
#include "dem/contact_law.hpp"
#include "dem/displacement_tracker.hpp"
#include "particles/particle_store.hpp"

namespace riley::dem {

class NeighbourList {
 public:
  // Whether particles [0, count) moved more than skin/2 since the last build (or count changed,
  // or nothing was built yet). All threads get the same answer.
  bool needs_rebuild(const particles::ParticleStore& s, std::size_t count);
  void build(const particles::ParticleStore& s, std::size_t count, double skin);

  std::size_t particle_count() const { return count_; }
  std::size_t pair_count() const { return partners_.size(); }
  long build_count() const { return builds_; }
  double skin() const { return skin_; }
  std::size_t row_begin(std::size_t i) const { return offsets_[i]; }
  std::size_t row_end(std::size_t i) const { return offsets_[i + 1]; }
  // Pair k: its partner j, whether it touched at the previous step, its tangential history ξ.
  // Separate arrays: the distance test of a step streams only the partners.
  std::int32_t partner(std::size_t k) const { return partners_[k]; }
  std::uint8_t& touching(std::size_t k) { return touching_[k]; }
  std::uint8_t touching(std::size_t k) const { return touching_[k]; }
  ContactHistory& history(std::size_t k) { return histories_[k]; }
  const ContactHistory& history(std::size_t k) const { return histories_[k]; }

 private:
  std::size_t count_ = 0;
  double skin_ = 0;
  long builds_ = 0;
  DisplacementTracker moves_;  // positions at the last build

  // Cell list.
  Vec3 origin_ = Vec3::Zero();
  double cell_size_ = 0;
  long long cells_[3] = {0, 0, 0};
  std::vector<std::uint32_t> cell_of_;
  std::vector<std::uint32_t> cell_start_;
  std::vector<std::uint32_t> cell_particles_;

  std::vector<std::size_t> offsets_, old_offsets_;
  std::vector<std::int32_t> partners_, old_partners_;
  std::vector<std::uint8_t> touching_, old_touching_;
  std::vector<ContactHistory> histories_, old_histories_;
  std::vector<std::uint32_t> row_count_;
};

}  // namespace riley::dem
