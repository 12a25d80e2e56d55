#pragma once
// "Analytic" particles (thesis §A.4.1): a few marked particles interact exactly like the others
// but record the impacts of each step: the normal and tangential relative velocity at the
// contact point when a contact starts, the partner (a particle id, or a wall) and the positions.
// Each analytic particle has room for four impacts per step (a fixed-size record, as in the
// thesis: no allocation in the DEM step); the records of every step are collected into a
// database (the "external process"), written to HDF5 by impact_output.hpp. Impacts beyond four
// in one step are counted as lost.
#include <array>
#include <cstdint>
#include <vector>

#include "core/vec.hpp"

namespace riley::dem {

// Partner of an impact: a particle id (≥ 0) or wall w as −1 − w.
inline std::int64_t wall_partner_id(int wall) {
  return -1 - static_cast<std::int64_t>(wall);
}

struct ImpactRecord {
  double time = 0;                    // t (s)
  std::int64_t particle_id = -1;      // the analytic particle
  std::int64_t partner_id = -1;       // see wall_partner_id
  double normal_velocity = 0;         // U_n = (v_rel · n) at the start of the contact (m/s), > 0
  double tangential_velocity = 0;     // |v_rel − U_n n| (m/s)
  Vec3 position = Vec3::Zero();       // centre of the analytic particle (m)
  Vec3 contact_point = Vec3::Zero();  // (m)
};

class ImpactRecorder {
 public:
  static constexpr int slots_per_particle = 4;

  // flags[i] != 0 marks particle index i as analytic.
  void set_analytic(std::vector<std::uint8_t> flags);
  bool is_analytic(std::size_t index) const {
    return index < slot_of_.size() && slot_of_[index] >= 0;
  }
  std::size_t analytic_count() const { return particles_.size(); }

  // One step: clear the slots, put impacts into them, move the slots into the database.
  void begin_step();
  void put(std::size_t particle_index, const ImpactRecord& record);
  void end_step();

  const std::vector<ImpactRecord>& records() const { return records_; }
  long lost_impacts() const { return lost_; }
  void clear_records() { records_.clear(); }

 private:
  std::vector<std::int32_t> slot_of_;   // particle index -> analytic slot or −1
  std::vector<std::size_t> particles_;  // analytic slot -> particle index
  std::vector<std::array<ImpactRecord, slots_per_particle>> slots_;
  std::vector<std::uint8_t> used_;
  std::vector<ImpactRecord> records_;
  long lost_ = 0;
};

}  // namespace riley::dem
