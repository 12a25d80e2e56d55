#include "validity/settling_coefficient.hpp"

#include <algorithm>
#include <cmath>

#include "validity/conventions.hpp"

namespace riley::validity {

double RdfPowerLaw::cluster_size() const {
  return c1 > 0 ? std::pow(c0, 1.0 / c1) : 0.0;
}

double lognormal_fit(double a, double b, double c, double x) {
  const double deviation = std::log(x) - b;
  return a / x * std::exp(-deviation * deviation / (2.0 * c * c));
}

RdfPowerLaw zaichik_alipchenkov_rdf(double st) {
  constexpr double non_local_diffusion = 0.42;  // B_NL (Bragg & Collins 2014)
  const double st2 = st * st;
  return {1.0 + 12.0 * st2, (6.0 * st2 - 9.8 * st2 * st + 6.2 * st2 * st2) / non_local_diffusion};
}

RdfPowerLaw ireland_rdf(double st) {
  return {1.0 + lognormal_fit(1.0713, 0.985322, 1.09278, st),
          lognormal_fit(11.1892, 1.19499, 0.93432, st)};
}

namespace {

// ∫ from r0 to r1 of r^(1 − c1) dr = (r1^e − r0^e)/e with e = 2 − c1, written as
// r0^e expm1(e ln(r1/r0))/e so that it stays accurate as c1 → 2 (where it is ln(r1/r0)).
double power_integral(double r0, double r1, double c1) {
  const double e = 2.0 - c1;
  const double log_ratio = std::log(r1 / r0);
  const double x = e * log_ratio;
  const double scaled = std::fabs(x) < 1e-12 ? log_ratio : std::expm1(x) / e;
  return std::pow(r0, e) * scaled;
}

}  // namespace

double clustering_settling_coefficient(const RdfPowerLaw& rdf, double radius_over_kolmogorov) {
  const double contact = 2.0 * radius_over_kolmogorov;  // no centres closer than 2a
  const double cluster = rdf.cluster_size();
  if (rdf.c1 <= 0 || contact >= cluster) return 0.0;
  // ∫ (c0 r^(−c1) − 1) r dr over [2a/η, L_cluster]; Γ = 1 beyond L_cluster.
  const double integral = rdf.c0 * power_integral(contact, cluster, rdf.c1) -
                          0.5 * (cluster * cluster - contact * contact);
  return 3.0 * integral / (radius_over_kolmogorov * radius_over_kolmogorov);
}

SettlingCoefficient settling_coefficient(double stokes, double radius_over_kolmogorov) {
  SettlingCoefficient s;
  const double uniform = std::fabs(batchelor_settling_coefficient);
  if (stokes < 0.01) {
    s.value = batchelor_settling_coefficient;
    s.magnitude = uniform;
    s.model = "uniform suspension, Batchelor 1972 (Eq. 2.33)";
    return s;
  }
  if (stokes < 0.1) {
    s.rdf = zaichik_alipchenkov_rdf(stokes);
    s.model = "clustering, Zaichik-Alipchenkov RDF (Eq. 2.47, c1/0.42) in Eq. (2.48)";
  } else {
    s.rdf = ireland_rdf(std::min(stokes, 1.0));
    s.model = stokes > 1
                  ? "clustering, RDF fit at St = 1 (Eq. 2.50; bound for St > 1) in Eq. (2.48)"
                  : "clustering, RDF fit (Eq. 2.50) in Eq. (2.48)";
  }
  s.value = clustering_settling_coefficient(s.rdf, radius_over_kolmogorov);
  s.magnitude = std::max(uniform, s.value);
  return s;
}

}  // namespace riley::validity
