// Flows that solve the incompressible Navier–Stokes equations exactly must give a zero momentum
// residual  R = Du/Dt + ∇(p/ρ) − ν Δu,  with Du/Dt and Δu from the flow and ∇(p/ρ) by central
// differences of the flow's kinematic pressure (h = 1e-5 L: truncation h² |p'''|/6 with
// |p'''| ≤ |u|² (2k)³, rounding 4ε|p|/h with |p| ≤ |u|²; a factor 3 of margin on the sum).
// A wrong pressure, decay rate or convective term leaves R = O(|u|² k).
#include <gtest/gtest.h>

#include <random>

#include "flow_test_cases.hpp"

namespace riley::flows {
namespace {

using testing::central_difference_error;

template <class Flow>
void expect_navier_stokes(const Flow& flow, double viscosity, double velocity_bound,
                          double wavenumber, double box, double time_span) {
  const double h = 1e-5 / wavenumber;
  const double p_bound = 1.5 * velocity_bound * velocity_bound;
  const double tolerance = 3.0 * central_difference_error(h, p_bound, 2.0 * wavenumber);
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> position(-box, box), time(0.0, time_span);
  for (int n = 0; n < 200; ++n) {
    const Vec3 x(position(rng), position(rng), position(rng));
    const double t = time(rng);
    Vec3 pressure_gradient;
    for (int j = 0; j < 3; ++j) {
      const Vec3 e = Vec3::Unit(j) * h;
      pressure_gradient(j) =
          (flow.kinematic_pressure(x + e, t) - flow.kinematic_pressure(x - e, t)) / (2 * h);
    }
    const FlowSample s = flow.sample(x, t);
    const Vec3 residual = s.material_derivative + pressure_gradient - viscosity * s.laplacian;
    EXPECT_LT(residual.lpNorm<Eigen::Infinity>(), tolerance)
        << "at x = " << x.transpose() << ", t = " << t;
  }
}

TEST(NavierStokesResidual, DecayingTaylorGreen2d) {
  const double nu = 0.05;
  TaylorGreenFlow flow({TaylorGreenForm::decaying_2d, 1.5, 2.0, nu});
  expect_navier_stokes(flow, nu, 1.5, 2.0, 3.0, 2.0);
}

TEST(NavierStokesResidual, DecayingAbc) {
  const double nu = 0.02;
  AbcFlow flow({0.3, 1.1, -0.6, 2.0, true, nu});
  expect_navier_stokes(flow, nu, 2.0, 2.0, 3.0, 3.0);
}

TEST(NavierStokesResidual, SteadyAbcSolvesEuler) {
  AbcFlow flow({1.0, 0.7, 0.4, 1.0, false, 0.0});
  expect_navier_stokes(flow, 0.0, 2.1, 1.0, 4.0, 1.0);
}

TEST(NavierStokesResidual, SteadyAbcNeedsTheBodyForceNuK2U) {
  // With viscosity the steady ABC flow is not a solution: R = −νΔu = ν k² u exactly.
  const double nu = 0.1, k = 1.0;
  AbcFlow flow({1.0, 0.7, 0.4, k, false, 0.0});
  const Vec3 x(0.3, -1.2, 2.1);
  const FlowSample s = flow.sample(x, 0.0);
  const Vec3 viscous = -nu * s.laplacian;
  EXPECT_NEAR((viscous - nu * k * k * s.velocity).norm(), 0.0, 1e-15);
}

TEST(NavierStokesResidual, SolidBodyRotation) {
  SolidBodyRotation flow({Vec3(0.3, -0.5, 1.2), Vec3(0.1, 0.2, -0.3), 1.0});
  expect_navier_stokes(flow, 1e-3, 2.8, 1.0, 1.0, 1.0);
}

TEST(NavierStokesResidual, OscillatingUniformFlow) {
  OscillatingFlow flow({Vec3(1, 2, 2), 0.2, 0.5, 3.0, 0.4});
  expect_navier_stokes(flow, 1e-3, 2.0, 1.0, 2.0, 4.0);
}

TEST(NavierStokesResidual, FrozenTaylorGreen3dHasNoPressure) {
  TaylorGreenFlow flow({TaylorGreenForm::frozen_3d, 0.7, 3.0, 0.0});
  EXPECT_THROW((void)flow.kinematic_pressure(Vec3::Zero(), 0.0), std::logic_error);
}

}  // namespace
}  // namespace riley::flows
