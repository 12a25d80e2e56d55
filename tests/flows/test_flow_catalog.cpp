// The flows by name, their parameters, scales, periodic boxes, and hand-computed values of the
// velocity (the derivatives are checked against the velocity in test_flow_derivatives.cpp, so a
// correct velocity pins everything down).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "flows/flow_kind.hpp"

namespace riley::flows {
namespace {

constexpr double pi = std::numbers::pi;

TEST(FlowCatalog, NamesRoundTripAndMatchTheFlows) {
  for (std::size_t i = 0; i < flow_kind_names.size(); ++i) {
    const auto kind = FlowKind::at_index(i);
    EXPECT_EQ(flow_kind_from_name(flow_kind_name(kind)), kind);
    const auto parameters = default_parameters(kind);
    EXPECT_EQ(kind_of(parameters), kind);
    EXPECT_EQ(make_flow(parameters)->name(), flow_kind_name(kind));
  }
}

TEST(FlowCatalog, UnknownNameListsTheChoices) {
  try {
    (void)flow_kind_from_name("celular");
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("celular"), std::string::npos);
    EXPECT_NE(message.find("cellular"), std::string::npos);
    EXPECT_NE(message.find("taylor_green"), std::string::npos);
  }
}

TEST(FlowCatalog, InvalidParametersAreInputErrors) {
  EXPECT_THROW(CellularFlow({0.3, -0.1, 2.72, pi}), core::InputError);
  EXPECT_THROW(CellularFlow({0.0, 0.1, 2.72, pi}), core::InputError);
  EXPECT_THROW(TaylorGreenFlow({TaylorGreenForm::decaying_2d, 1.0, 0.0, 0.0}), core::InputError);
  EXPECT_THROW(TaylorGreenFlow({TaylorGreenForm::decaying_2d, 1.0, 1.0, -1e-3}), core::InputError);
  EXPECT_THROW(AbcFlow({0.0, 0.0, 0.0, 1.0, false, 0.0}), core::InputError);
  EXPECT_THROW(SolidBodyRotation({Vec3::Zero(), Vec3::Zero(), 1.0}), core::InputError);
  EXPECT_THROW(OscillatingFlow({Vec3::Zero(), 0.0, 1.0, 1.0, 0.0}), core::InputError);
  EXPECT_THROW(OscillatingFlow({Vec3(1, 0, 0), 0.0, 1.0, 0.0, 0.0}), core::InputError);
  EXPECT_THROW(UniformFlow({Vec3(NAN, 0, 0), 1.0}), core::InputError);
}

TEST(CellularFlow, DefaultsAreThesisTable31) {
  const CellularFlowParameters p;
  EXPECT_EQ(p.velocity, 0.3);
  EXPECT_EQ(p.length, 0.1);
  EXPECT_EQ(p.modulation_amplitude, 2.72);
  EXPECT_EQ(p.modulation_frequency, pi);
}

TEST(CellularFlow, HandValues) {
  const CellularFlow flow(CellularFlowParameters{});  // U = 0.3, L = 0.1, k = 2.72, ω = π
  const double L = 0.1;
  // t = 0: modulation 1. At (πL/2, 0): sin = 1, cos 0 = 1 → u = (U, 0, 0).
  Vec3 u = flow.sample(Vec3(pi * L / 2, 0, 0), 0.0).velocity;
  EXPECT_NEAR(u(0), 0.3, 1e-16);
  EXPECT_NEAR(u(1), 0.0, 1e-16);
  // At (0, πL/2): u = (0, −U cos 0 sin(π/2), 0) = (0, −U, 0): down the left edge of the cell
  // [0, πL]², which turns counter-clockwise (its vorticity is positive, see below).
  u = flow.sample(Vec3(0, pi * L / 2, 0), 0.0).velocity;
  EXPECT_NEAR(u(0), 0.0, 1e-16);
  EXPECT_NEAR(u(1), -0.3, 1e-16);
  // t = L / (2U) = 1/6 s: ω U t / L = π/2, modulation 1 + k = 3.72 → u = (1.116, 0, 0).
  u = flow.sample(Vec3(pi * L / 2, 0, 0), 1.0 / 6.0).velocity;
  EXPECT_NEAR(u(0), 0.3 * 3.72, 1e-15);
  // ∂u/∂t there: U k ω (U/L) cos(π/2) = 0; at t = 0: U k ω U / L = 0.3·2.72·π·3 = 7.6906...
  EXPECT_NEAR(flow.sample(Vec3(pi * L / 2, 0, 0), 0.0).time_derivative(0), 0.3 * 2.72 * pi * 3.0,
              1e-13);
  // At (πL/4, πL/4), t = 0: all sines and cosines √2/2 → u = (U/2, −U/2, 0),
  // (u·∇)u = (U²/L) (1/2, 1/2, 0) = (0.45, 0.45, 0); ∂u/∂t = (U k ω U/L)(1/2, −1/2, 0).
  const FlowSample s = flow.sample(Vec3(pi * L / 4, pi * L / 4, 0), 0.0);
  EXPECT_NEAR(s.velocity(0), 0.15, 1e-15);
  EXPECT_NEAR(s.velocity(1), -0.15, 1e-15);
  const double dudt = 0.3 * 2.72 * pi * 3.0 / 2;
  EXPECT_NEAR(s.material_derivative(0), dudt + 0.45, 1e-13);
  EXPECT_NEAR(s.material_derivative(1), -dudt + 0.45, 1e-13);
  // Δu = −(2/L²) u = −200 u.
  EXPECT_NEAR(s.laplacian(0), -200 * 0.15, 1e-12);
}

TEST(CellularFlow, PeriodicBoxOfFourVortices) {
  const CellularFlow flow(CellularFlowParameters{});
  const Periodicity box = flow.periodicity();
  EXPECT_NEAR(box.period(0), 2 * pi * 0.1, 1e-16);
  EXPECT_NEAR(box.period(1), 2 * pi * 0.1, 1e-16);
  EXPECT_EQ(box.period(2), 0.0);
  // The velocity is periodic with that box, and the four cells of side πL alternate in sense:
  // the vorticity ∂v/∂x − ∂u/∂y = 2(U/L) sin(x/L) sin(y/L) changes sign from cell to cell.
  const Vec3 x(0.037, 0.121, 0.0);
  const Vec3 shift(box.period(0), -box.period(1), 0.0);
  EXPECT_NEAR((flow.sample(x, 0.4).velocity - flow.sample(x + shift, 0.4).velocity).norm(), 0,
              1e-14);
  auto vorticity = [&](double cx, double cy) {
    const Mat3 g = flow.sample(Vec3(cx, cy, 0), 0.0).gradient;
    return g(1, 0) - g(0, 1);
  };
  const double c = pi * 0.1 / 2;  // cell centre offset
  EXPECT_NEAR(vorticity(c, c), 2 * 0.3 / 0.1, 1e-13);
  EXPECT_NEAR(vorticity(3 * c, c), -2 * 0.3 / 0.1, 1e-13);
  EXPECT_NEAR(vorticity(c, 3 * c), -2 * 0.3 / 0.1, 1e-13);
  EXPECT_NEAR(vorticity(3 * c, 3 * c), 2 * 0.3 / 0.1, 1e-13);
  const FlowScales scales = flow.scales();
  EXPECT_EQ(scales.velocity, 0.3);
  EXPECT_EQ(scales.length, 0.1);
  EXPECT_NEAR(scales.time, 0.1 / 0.3, 1e-16);
}

TEST(TaylorGreenFlow, HandValuesAndDecay) {
  const double nu = 0.01, k = 2.0, U = 1.5;
  const TaylorGreenFlow flow({TaylorGreenForm::decaying_2d, U, k, nu});
  // At (π/(2k), 0): u = U e^{−2νk²t} (1, 0, 0).
  const double t = 3.0;
  EXPECT_NEAR(flow.sample(Vec3(pi / (2 * k), 0, 0.7), t).velocity(0),
              U * std::exp(-2 * nu * k * k * t), 1e-15);
  // p/ρ at the origin: (U²/4)·2·e^{−4νk²t}.
  EXPECT_NEAR(flow.kinematic_pressure(Vec3::Zero(), t), U * U / 2 * std::exp(-4 * nu * k * k * t),
              1e-15);
  EXPECT_NEAR(flow.periodicity().period(0), pi, 1e-15);
  EXPECT_EQ(flow.periodicity().period(2), 0.0);
  const TaylorGreenFlow frozen({TaylorGreenForm::frozen_3d, U, k, 0.0});
  // At (π/(2k), 0, 0): u = U (1, 0, 0); at (π/(2k), 0, π/(2k)): cos(π/2) = 0 → u = 0.
  EXPECT_NEAR(frozen.sample(Vec3(pi / (2 * k), 0, 0), 5.0).velocity(0), U, 1e-15);
  EXPECT_NEAR(frozen.sample(Vec3(pi / (2 * k), 0, pi / (2 * k)), 5.0).velocity.norm(), 0, 1e-15);
  EXPECT_NEAR(frozen.periodicity().period(2), pi, 1e-15);
}

TEST(AbcFlow, BeltramiVorticityEqualsKTimesVelocity) {
  const double k = 2.0;
  const AbcFlow flow({0.3, 1.1, -0.6, k, false, 0.0});
  for (const Vec3& x : {Vec3(0.1, 0.2, 0.3), Vec3(-1.3, 2.2, 0.9), Vec3(3.0, -0.4, -2.5)}) {
    const FlowSample s = flow.sample(x, 0.0);
    const Mat3& g = s.gradient;
    const Vec3 curl(g(2, 1) - g(1, 2), g(0, 2) - g(2, 0), g(1, 0) - g(0, 1));
    EXPECT_NEAR((curl - k * s.velocity).norm(), 0.0, 1e-14);
  }
  // Hand value at the origin: u = (C, A, B).
  const Vec3 u0 = flow.sample(Vec3::Zero(), 0.0).velocity;
  EXPECT_NEAR((u0 - Vec3(-0.6, 0.3, 1.1)).norm(), 0.0, 1e-16);
  const FlowScales scales = flow.scales();
  EXPECT_NEAR(scales.velocity, std::sqrt(0.09 + 1.21 + 0.36), 1e-15);
  EXPECT_NEAR(scales.length, 0.5, 1e-16);
}

TEST(SolidBodyRotation, VelocityVorticityAndCentripetalAcceleration) {
  const SolidBodyRotation flow({Vec3(0, 0, 2.0), Vec3(1, 0, 0), 1.0});
  // At c + (0.5, 0, 0): u = Ω × r = (0, 1, 0); Du/Dt = −Ω² r = (−2, 0, 0); ∇×u = 2Ω.
  const FlowSample s = flow.sample(Vec3(1.5, 0, 0.3), 0.0);
  EXPECT_NEAR((s.velocity - Vec3(0, 1, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((s.material_derivative - Vec3(-2, 0, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR(s.gradient(1, 0) - s.gradient(0, 1), 4.0, 1e-15);
  EXPECT_NEAR(flow.scales().time, 0.5, 1e-16);
}

TEST(OscillatingFlow, HandValues) {
  const OscillatingFlow flow({Vec3(0, 3, 4), 0.2, 0.5, 3.0, 0.4});
  const double t = 0.7, phase = 3.0 * t + 0.4;
  const FlowSample s = flow.sample(Vec3(5, -2, 1), t);
  EXPECT_NEAR((s.velocity - Vec3(0, 0.6, 0.8) * (0.2 + 0.5 * std::sin(phase))).norm(), 0, 1e-15);
  EXPECT_NEAR((s.material_derivative - Vec3(0, 0.6, 0.8) * (1.5 * std::cos(phase))).norm(), 0,
              1e-15);
  EXPECT_NEAR(flow.scales().time, 1.0 / 3.0, 1e-16);
}

TEST(Periodicity, WrapMovesPointsIntoTheBox) {
  Periodicity box{Vec3(-1, 0, 0), Vec3(2, 3, 0)};
  const Vec3 w = box.wrap(Vec3(3.5, -0.5, 17.0));
  EXPECT_NEAR(w(0), -0.5, 1e-15);  // 3.5 − 2·2
  EXPECT_NEAR(w(1), 2.5, 1e-15);   // −0.5 + 3
  EXPECT_EQ(w(2), 17.0);           // not periodic along z
  // A point a rounding error below the origin lands inside, not on the far edge.
  const Vec3 edge = box.wrap(Vec3(-1.0 - 1e-17, 0, 0));
  EXPECT_GE(edge(0), -1.0);
  EXPECT_LT(edge(0), 1.0);
}

}  // namespace
}  // namespace riley::flows
