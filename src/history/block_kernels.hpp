#pragma once
// The per-particle work of one history step on the AoSoA blocks (particle_blocks.hpp), shared
// by all particles through a StepPlan computed once per step in HistoryIntegral::advance().
// Internal to the history module.
#include <algorithm>
#include <array>
#include <cstddef>

#include "history/particle_blocks.hpp"
#include "history/window_weights.hpp"

namespace riley::history::detail {

// What every particle needs at this step (thesis Eq. 3.19, 3.26, 3.34–3.35): the same for all
// particles, computed once in advance().
struct StepPlan {
  int active_rows = 0;                 // ring slots that may carry a weight
  const double* row_weight = nullptr;  // w_j = √h μ_j at the slot of τ_{n−j}; 0 at τ_n
  int tail_terms = 0;                  // m (window_tail only)
  int tail_row = 0;                    // first row of a_i F_i in a block
  const double* decay = nullptr;       // e^{β_i Δt}
  bool interval_left = false;          // the oldest window interval moves to the tail now
  int departed_points = 0;             // p + 1 points of its interpolant
  std::array<int, kMaxQuadratureOrder + 1> departed_row{};
  const double* departed_weight = nullptr;  // [i][q]: a_i √(e/t_i) e^{β_i D} h c_q(β_i h)
};

// The known part of I at t_{k+1} for the particles of one block,
//   Σ_{j≥1} w_j f(τ_{n−j}) + Σ_i a_i F_i(t_{k+1}),
// updating a_i F_i ← e^{β_i Δt} a_i F_i (+ a_i F_d,i when an interval leaves the window, thesis
// Eq. 3.19, 3.34–3.35). A row is 24 contiguous doubles (x, y, z × 8 lanes), so every loop below
// runs over 24 doubles = three 512-bit vectors.
//
// Whole block; kPoints = number of points of the departing interval's interpolant (0: none left).
template <int kPoints>
inline void whole_block_known_part(const StepPlan& plan, double* __restrict block,
                                   double* __restrict kx, double* __restrict ky,
                                   double* __restrict kz) {
  alignas(64) double sum[kRowDoubles] = {};
  for (int row = 0; row < plan.active_rows; ++row) {
    const double weight = plan.row_weight[row];
    const double* __restrict values = block + row * kRowDoubles;
    for (int j = 0; j < kRowDoubles; ++j) {
      sum[j] += weight * values[j];
    }
  }
  double* __restrict tail = block + plan.tail_row * kRowDoubles;
  if constexpr (kPoints > 0) {
    // Copy the departing interval's points first: the tail rows written below do not alias them.
    alignas(64) double departed[kPoints][kRowDoubles];
    for (int q = 0; q < kPoints; ++q) {
      const double* __restrict values = block + plan.departed_row[q] * kRowDoubles;
      for (int j = 0; j < kRowDoubles; ++j) {
        departed[q][j] = values[j];
      }
    }
    for (int i = 0; i < plan.tail_terms; ++i) {
      const double decay = plan.decay[i];
      const double* weights = plan.departed_weight + i * kPoints;
      double* __restrict term = tail + i * kRowDoubles;
      for (int j = 0; j < kRowDoubles; ++j) {
        double updated = decay * term[j];
        for (int q = 0; q < kPoints; ++q) {
          updated += weights[q] * departed[q][j];
        }
        term[j] = updated;
        sum[j] += updated;
      }
    }
  } else {
    for (int i = 0; i < plan.tail_terms; ++i) {
      const double decay = plan.decay[i];
      double* __restrict term = tail + i * kRowDoubles;
      for (int j = 0; j < kRowDoubles; ++j) {
        const double updated = decay * term[j];
        term[j] = updated;
        sum[j] += updated;
      }
    }
  }
  for (int l = 0; l < kLanes; ++l) {
    kx[l] = sum[l];
    ky[l] = sum[kLanes + l];
    kz[l] = sum[2 * kLanes + l];
  }
}

// Lanes [lo, hi) of a block shared with another range (at most two such pieces per call): only
// these lanes are read or written, so disjoint particle ranges may be processed concurrently.
inline void partial_block_known_part(const StepPlan& plan, double* block, int lo, int hi,
                                     double* kx, double* ky, double* kz) {
  double* out[kComponents] = {kx, ky, kz};
  double* tail = block + plan.tail_row * kRowDoubles;
  for (int l = lo; l < hi; ++l) {
    for (int c = 0; c < kComponents; ++c) {
      const int j = c * kLanes + l;
      double sum = 0.0;
      for (int row = 0; row < plan.active_rows; ++row) {
        sum += plan.row_weight[row] * block[row * kRowDoubles + j];
      }
      for (int i = 0; i < plan.tail_terms; ++i) {
        double updated = plan.decay[i] * tail[i * kRowDoubles + j];
        if (plan.interval_left) {
          for (int q = 0; q < plan.departed_points; ++q) {
            updated += plan.departed_weight[i * plan.departed_points + q] *
                       block[plan.departed_row[q] * kRowDoubles + j];
          }
        }
        tail[i * kRowDoubles + j] = updated;
        sum += updated;
      }
      out[c][l - lo] = sum;
    }
  }
}

// Calls `body(block, lane_begin, lane_end, offset)` for the pieces of [first, first + count)
// that fall in each block; `offset` is the position of lane_begin in the caller's arrays.
template <class Body>
void for_each_block_piece(std::size_t first, std::size_t count, Body&& body) {
  std::size_t particle = first;
  const std::size_t end = first + count;
  while (particle < end) {
    const std::size_t block = particle / kLanes;
    const int lane_begin = static_cast<int>(particle % kLanes);
    const int lane_end =
        static_cast<int>(std::min<std::size_t>(kLanes, lane_begin + (end - particle)));
    body(block, lane_begin, lane_end, particle - first);
    particle += static_cast<std::size_t>(lane_end - lane_begin);
  }
}

}  // namespace riley::history::detail
