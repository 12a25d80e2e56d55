#include "reference/pole_subtraction.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace riley::reference {

using LongComplex = std::complex<long double>;

SimplePole locate_simple_pole(const LaplaceTransform& transform, std::complex<double> guess,
                              double radius, int nodes) {
  if (!(radius > 0.0) || nodes < 8) {
    throw std::invalid_argument("locate_simple_pole: radius > 0 and at least 8 nodes");
  }
  const LongComplex center(guess.real(), guess.imag());
  LongComplex moment0 = 0.0L;  // (1/2πi)∮ F ds
  LongComplex moment1 = 0.0L;  // (1/2πi)∮ (s − c) F ds
  for (int j = 0; j < nodes; ++j) {
    const long double theta = 2.0L * std::numbers::pi_v<long double> * (j + 0.5L) / nodes;
    const LongComplex offset = std::polar(static_cast<long double>(radius), theta);
    // ds = i offset dθ, so (1/2πi) F ds = F offset dθ/(2π).
    const LongComplex value = transform(center + offset) * offset;
    moment0 += value;
    moment1 += value * offset;
  }
  moment0 /= static_cast<long double>(nodes);
  moment1 /= static_cast<long double>(nodes);
  if (std::abs(moment0) == 0.0L) {
    throw std::invalid_argument("locate_simple_pole: no pole inside the circle");
  }
  return {center + moment1 / moment0, moment0};
}

LaplaceTransform without_poles(LaplaceTransform transform, std::vector<SimplePole> poles) {
  return [F = std::move(transform), poles = std::move(poles)](LongComplex s) {
    LongComplex value = F(s);
    for (const auto& pole : poles) value -= pole.residue / (s - pole.location);
    return value;
  };
}

std::complex<double> pole_contribution(const std::vector<SimplePole>& poles, double t) {
  LongComplex value = 0.0L;
  for (const auto& pole : poles)
    value += pole.residue * std::exp(pole.location * static_cast<long double>(t));
  return {static_cast<double>(value.real()), static_cast<double>(value.imag())};
}

std::complex<double> talbot_inverse_complex_without_poles(const LaplaceTransform& transform,
                                                          const std::vector<SimplePole>& poles,
                                                          double t, const TalbotOptions& options) {
  return talbot_inverse_complex(without_poles(transform, poles), t, options) +
         pole_contribution(poles, t);
}

}  // namespace riley::reference
