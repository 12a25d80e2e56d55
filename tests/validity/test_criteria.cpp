// Each row of the applicability report (Eq. 2.7–2.9, 2.13, Tables 2.2–2.3) for hand-computed
// cases (validity_test_cases.hpp). The hand values are rounded to 7 digits: tolerance 1e-6
// relative.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "validity/criteria.hpp"
#include "validity/report.hpp"
#include "validity_test_cases.hpp"

namespace riley::validity {
namespace {

constexpr double kHand = 1e-6;  // relative rounding of the 7-digit hand values

void expect_value(const Criterion& c, double expected, Status status) {
  ASSERT_TRUE(c.value.has_value()) << criterion_key(c.id);
  EXPECT_NEAR(*c.value, expected, std::fabs(expected) * kHand) << criterion_key(c.id);
  EXPECT_EQ(c.status, status) << criterion_key(c.id);
}

TEST(Judge, StrictInequalitiesAndUnknown) {
  EXPECT_EQ(judge(0.0099, 0.01), Status::holds);
  EXPECT_EQ(judge(0.01, 0.01), Status::fails);  // "x < 0.01"
  EXPECT_EQ(judge(101.0, 100.0, false), Status::holds);
  EXPECT_EQ(judge(100.0, 100.0, false), Status::fails);
  EXPECT_EQ(judge(std::nullopt, 0.01), Status::unknown);
}

class SandGrainCriteria : public ::testing::Test {
 protected:
  Report r = assess(test::small_sand_grain_in_water());
};

TEST_F(SandGrainCriteria, ConditionsOfTheMaxeyRileyDerivation) {
  expect_value(r.criterion(CriterionId::radius_ratio), 1e-3, Status::holds);
  EXPECT_NEAR(*r.criterion(CriterionId::radius_ratio).error, 1e-9, 1e-21);  // (a/L)³
  expect_value(r.criterion(CriterionId::local_reynolds), 2e-4, Status::holds);
  const Criterion& re_p = r.criterion(CriterionId::particle_reynolds);
  expect_value(re_p, 3.597e-3, Status::holds);
  EXPECT_NEAR(*re_p.error, 3.0 / 8.0 * 3.597e-3, 1e-12);  // Oseen, Eq. (2.11)
  expect_value(r.criterion(CriterionId::unsteady_reynolds), 9.056886e-6, Status::holds);
  EXPECT_EQ(r.mre_validity, Status::holds);
}

TEST_F(SandGrainCriteria, TableTwoTwoRows) {
  const Criterion& shear = r.criterion(CriterionId::shear_reynolds);
  expect_value(shear, 2e-4, Status::holds);
  EXPECT_NEAR(*shear.error, 4.839200e-3, 4.8392e-3 * kHand);
  const Criterion& spin = r.criterion(CriterionId::rotation_reynolds);
  expect_value(spin, 2e-4, Status::holds);
  EXPECT_NEAR(*spin.error, 2e-4 / 6, 1e-15);
  EXPECT_EQ(r.criterion(CriterionId::nonsphericity).status, Status::unknown);   // not given
  EXPECT_EQ(r.criterion(CriterionId::knudsen).status, Status::not_applicable);  // liquid
  // Brownian displacement is 20 % of the tiny inertial drift: fails δ/δ_f < 0.01 ...
  expect_value(r.criterion(CriterionId::brownian_drift), 0.199818, Status::fails);
  // ... but is negligible against settling.
  const Criterion& peclet = r.criterion(CriterionId::brownian_settling);
  expect_value(peclet, 1.675207e5, Status::holds);
  EXPECT_NEAR(*peclet.error, 1 / 1.675207e5, kHand / 1.675207e5);
}

TEST_F(SandGrainCriteria, TableTwoThreeRows) {
  const Criterion& alpha = r.criterion(CriterionId::solid_fraction);
  expect_value(alpha, 4.188790e-9, Status::holds);
  EXPECT_NEAR(alpha.limit, 0.01 / 6.55, 1e-15);  // Batchelor, St < 0.01
  EXPECT_NEAR(*alpha.error, 6.55 * 4.188790e-9, 6.55 * 4.18879e-9 * kHand);
  expect_value(r.criterion(CriterionId::collisions), 1.237158e-12, Status::holds);
}

TEST(Criteria, NonsphericityWhenGiven) {
  Input in = test::small_sand_grain_in_water();
  in.particle.shape_deviation = 0.05;  // E(F_D) ≤ ε_p = 5 % (Eq. 2.29)
  const Report r = assess(in);
  const Criterion& c = r.criterion(CriterionId::nonsphericity);
  expect_value(c, 0.05, Status::fails);
  EXPECT_EQ(*c.error, 0.05);
}

TEST(Criteria, KnudsenInAGas) {
  const Report r = assess(test::copper_particle_in_air());
  const Criterion& kn = r.criterion(CriterionId::knudsen);
  expect_value(kn, 0.065, Status::fails);
  EXPECT_NEAR(*kn.error, 0.0754352, 0.0754352 * kHand);  // β⁻¹/(1+3β⁻¹), β⁻¹ = 1.5 Kn
  EXPECT_EQ(r.mre_validity, Status::fails);
  // A gas without a mean free path: unknown.
  Input in = test::copper_particle_in_air();
  in.fluid.mean_free_path.reset();
  EXPECT_EQ(assess(in).criterion(CriterionId::knudsen).status, Status::unknown);
}

TEST(Criteria, UnknownAndNotApplicableRows) {
  Input in = test::small_sand_grain_in_water();
  in.domain_volume.reset();  // α_p unknown
  const Report r = assess(in);
  EXPECT_EQ(r.criterion(CriterionId::solid_fraction).status, Status::unknown);
  EXPECT_EQ(r.criterion(CriterionId::collisions).status, Status::unknown);
  EXPECT_EQ(r.mre_validity, Status::unknown);  // nothing fails, α_p unknown
  in.particle.count = 1;                       // an isolated particle: no neighbours
  const Report single = assess(in);
  EXPECT_EQ(single.criterion(CriterionId::solid_fraction).status, Status::not_applicable);
  EXPECT_EQ(single.criterion(CriterionId::collisions).status, Status::not_applicable);
  in.gravity = 0;  // no settling: no Péclet row
  EXPECT_EQ(assess(in).criterion(CriterionId::brownian_settling).status, Status::not_applicable);
}

TEST(Criteria, GivenSlipVelocityIsUsedForTheParticleReynoldsNumber) {
  Input in = test::small_sand_grain_in_water();
  in.slip_velocity = 2.0;  // Re_p = 1e-5 × 2/1e-6 = 20
  const Report r = assess(in);
  expect_value(r.criterion(CriterionId::particle_reynolds), 20.0, Status::fails);
  EXPECT_EQ(r.numbers_used.slip.source, "given");
  EXPECT_EQ(r.mre_validity, Status::fails);
}

TEST(Criteria, SteadyQuiescentFluid) {
  // U = 0, T = ∞ (flows::UniformFlow at rest): St = 0, only settling drives the slip.
  Input in = test::small_sand_grain_in_water();
  in.flow = {0.0, 0.01, std::numeric_limits<double>::infinity(), "test", {}, {}, {}, {}};
  const Report r = assess(in);
  EXPECT_EQ(r.numbers_used.stokes, 0.0);
  expect_value(r.criterion(CriterionId::particle_reynolds), 3.597e-3, Status::holds);
  EXPECT_EQ(r.criterion(CriterionId::brownian_drift).status, Status::not_applicable);
  EXPECT_FALSE(r.notes.empty());  // the start-up transient note
}

TEST(Criteria, RejectsInvalidInput) {
  Input in = test::small_sand_grain_in_water();
  in.particle.radius = -1;
  EXPECT_THROW(assess(in), core::InputError);
  in = test::small_sand_grain_in_water();
  in.flow.time = 0;
  EXPECT_THROW(assess(in), core::InputError);
}

}  // namespace
}  // namespace riley::validity
