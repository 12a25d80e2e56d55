#include "dem/displacement_tracker.hpp"

#include <omp.h>

#include <algorithm>

namespace riley::dem {

void DisplacementTracker::reset(const particles::ParticleStore& s, std::size_t count) {
#pragma omp single
  {
    const auto n = static_cast<std::ptrdiff_t>(count);
    x_.assign(s.x.begin(), s.x.begin() + n);
    y_.assign(s.y.begin(), s.y.begin() + n);
    z_.assign(s.z.begin(), s.z.begin() + n);
    remembered_ = true;
  }
}

bool DisplacementTracker::moved_farther_than(const particles::ParticleStore& s, std::size_t count,
                                             double distance) {
#pragma omp single
  {
    thread_max_.assign(static_cast<std::size_t>(omp_get_num_threads()), 0.0);
    moved_ = !remembered_ || count != x_.size();
  }
  if (!moved_) {
    double local = 0;
#pragma omp for schedule(static) nowait
    for (std::size_t i = 0; i < count; ++i) {
      const double dx = s.x[i] - x_[i], dy = s.y[i] - y_[i], dz = s.z[i] - z_[i];
      local = std::max(local, dx * dx + dy * dy + dz * dz);
    }
    thread_max_[static_cast<std::size_t>(omp_get_thread_num())] = local;
#pragma omp barrier
#pragma omp single
    {
      const double worst = *std::max_element(thread_max_.begin(), thread_max_.end());
      moved_ = worst > distance * distance;
    }
  }
  return moved_;
}

}  // namespace riley::dem
