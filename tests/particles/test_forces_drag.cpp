// Drag correlations against hand-computed C_D (the arithmetic is in the comments; values carried
// to 12 digits with 30-digit arithmetic, mpmath), their Stokes limits, their switch points, the
// name table and the drag force. Tolerance 1e-11 relative: the code evaluates the same closed
// form in double precision (pow/exp within an ulp or two); a wrong constant or exponent shows up
// at the 1e-4 level or worse.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "particles/forces/drag_force.hpp"
#include "particles/forces/drag_laws.hpp"

namespace riley::particles {
namespace {

constexpr double rel = 1e-11;

double cd(DragLaw law, double re_d, ParticleShape shape = {}) {
  return drag_coefficient(DragModel{law, shape}, re_d);
}

TEST(DragLaws, NameTableRoundTrips) {
  for (std::size_t i = 0; i < DragLaws::size; ++i) {
    const auto law = DragLaw::at_index(i);
    EXPECT_EQ(drag_law_named(law.name()), law);
  }
  EXPECT_EQ(drag_law_named("schiller_naumann"), DragLaw::of<SchillerNaumannDrag>());
  EXPECT_THROW((void)drag_law_named("schiller-naumann"), core::InputError);
}

TEST(DragLaws, StokesIs24OverRe) {
  EXPECT_NEAR(cd(DragLaw::of<StokesDrag>(), 0.5), 48.0, 48.0 * rel);
  EXPECT_EQ(drag_correction(DragModel{}, 123.0), 1.0);
}

TEST(DragLaws, SchillerNaumannHandValues) {
  // Re_d = 1:   f = 1 + 0.15 = 1.15,                       C_D = 24·1.15 = 27.6
  EXPECT_NEAR(cd(DragLaw::of<SchillerNaumannDrag>(), 1.0), 27.6, 27.6 * rel);
  // Re_d = 10:  10^0.687 = e^{0.687·2.302585} = 4.864072; f = 1.729610809; C_D = 2.4 f
  EXPECT_NEAR(cd(DragLaw::of<SchillerNaumannDrag>(), 10.0), 4.15106594049, 4.2 * rel);
  // Re_d = 100: 100^0.687 = 10^1.374 = 23.65920; f = 4.548879546; C_D = 0.24 f
  EXPECT_NEAR(cd(DragLaw::of<SchillerNaumannDrag>(), 100.0), 1.09173109109, 1.1 * rel);
  // Re_d = 500: 500^0.687 = e^{0.687·6.214608} = 71.48129; f = 11.72219378; C_D = 0.048 f
  EXPECT_NEAR(cd(DragLaw::of<SchillerNaumannDrag>(), 500.0), 0.562665301629, 0.6 * rel);
  // Newton regime: C_D = 0.44
  EXPECT_NEAR(cd(DragLaw::of<SchillerNaumannDrag>(), 2000.0), 0.44, 0.44 * rel);
}

TEST(DragLaws, SchillerNaumannSwitchAtRe1000) {
  // The standard law is discontinuous at Re_d = 1000 (a property of the correlation, not of
  // the code): f(1000⁻) = 1 + 0.15·1000^0.687 = 1 + 0.15·115.08004 = 18.26200583,
  // f(1000⁺) = 0.44·1000/24 = 18.33333333: a jump of +0.3906 %.
  const double below = drag_correction(DragModel{DragLaw::of<SchillerNaumannDrag>(), {}}, 1000.0);
  const double above = drag_correction(DragModel{DragLaw::of<SchillerNaumannDrag>(), {}},
                                       std::nextafter(1000.0, 2000.0));
  EXPECT_NEAR(below, 18.2620058342, 18.3 * rel);
  EXPECT_NEAR(above / below - 1.0, 0.00390578668, 1e-9);
  // Elsewhere it is continuous: a relative step of 1e-9 in Re_d changes f by at most
  // (d ln f / d ln Re_d)·1e-9 ≤ 2e-9 (the slope is 0.687 or less below, 1 above the switch); a
  // jump would be ≫ 1e-9.
  for (const double re : {0.01, 1.0, 40.0, 999.0, 1001.0, 1e4}) {
    const double f0 = drag_correction(DragLaw::of<SchillerNaumannDrag>(), re);
    const double f1 = drag_correction(DragLaw::of<SchillerNaumannDrag>(), re * (1 + 1e-9));
    EXPECT_LT(std::abs(f1 / f0 - 1.0), 2e-9) << "Re_d = " << re;
  }
}

TEST(DragLaws, HaiderLevenspielHandValues) {
  // C_D = (24/Re)(1 + 0.1806 Re^0.6459) + 0.4251/(1 + 6880.95/Re)
  // Re = 1:   24·1.1806 + 0.4251/6881.95 = 28.3344 + 0.0000618 = 28.3344617703
  EXPECT_NEAR(cd(DragLaw::of<HaiderLevenspielDrag>(), 1.0), 28.3344617703, 28.3 * rel);
  // Re = 200: 200^0.6459 = 30.63623; 0.12·(1 + 5.532918) = 0.783948; 0.4251/35.40475 = 0.0120069
  //           C_D = 0.795955168025 (also the value quoted by the `fluids` library for Re = 200)
  EXPECT_NEAR(cd(DragLaw::of<HaiderLevenspielDrag>(), 200.0), 0.795955168025, 0.8 * rel);
  // Re = 1e4: 24e-4 (1 + 0.1806·383.354) + 0.4251/1.688095 = 0.168561 + 0.251822 = 0.420383
  EXPECT_NEAR(cd(DragLaw::of<HaiderLevenspielDrag>(), 1e4), 0.420383278515, 0.42 * rel);
}

TEST(DragLaws, GanserSphereAndNonsphereHandValues) {
  // Sphere (K1 = K2 = 1): C_D = (24/Re)(1 + 0.1118 Re^0.6567) + 0.4305/(1 + 3305/Re)
  // Re = 1:   24·1.1118 + 0.4305/3306 = 26.6832 + 0.0001302 = 26.6833302178
  EXPECT_NEAR(cd(DragLaw::of<GanserDrag>(), 1.0), 26.6833302178, 26.7 * rel);
  // Re = 100: 100^0.6567 = 20.57785; 0.24·(1 + 2.300604) = 0.792145; + 0.4305/34.05 = 0.0126432
  EXPECT_NEAR(cd(DragLaw::of<GanserDrag>(), 100.0), 0.804788046622, 0.8 * rel);
  // ψ = 0.8, isometric: K1 = 1/(1/3 + (2/3)/√0.8) = 3/(1 + 2.236068) = 0.927050983;
  // K2 = 10^(1.8148·(−log10 0.8)^0.5743) = 10^(1.8148·0.0969100^0.5743) = 10^0.4750073
  // = 2.98543283; Re = 100: Re* = Re K1 K2 = 276.7648; C_D = K2 [(24/Re*)(1 + 0.1118 Re*^0.6567) +
  // 0.4305/(1 + 3305/Re*)]
  //           = 1.52040323055
  const ParticleShape psi08{0.8, 1.0};
  EXPECT_NEAR(ganser_stokes_shape_factor(psi08), 0.927050983125, 1e-11);
  EXPECT_NEAR(ganser_newton_shape_factor(psi08), 2.98543282556, 3e-11);
  EXPECT_NEAR(cd(DragLaw::of<GanserDrag>(), 100.0, psi08), 1.52040323055, 1.5 * rel);
  // Not isometric, d_n/d_v = 1.2: K1 = 1/(0.4 + 0.745356) = 0.873090992; Re = 50:
  EXPECT_NEAR(cd(DragLaw::of<GanserDrag>(), 50.0, ParticleShape{0.8, 1.2}), 2.10363912992,
              2.1 * rel);
}

TEST(DragLaws, ChienHandValues) {
  // C_D = 30/Re + 67.289 e^{−5.03 ψ}; sphere: 67.289·e^{−5.03} = 67.289·0.006538811 = 0.4399900
  EXPECT_NEAR(cd(DragLaw::of<ChienDrag>(), 1.0), 30.4399900245, 30.4 * rel);
  EXPECT_NEAR(cd(DragLaw::of<ChienDrag>(), 100.0), 0.739990024482, 0.74 * rel);
  // ψ = 0.6: 67.289·e^{−3.018} = 67.289·0.04889892 = 3.290359; + 30/100
  EXPECT_NEAR(cd(DragLaw::of<ChienDrag>(), 100.0, ParticleShape{0.6, 1.0}), 3.59035932468,
              3.6 * rel);
}

TEST(DragLaws, StokesLimits) {
  // f → 1 as Re_d → 0 for the sphere laws with a Stokes limit; the error is the first
  // correction term: SN 0.15 Re^0.687, HL 0.1806 Re^0.6459, Ganser 0.1118 Re^0.6567.
  const double re = 1e-8;
  EXPECT_NEAR(drag_correction(DragLaw::of<SchillerNaumannDrag>(), re), 1.0,
              0.15 * std::pow(re, 0.687) * 1.01);
  EXPECT_NEAR(drag_correction(DragLaw::of<HaiderLevenspielDrag>(), re), 1.0,
              0.1806 * std::pow(re, 0.6459) * 1.01);
  EXPECT_NEAR(drag_correction(DragLaw::of<GanserDrag>(), re), 1.0,
              0.1118 * std::pow(re, 0.6567) * 1.01);
  EXPECT_EQ(drag_correction(DragLaw::of<SchillerNaumannDrag>(), 0.0), 1.0);
  EXPECT_EQ(drag_correction(DragLaw::of<HaiderLevenspielDrag>(), 0.0), 1.0);
  EXPECT_EQ(drag_correction(DragLaw::of<GanserDrag>(), 0.0), 1.0);
  // Ganser for a nonsphere tends to 1/K1 (Stokes drag of the shape), Chien to 30/24 = 1.25 for
  // any shape (no Stokes limit: 25 % too much drag on a sphere at Re_d → 0).
  const ParticleShape psi08{0.8, 1.0};
  EXPECT_NEAR(drag_correction(DragModel{DragLaw::of<GanserDrag>(), psi08}, 0.0),
              1.0 / 0.927050983125, 1e-11);
  EXPECT_EQ(drag_correction(DragLaw::of<ChienDrag>(), 0.0), 1.25);
  EXPECT_EQ(drag_correction(DragLaw::of<ChienDrag>(), 0.0, 0.5), 1.25);
}

TEST(DragLaws, SmoothLawsAreContinuous) {
  // |Δf/f| ≤ (d ln f / d ln Re_d)·|ΔRe_d/Re_d|; the local slope stays below 2 (at most ≈ 1.12, in
  // the transition to the Newton regime), so a 1e-9 step in Re_d may change f by < 2e-9.
  for (const DragLaw law :
       {DragLaw::of<HaiderLevenspielDrag>(), DragLaw::of<GanserDrag>(), DragLaw::of<ChienDrag>()}) {
    for (double re = 1e-3; re < 1e5; re *= 1.7) {
      const double f0 = drag_correction(law, re);
      const double f1 = drag_correction(law, re * (1 + 1e-9));
      EXPECT_LT(std::abs(f1 / f0 - 1.0), 2e-9) << law.name() << " at Re_d = " << re;
    }
  }
}

TEST(DragLaws, ShapeValidation) {
  EXPECT_NO_THROW(validate(ParticleShape{}));
  EXPECT_THROW(validate(ParticleShape{0.0, 1.0}), core::InputError);
  EXPECT_THROW(validate(ParticleShape{1.2, 1.0}), core::InputError);
  EXPECT_THROW(validate(ParticleShape{0.8, -1.0}), core::InputError);
}

TEST(DragForce, StokesDragAndReynoldsNumber) {
  // a = 1e-4 m, water (ρ_f = 1000, ν = 1e-6), slip (0, 0, 1e-3) m/s: Re_d = 0.2,
  // F = 6π μ a f w = 6π·1e-3·1e-4·w = 1.884956e-6·w N with f = 1 (stokes).
  const Vec3 slip(0, 0, 1e-3);
  const Vec3 f = drag_force(DragModel{}, slip, 1e-4, 1000.0, 1e-6);
  EXPECT_NEAR(f(2), 6 * std::numbers::pi * 1e-7 * 1e-3, 1e-22);
  EXPECT_EQ(f(0), 0.0);
  // Schiller–Naumann at Re_d = 0.2: f = 1 + 0.15·0.2^0.687 = 1 + 0.15·0.3309845 = 1.049647669
  const Vec3 f_sn =
      drag_force(DragModel{DragLaw::of<SchillerNaumannDrag>(), {}}, slip, 1e-4, 1000.0, 1e-6);
  EXPECT_NEAR(f_sn(2) / f(2), 1 + 0.15 * std::pow(0.2, 0.687), 1e-14);
  EXPECT_NEAR(f_sn(2) / f(2), 1.04964766937, 1e-10);
}

}  // namespace
}  // namespace riley::particles
