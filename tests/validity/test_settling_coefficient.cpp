// Settling coefficient S (thesis Eq. 2.33, 2.43–2.51): the fits against hand evaluation, the
// closed-form integral of Eq. (2.48) against numerical quadrature, and its small-a/η limit
// against Eq. (2.45)–(2.46).
#include <gtest/gtest.h>

#include <cmath>

#include "validity/settling_coefficient.hpp"

namespace riley::validity {
namespace {

// 3 (η/a)² ∫ from 2a/η to L_cluster of (c0 r^(−c1) − 1) r dr by composite Simpson in s = ln r
// (the integrand (c0 e^(−c1 s) − 1) e^(2s) is smooth; 20000 panels: relative error < 1e-12).
double settling_by_quadrature(const RdfPowerLaw& rdf, double radius_over_kolmogorov) {
  const double lo = std::log(2 * radius_over_kolmogorov);
  const double hi = std::log(std::pow(rdf.c0, 1 / rdf.c1));
  const int panels = 20000;
  const double h = (hi - lo) / panels;
  auto f = [&](double s) { return (rdf.c0 * std::exp(-rdf.c1 * s) - 1) * std::exp(2 * s); };
  double sum = f(lo) + f(hi);
  for (int i = 1; i < panels; ++i) sum += (i % 2 ? 4 : 2) * f(lo + i * h);
  const double integral = sum * h / 3;
  return 3 * integral / (radius_over_kolmogorov * radius_over_kolmogorov);
}

TEST(SettlingCoefficient, LognormalFitsOfEquationTwoFifty) {
  // f(a,b,c;x) = (a/x) exp(−(ln x − b)²/(2c²)) at St = 1: c1 = 11.1892 exp(−1.19499²/(2 ×
  // 0.93432²)) = 4.93837, c0 = 1 + 1.0713 exp(−0.985322²/(2 × 1.09278²)) = 1.71346.
  EXPECT_NEAR(ireland_rdf(1.0).c1, 4.938372162789428, 1e-12);
  EXPECT_NEAR(ireland_rdf(1.0).c0, 1.7134610369063432, 1e-12);
  // St = 0.5: c1 = 2.90416 > 2 (NOTES.md: for St ≳ 0.5 only Eq. 2.48 stays finite).
  EXPECT_NEAR(ireland_rdf(0.5).c1, 2.904156317043892, 1e-12);
  // St = 0.1: c1 = 0.101352, c0 = 1.11592, next to Eq. (2.47) at St = 0.1 (c0 = 1.12,
  // c1 = 0.1208 with B_NL): the squared exponent joins the two branches; an unsquared one would
  // give c1 = 111.9 exp(+3.50/1.75) = 827 at St = 0.1.
  EXPECT_NEAR(ireland_rdf(0.1).c1, 0.10135213373924191, 1e-12);
  EXPECT_NEAR(ireland_rdf(0.1).c0, 1.1159211768983994, 1e-12);
  EXPECT_NEAR(zaichik_alipchenkov_rdf(0.1).c0, 1.12, 1e-14);
}

TEST(SettlingCoefficient, ZaichikAlipchenkovWithNonLocalDiffusion) {
  // Eq. (2.47) at St = 0.05: c0 = 1 + 12 × 0.0025 = 1.03;
  // c1 = (6 × 0.0025 − 9.8 × 1.25e-4 + 6.2 × 6.25e-6)/0.42 = 0.01381375/0.42 = 0.0328899.
  const RdfPowerLaw rdf = zaichik_alipchenkov_rdf(0.05);
  EXPECT_NEAR(rdf.c0, 1.03, 1e-14);
  EXPECT_NEAR(rdf.c1, 0.01381375 / 0.42, 1e-15);
  EXPECT_NEAR(rdf.cluster_size(), std::pow(1.03, 0.42 / 0.01381375), 1e-12);
}

TEST(SettlingCoefficient, ClosedFormMatchesQuadrature) {
  for (const auto& [rdf, ratio] :
       {std::pair{zaichik_alipchenkov_rdf(0.05), 0.05}, std::pair{ireland_rdf(0.3), 0.1},
        std::pair{ireland_rdf(0.5), 0.1},   // c1 > 2
        std::pair{ireland_rdf(1.0), 0.01},  // c1 ≈ 4.9
        std::pair{RdfPowerLaw{1.7, 2.0}, 0.1}, std::pair{RdfPowerLaw{1.7, 2.0 + 1e-10}, 0.1}}) {
    const double exact = clustering_settling_coefficient(rdf, ratio);
    EXPECT_NEAR(exact, settling_by_quadrature(rdf, ratio), 1e-9 * exact)
        << "c0 = " << rdf.c0 << ", c1 = " << rdf.c1 << ", a/eta = " << ratio;
  }
}

TEST(SettlingCoefficient, SmallParticleLimitIsEquationTwoFortyFive) {
  // c1 < 2 and a/η → 0: S_2 → b (L_cluster η/a)², b = 3c1/(4 − 2c1) (Eq. 2.45–2.46). The lower
  // limit contributes c0 (2a/η)^(2−c1)/(2−c1) ~ (2e-4)^1.97 relative to L_cluster²: < 1e-6.
  const RdfPowerLaw rdf = zaichik_alipchenkov_rdf(0.05);
  const double ratio = 1e-4;
  const double b = 3 * rdf.c1 / (4 - 2 * rdf.c1);
  const double limit = b * std::pow(rdf.cluster_size() / ratio, 2);
  EXPECT_NEAR(clustering_settling_coefficient(rdf, ratio), limit, 1e-6 * limit);
}

TEST(SettlingCoefficient, Branches) {
  // St < 0.01: uniform suspension, Batchelor's −6.55 (Eq. 2.33).
  const SettlingCoefficient uniform = settling_coefficient(0.005, 0.01);
  EXPECT_EQ(uniform.value, -6.55);
  EXPECT_EQ(uniform.magnitude, 6.55);
  // St > 1: the value at St = 1 (conservative bound, text after Fig. 2.6).
  EXPECT_EQ(settling_coefficient(3.0, 0.01).value, settling_coefficient(1.0, 0.01).value);
  // Clustering weaker than hindered settling: |S| stays at least 6.55 (Riley's choice).
  const SettlingCoefficient weak = settling_coefficient(0.02, 0.1);
  EXPECT_LT(weak.value, 6.55);
  EXPECT_EQ(weak.magnitude, 6.55);
  // No clustering shell when contact (2a/η) is beyond L_cluster.
  EXPECT_EQ(clustering_settling_coefficient(RdfPowerLaw{1.03, 0.0329}, 5.0), 0.0);
}

}  // namespace
}  // namespace riley::validity
