#pragma once
// Starting points of the kernel-fit multi-start (thesis §3.3.2, "Numerical solution of the
// optimization problem"): the seeding heuristic (3.48), insertions of one exponential into the
// optimum for m − 1, and reproducible random starts.
#include <cstdint>
#include <random>
#include <vector>

namespace riley::history {

// Thesis Eq. (3.48): from the optimal t̃^{m−1} (ascending, m − 1 ≥ 1 values) the m seeds
//   t̃_1^m = t̃_1^{m−1},  t̃_i^m = (t̃_{i−1}^{m−1} + t̃_i^{m−1})/2 (i = 2 … m − 1),
//   t̃_m^m = 10 t̃_{m−1}^{m−1}.
// (The printed first case reads "t̃_1^m if i = 1", a self-reference damaged in the extraction;
// t̃_1^{m−1} is what the tables show: F.1 m = 9 and 10 share t̃_1.)
std::vector<double> seeding_heuristic(const std::vector<double>& previous_times);

// t̃^{m−1} (ascending) with one time inserted at `position` (0 … m − 1): below the first
// (t̃_1/4), between two (their geometric mean) or above the last (8 t̃_{m−1}).
std::vector<double> insert_time(const std::vector<double>& previous_times, std::size_t position);

// Uniform and normal deviates from a 64-bit Mersenne twister, by formulas fixed here (the standard
// library's distributions are implementation-defined), so a seed gives the same fit everywhere.
class FitRandom {
 public:
  explicit FitRandom(std::uint64_t seed) : engine_(seed) {}
  double uniform();  // in (0, 1)
  double normal();   // standard normal (Box–Muller)
 private:
  std::mt19937_64 engine_;
};

// Random start number `index` for m exponentials around `incumbent` (ascending, size m):
// even indices perturb ln t̃ of the incumbent by N(0, σ²) with σ cycling through 0.1, 0.3, 0.6,
// 1.0; odd ones draw a geometric sequence t̃_1 ~ logU(0.05, 1), ratios ~ logU(1.5, r̄²/1.5)
// around the incumbent's mean ratio r̄ (≥ 2). For m = 1 (no incumbent): t̃ ~ U(0, 1] (thesis).
std::vector<double> random_start(const std::vector<double>& incumbent, int index,
                                 FitRandom& random);

}  // namespace riley::history
