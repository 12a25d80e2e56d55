#include "dem/neighbour_list.hpp"

#include <algorithm>
#include <cmath>

namespace riley::dem {

bool NeighbourList::needs_rebuild(const particles::ParticleStore& s, std::size_t count) {
  if (count != count_ || builds_ == 0) return true;
  return moves_.moved_farther_than(s, count, 0.5 * skin_);
}

void NeighbourList::build(const particles::ParticleStore& s, std::size_t count, double skin) {
#pragma omp single
  {
    // Bins: side ≥ the largest interaction distance 2 a_max + skin; at most ~2 cells per
    // particle (a sparse cloud gets larger bins, never a huge grid).
    skin_ = skin;
    double a_max = 0;
    Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
    for (std::size_t i = 0; i < count; ++i) {
      a_max = std::max(a_max, s.radius[i]);
      const Vec3 p(s.x[i], s.y[i], s.z[i]);
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    if (count == 0) lo = hi = Vec3::Zero();
    cell_size_ = std::max(2 * a_max + skin, 1e-300);
    const Vec3 extent = hi - lo;
    const double max_cells = 2.0 * static_cast<double>(count) + 27.0;
    while (true) {
      double total = 1;
      for (int d = 0; d < 3; ++d) total *= std::floor(extent[d] / cell_size_) + 1;
      if (total <= max_cells) break;
      cell_size_ *= 1.26;
    }
    origin_ = lo;
    for (int d = 0; d < 3; ++d) {
      cells_[d] = static_cast<long long>(std::floor(extent[d] / cell_size_)) + 1;
    }
    const std::size_t cell_total = static_cast<std::size_t>(cells_[0] * cells_[1] * cells_[2]);
    cell_of_.resize(count);
    cell_start_.assign(cell_total + 1, 0);
    for (std::size_t i = 0; i < count; ++i) {
      long long c[3];
      const double p[3] = {s.x[i], s.y[i], s.z[i]};
      for (int d = 0; d < 3; ++d) {
        c[d] = std::clamp(static_cast<long long>((p[d] - origin_[d]) / cell_size_), 0LL,
                          cells_[d] - 1);
      }
      cell_of_[i] = static_cast<std::uint32_t>((c[2] * cells_[1] + c[1]) * cells_[0] + c[0]);
      ++cell_start_[cell_of_[i] + 1];
    }
    for (std::size_t c = 0; c < cell_total; ++c) cell_start_[c + 1] += cell_start_[c];
    cell_particles_.resize(count);
    std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < count; ++i) {
      cell_particles_[fill[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
    }
    row_count_.assign(count, 0);
    // Keep the old list for the carry-over of contact states (a new particle count: none).
    if (count == count_) {
      old_offsets_.swap(offsets_);
      old_partners_.swap(partners_);
      old_touching_.swap(touching_);
      old_histories_.swap(histories_);
    } else {
      old_offsets_.assign(count + 1, 0);
      old_partners_.clear();
    }
    count_ = count;
  }

  // Visits the candidates j > i of particle i in the 27 bins around its own.
  auto for_each_candidate = [&](std::size_t i, auto&& visit) {
    const std::uint32_t cell = cell_of_[i];
    const long long cx = cell % cells_[0];
    const long long cy = (cell / cells_[0]) % cells_[1];
    const long long cz = cell / (cells_[0] * cells_[1]);
    const double xi = s.x[i], yi = s.y[i], zi = s.z[i], ai = s.radius[i];
    for (long long z = std::max(0LL, cz - 1); z <= std::min(cells_[2] - 1, cz + 1); ++z) {
      for (long long y = std::max(0LL, cy - 1); y <= std::min(cells_[1] - 1, cy + 1); ++y) {
        for (long long x = std::max(0LL, cx - 1); x <= std::min(cells_[0] - 1, cx + 1); ++x) {
          const auto c = static_cast<std::size_t>((z * cells_[1] + y) * cells_[0] + x);
          for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
            const std::uint32_t j = cell_particles_[k];
            if (j <= i) continue;
            const double dx = s.x[j] - xi, dy = s.y[j] - yi, dz = s.z[j] - zi;
            const double reach = ai + s.radius[j] + skin;
            if (dx * dx + dy * dy + dz * dz < reach * reach) visit(j);
          }
        }
      }
    }
  };

#pragma omp for schedule(static)
  for (std::size_t i = 0; i < count; ++i) {
    std::uint32_t n = 0;
    for_each_candidate(i, [&](std::uint32_t) { ++n; });
    row_count_[i] = n;
  }
#pragma omp single
  {
    offsets_.assign(count + 1, 0);
    for (std::size_t i = 0; i < count; ++i) offsets_[i + 1] = offsets_[i] + row_count_[i];
    partners_.assign(offsets_[count], -1);
    touching_.assign(offsets_[count], 0);
    histories_.assign(offsets_[count], ContactHistory{});
    ++builds_;
  }
  moves_.reset(s, count);
#pragma omp for schedule(static)
  for (std::size_t i = 0; i < count; ++i) {
    std::size_t k = offsets_[i];
    for_each_candidate(i, [&](std::uint32_t j) { partners_[k++] = static_cast<std::int32_t>(j); });
    const std::size_t row = offsets_[i], row_end = offsets_[i + 1];
    std::sort(partners_.begin() + static_cast<std::ptrdiff_t>(row),
              partners_.begin() + static_cast<std::ptrdiff_t>(row_end));
    if (old_partners_.empty()) continue;
    // Carry the contact states over (both rows sorted by partner).
    std::size_t old = old_offsets_[i];
    const std::size_t old_end = old_offsets_[i + 1];
    for (std::size_t p = row; p != row_end && old != old_end;) {
      if (old_partners_[old] < partners_[p]) {
        ++old;
      } else if (partners_[p] < old_partners_[old]) {
        ++p;
      } else {
        histories_[p] = old_histories_[old];
        touching_[p] = old_touching_[old];
        ++p;
        ++old;
      }
    }
  }
}

}  // namespace riley::dem
