// Every derivative a flow returns is checked against central finite differences of the
// velocity it returns (and of its own gradient and Laplacian), at random points and times:
//   G(i, j)     vs (u_i(x + h e_j) − u_i(x − h e_j)) / 2h
//   ∂u/∂t       vs (u(t + h) − u(t − h)) / 2h
//   Du/Dt       vs d/ds u(x + s u, t + s) at s = 0 (directional difference along (u, 1))
//   Δu          vs Σ_j ∂G(i, j)/∂x_j (differences of the returned gradient)
//   D(Δu)/Dt    vs d/ds Δu(x + s u, t + s)
// The tolerance of each comparison is the bound of central_difference_error() (truncation
// h² f'''/6 plus rounding 4ε|f|/h) times a safety factor 2, with h = 1e-5 / rate; the errors
// this catches (a wrong sign, factor or term) are O(1) relative to the derivative.
// Also: divergence-free to rounding, Du/Dt = ∂u/∂t + G u, and sample_block() == sample().
#include <gtest/gtest.h>

#include <random>

#include "flow_test_cases.hpp"

namespace riley::flows {
namespace {

using testing::central_difference_error;
using testing::FlowCase;

constexpr double safety = 2.0;
constexpr int samples = 200;

class FlowDerivatives : public ::testing::TestWithParam<FlowCase> {
 protected:
  void SetUp() override { flow_ = GetParam().make(); }
  template <class Check>
  void at_random_points(Check check) {
    const FlowCase& c = GetParam();
    std::mt19937_64 rng(20240611);
    std::uniform_real_distribution<double> position(-c.box, c.box), time(0.0, c.time_span);
    for (int n = 0; n < samples; ++n) {
      const Vec3 x(position(rng), position(rng), position(rng));
      check(x, time(rng));
    }
  }
  std::unique_ptr<FlowField> flow_;
};

TEST_P(FlowDerivatives, GradientMatchesCentralDifferences) {
  const FlowCase& c = GetParam();
  const double h = 1e-5 / c.wavenumber;
  const double tolerance = safety * central_difference_error(h, c.velocity_bound, c.wavenumber);
  at_random_points([&](const Vec3& x, double t) {
    const Mat3 g = flow_->sample(x, t).gradient;
    for (int j = 0; j < 3; ++j) {
      const Vec3 e = Vec3::Unit(j) * h;
      const Vec3 column =
          (flow_->sample(x + e, t).velocity - flow_->sample(x - e, t).velocity) / (2 * h);
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(g(i, j), column(i), tolerance)
            << "G(" << i << "," << j << ") at " << x.transpose();
      }
    }
  });
}

TEST_P(FlowDerivatives, TimeDerivativeMatchesCentralDifferences) {
  const FlowCase& c = GetParam();
  const double h = 1e-5 / c.time_rate;
  const double tolerance = safety * central_difference_error(h, c.velocity_bound, c.time_rate);
  at_random_points([&](const Vec3& x, double t) {
    const Vec3 fd = (flow_->sample(x, t + h).velocity - flow_->sample(x, t - h).velocity) / (2 * h);
    const Vec3 dudt = flow_->sample(x, t).time_derivative;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(dudt(i), fd(i), tolerance) << "component " << i;
  });
}

// The material derivative of `field` by differences along the fluid path: (d/ds) field(x + s u,
// t + s) at s = 0 is (∂/∂t + u·∇) field. Checked for field = u (Du/Dt) and field = Δu.
// s ↦ field(x + s u0, t + s) varies at the rate k Σ|u0_i| + time rate ≤ 3 k |u|max + time rate.
void expect_material_derivative_along_path(const FlowField& flow, const FlowCase& c,
                                           Vec3 FlowSample::*field,
                                           Vec3 FlowSample::*material_derivative,
                                           double field_bound) {
  const double rate = 3.0 * c.wavenumber * c.velocity_bound + c.time_rate;
  const double h = 1e-5 / rate;
  const double tolerance = safety * central_difference_error(h, field_bound, rate);
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> position(-c.box, c.box), time(0.0, c.time_span);
  for (int n = 0; n < samples; ++n) {
    const Vec3 x(position(rng), position(rng), position(rng));
    const double t = time(rng);
    const FlowSample s = flow.sample(x, t);
    const Vec3 step = s.velocity * h;
    const Vec3 fd =
        (flow.sample(x + step, t + h).*field - flow.sample(x - step, t - h).*field) / (2 * h);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR((s.*material_derivative)(i), fd(i), tolerance);
  }
}

TEST_P(FlowDerivatives, MaterialDerivativeMatchesDifferencesAlongThePath) {
  const FlowCase& c = GetParam();
  expect_material_derivative_along_path(*flow_, c, &FlowSample::velocity,
                                        &FlowSample::material_derivative, c.velocity_bound);
}

TEST_P(FlowDerivatives, MaterialDerivativeIsLocalPlusConvective) {
  const FlowCase& c = GetParam();
  // Du/Dt and ∂u/∂t + G u are two roundings of the same sum: terms up to |u|²k + |u| rate.
  constexpr double eps = std::numeric_limits<double>::epsilon();
  const double scale = c.velocity_bound * (3.0 * c.velocity_bound * c.wavenumber + c.time_rate);
  at_random_points([&](const Vec3& x, double t) {
    const FlowSample s = flow_->sample(x, t);
    const Vec3 expected = s.time_derivative + s.gradient * s.velocity;
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(s.material_derivative(i), expected(i), 16 * eps * scale);
  });
}

TEST_P(FlowDerivatives, LaplacianMatchesDivergenceOfTheGradient) {
  const FlowCase& c = GetParam();
  const double h = 1e-5 / c.wavenumber;
  // Three differences of G (bounded by |u| k), each with the central-difference error.
  const double tolerance =
      safety * 3.0 * central_difference_error(h, c.velocity_bound * c.wavenumber, c.wavenumber);
  at_random_points([&](const Vec3& x, double t) {
    Vec3 divergence_of_gradient = Vec3::Zero();
    for (int j = 0; j < 3; ++j) {
      const Vec3 e = Vec3::Unit(j) * h;
      divergence_of_gradient +=
          (flow_->sample(x + e, t).gradient.col(j) - flow_->sample(x - e, t).gradient.col(j)) /
          (2 * h);
    }
    const Vec3 lap = flow_->sample(x, t).laplacian;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(lap(i), divergence_of_gradient(i), tolerance);
  });
}

TEST_P(FlowDerivatives, LaplacianMaterialDerivativeMatchesDifferencesAlongThePath) {
  const FlowCase& c = GetParam();
  const double bound = c.velocity_bound * 3.0 * c.wavenumber * c.wavenumber;  // |Δu| ≤ 3 k² |u|
  expect_material_derivative_along_path(*flow_, c, &FlowSample::laplacian,
                                        &FlowSample::laplacian_material_derivative, bound);
}

TEST_P(FlowDerivatives, DivergenceFreeToRounding) {
  constexpr double eps = std::numeric_limits<double>::epsilon();
  at_random_points([&](const Vec3& x, double t) {
    const Mat3 g = flow_->sample(x, t).gradient;
    const double scale = g.diagonal().cwiseAbs().sum();
    EXPECT_LE(std::abs(g.trace()), 4 * eps * scale) << "at " << x.transpose();
  });
}

TEST_P(FlowDerivatives, BlockEvaluationEqualsPointEvaluation) {
  const FlowCase& c = GetParam();
  constexpr double eps = std::numeric_limits<double>::epsilon();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> position(-c.box, c.box);
  // A full block and a partial one (the SIMD loop's remainder path).
  for (const std::size_t count : {FlowBlock::capacity, std::size_t{37}}) {
    std::vector<double> x(count), y(count), z(count);
    for (std::size_t i = 0; i < count; ++i) {
      x[i] = position(rng);
      y[i] = position(rng);
      z[i] = position(rng);
    }
    const double t = 0.3 * c.time_span;
    auto block = std::make_unique<FlowBlock>();
    flow_->sample_block(count, x.data(), y.data(), z.data(), t, FlowNeeds{true, true}, *block);
    // Vector and scalar code may contract a·b + c differently (FMA): a few ε of each term.
    const double u_tol = 8 * eps * c.velocity_bound;
    const double g_tol = u_tol * c.wavenumber;
    const double a_tol = u_tol * (3 * c.velocity_bound * c.wavenumber + c.time_rate);
    const double l_tol = g_tol * 3 * c.wavenumber;
    for (std::size_t i = 0; i < count; ++i) {
      const FlowSample s = flow_->sample(Vec3(x[i], y[i], z[i]), t);
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(block->u[k][i], s.velocity(k), u_tol);
        EXPECT_NEAR(block->dudt[k][i], s.time_derivative(k), a_tol);
        EXPECT_NEAR(block->du_dt[k][i], s.material_derivative(k), a_tol);
        EXPECT_NEAR(block->lap[k][i], s.laplacian(k), l_tol);
        EXPECT_NEAR(block->dlap_dt[k][i], s.laplacian_material_derivative(k),
                    l_tol * (3 * c.velocity_bound * c.wavenumber + c.time_rate));
        for (int j = 0; j < 3; ++j) EXPECT_NEAR(block->grad[3 * k + j][i], s.gradient(k, j), g_tol);
      }
    }
  }
}

TEST_P(FlowDerivatives, BlockLargerThanCapacityIsRejected) {
  std::vector<double> x(FlowBlock::capacity + 1, 0.0);
  auto block = std::make_unique<FlowBlock>();
  EXPECT_THROW(
      flow_->sample_block(x.size(), x.data(), x.data(), x.data(), 0.0, FlowNeeds{}, *block),
      std::length_error);
}

INSTANTIATE_TEST_SUITE_P(AllFlows, FlowDerivatives, ::testing::ValuesIn(testing::flow_cases()),
                         [](const auto& test_info) { return test_info.param.label; });

}  // namespace
}  // namespace riley::flows
