#include "fem/rheology.hpp"

#include <algorithm>
#include <cmath>

namespace riley::fem {

double Rheology::kinematic_viscosity(double rate) const {
  if (model == RheologyModel::newtonian) return viscosity;
  // Eq. (4.106): the regularized branch below γ̇₀ is the value at γ̇₀.
  const double g = std::max(rate, regularization_rate);
  double mu = consistency * std::pow(g, flow_index - 1.0);
  if (model == RheologyModel::herschel_bulkley) mu += yield_stress / g;
  return mu / density;
}

double shear_rate(const Mat3& gradient) {
  const Mat3 strain = 0.5 * (gradient + gradient.transpose());
  return std::sqrt(2.0 * (strain.array() * strain.array()).sum());
}

}  // namespace riley::fem
