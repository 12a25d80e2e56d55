#pragma once
// The flows under test, each with the bounds that set the finite-difference tolerances:
// |u| ≤ velocity_bound, spatial variation on the scale 1/wavenumber, temporal on 1/time_rate.
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <ostream>
#include <string>
#include <vector>

#include "flows/flow_kind.hpp"

namespace riley::flows::testing {

struct FlowCase {
  std::string label;
  FlowParameters parameters;
  double velocity_bound;  // max |u_i| over space and the times sampled (m/s)
  double wavenumber;      // spatial rate k: |∂ⁿu| ≤ velocity_bound kⁿ (1/m)
  double time_rate;       // temporal rate: |∂ⁿu/∂tⁿ| ≤ velocity_bound time_rateⁿ (1/s)
  double box;             // points are drawn in [−box, box]³ (m)
  double time_span;       // times are drawn in [0, time_span] (s)
  std::unique_ptr<FlowField> make() const { return make_flow(parameters); }
};

inline std::ostream& operator<<(std::ostream& os, const FlowCase& c) {
  return os << c.label;
}

inline std::vector<FlowCase> flow_cases() {
  constexpr double pi = std::numbers::pi;
  std::vector<FlowCase> cases;
  cases.push_back(
      {"uniform", UniformFlowParameters{Vec3(0.3, -0.2, 0.1), 1.0}, 0.3, 1.0, 1.0, 2.0, 1.0});
  cases.push_back({"solid_body_rotation",
                   SolidBodyRotationParameters{Vec3(0.3, -0.5, 1.2), Vec3(0.1, 0.2, -0.3), 1.0},
                   // |Ω × r| ≤ |Ω| |r|, |r| ≤ √3 (box 1) + |c|
                   1.35 * (std::sqrt(3.0) + 0.38), 1.0, 1.0, 1.0, 1.0});
  // Thesis Table 3.1: U = 0.3, L = 0.1, k = 2.72, ω = π; |u| ≤ U (1 + k); rate ω U / L.
  cases.push_back(
      {"cellular_table_3_1", CellularFlowParameters{}, 0.3 * 3.72, 10.0, pi * 0.3 / 0.1, 1.0, 2.0});
  cases.push_back({"cellular_other", CellularFlowParameters{2.0, 0.5, 0.5, 1.3}, 2.0 * 1.5, 2.0,
                   1.3 * 2.0 / 0.5, 3.0, 5.0});
  // decay rate 2νk² = 0.4; U e^{−2νk²t} ≤ U
  cases.push_back({"taylor_green_decaying_2d",
                   TaylorGreenParameters{TaylorGreenForm::decaying_2d, 1.5, 2.0, 0.05}, 1.5, 2.0,
                   0.4, 3.0, 2.0});
  cases.push_back({"taylor_green_frozen_3d",
                   TaylorGreenParameters{TaylorGreenForm::frozen_3d, 0.7, 3.0, 0.0}, 0.7, 3.0, 1.0,
                   2.0, 1.0});
  cases.push_back(
      {"abc_steady", AbcFlowParameters{1.0, 0.7, 0.4, 1.0, false, 0.0}, 2.1, 1.0, 1.0, 4.0, 1.0});
  // decay rate νk² = 0.08
  cases.push_back({"abc_decaying", AbcFlowParameters{0.3, 1.1, -0.6, 2.0, true, 0.02}, 2.0, 2.0,
                   0.08, 3.0, 3.0});
  cases.push_back({"oscillating", OscillatingFlowParameters{Vec3(1, 2, 2), 0.2, 0.5, 3.0, 0.4}, 0.7,
                   1.0, 3.0, 2.0, 4.0});
  return cases;
}

// Central difference (f(s+h) − f(s−h)) / 2h of a function bounded by `bound` whose n-th
// derivative is bounded by bound·rateⁿ: truncation ≤ h² bound rate³ / 6; rounding of the
// values (each with a relative error of a few ε, taken as 4ε) ≤ 4ε bound / h.
inline double central_difference_error(double h, double bound, double rate) {
  constexpr double eps = std::numeric_limits<double>::epsilon();
  return h * h * bound * rate * rate * rate / 6.0 + 4.0 * eps * bound / h;
}

}  // namespace riley::flows::testing
