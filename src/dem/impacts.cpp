#include "dem/impacts.hpp"

namespace riley::dem {

void ImpactRecorder::set_analytic(std::vector<std::uint8_t> flags) {
  slot_of_.assign(flags.size(), -1);
  particles_.clear();
  for (std::size_t i = 0; i < flags.size(); ++i) {
    if (flags[i] == 0) continue;
    slot_of_[i] = static_cast<std::int32_t>(particles_.size());
    particles_.push_back(i);
  }
  slots_.assign(particles_.size(), {});
  used_.assign(particles_.size(), 0);
}

void ImpactRecorder::begin_step() {
  std::fill(used_.begin(), used_.end(), 0);
}

void ImpactRecorder::put(std::size_t particle_index, const ImpactRecord& record) {
  if (!is_analytic(particle_index)) return;
  const auto slot = static_cast<std::size_t>(slot_of_[particle_index]);
  if (used_[slot] >= slots_per_particle) {
    ++lost_;
    return;
  }
  slots_[slot][used_[slot]++] = record;
}

void ImpactRecorder::end_step() {
  for (std::size_t s = 0; s < slots_.size(); ++s) {
    for (int k = 0; k < used_[s]; ++k) records_.push_back(slots_[s][static_cast<std::size_t>(k)]);
  }
}

}  // namespace riley::dem
