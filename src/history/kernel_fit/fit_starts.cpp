#include "history/kernel_fit/fit_starts.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace riley::history {

std::vector<double> seeding_heuristic(const std::vector<double>& previous_times) {
  const std::size_t previous = previous_times.size();
  if (previous == 0)
    throw std::invalid_argument("seeding_heuristic: needs the optimum for m − 1 ≥ 1");
  std::vector<double> seeds;
  seeds.reserve(previous + 1);
  seeds.push_back(previous_times.front());
  for (std::size_t i = 1; i < previous; ++i) {
    seeds.push_back(0.5 * (previous_times[i - 1] + previous_times[i]));
  }
  seeds.push_back(10.0 * previous_times.back());
  return seeds;
}

std::vector<double> insert_time(const std::vector<double>& previous_times, std::size_t position) {
  if (previous_times.empty() || position > previous_times.size()) {
    throw std::invalid_argument("insert_time: position out of range");
  }
  std::vector<double> times = previous_times;
  double inserted;
  if (position == 0)
    inserted = 0.25 * previous_times.front();
  else if (position == previous_times.size())
    inserted = 8.0 * previous_times.back();
  else
    inserted = std::sqrt(previous_times[position - 1] * previous_times[position]);
  times.insert(times.begin() + static_cast<std::ptrdiff_t>(position), inserted);
  return times;
}

double FitRandom::uniform() {
  // 53 random bits, shifted by half a unit so that 0 and 1 are excluded.
  return (static_cast<double>(engine_() >> 11) + 0.5) * 0x1.0p-53;
}

double FitRandom::normal() {
  const double radius = std::sqrt(-2.0 * std::log(uniform()));
  return radius * std::cos(2.0 * std::numbers::pi * uniform());
}

std::vector<double> random_start(const std::vector<double>& incumbent, int index,
                                 FitRandom& random) {
  const std::size_t m = incumbent.size();
  if (m == 0) throw std::invalid_argument("random_start: empty incumbent");
  std::vector<double> times(m);
  if (index % 2 == 0) {
    constexpr std::array<double, 4> kSpread{0.1, 0.3, 0.6, 1.0};
    const double sigma = kSpread[static_cast<std::size_t>(index / 2) % kSpread.size()];
    for (std::size_t i = 0; i < m; ++i) times[i] = incumbent[i] * std::exp(sigma * random.normal());
  } else if (m == 1) {
    times[0] = random.uniform();  // thesis: t̃_1^1 random in (0, 1]
  } else {
    // Mean ratio of successive times of the incumbent (log-average), at least 2.
    const double mean_log_ratio = std::max(
        std::log(2.0), std::log(incumbent.back() / incumbent.front()) / static_cast<double>(m - 1));
    const double low = std::log(1.5);
    const double high = 2.0 * mean_log_ratio - low;
    double log_time = std::log(0.05) + random.uniform() * (std::log(1.0) - std::log(0.05));
    for (std::size_t i = 0; i < m; ++i) {
      times[i] = std::exp(log_time);
      log_time += low + random.uniform() * (high - low);
    }
  }
  std::sort(times.begin(), times.end());
  return times;
}

}  // namespace riley::history
