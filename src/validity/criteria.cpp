#include "validity/criteria.hpp"

#include <fmt/format.h>

#include <cmath>

#include "validity/conventions.hpp"
#include "validity/rarefaction.hpp"

namespace riley::validity {

Status judge(const std::optional<double>& value, double limit, bool below) {
  if (!value || std::isnan(*value)) return Status::unknown;
  return (below ? *value < limit : *value > limit) ? Status::holds : Status::fails;
}

namespace {

Criterion make(CriterionId id, std::string table, std::string symbol, std::string condition,
               std::optional<double> value, double limit, bool below, std::string effect,
               std::string source) {
  Criterion c;
  c.id = id;
  c.table = std::move(table);
  c.symbol = std::move(symbol);
  c.condition = std::move(condition);
  c.value = value;
  c.limit = limit;
  c.below = below;
  c.status = judge(value, limit, below);
  c.effect = std::move(effect);
  c.source = std::move(source);
  return c;
}

void mark_not_applicable(Criterion& c, std::string why) {
  c.status = Status::not_applicable;
  c.note = std::move(why);
}

// The MRE's derivation: Eq. (2.7)–(2.9) and the unsteady-force condition (2.13).
void add_mre_conditions(std::vector<Criterion>& rows, const CaseNumbers& n) {
  Criterion radius = make(CriterionId::radius_ratio, "Eq. (2.9)", "a/L", "a/L < 0.1",
                          n.radius_ratio, small_radius_ratio, true,
                          "flow quadratic across the particle (Faxen expansion)", "Eq. (2.9)");
  // "The error is expected to drop very fast with decreasing a/L (as its third power)".
  radius.error = n.radius_ratio * n.radius_ratio * n.radius_ratio;
  radius.error_measure = "(a/L)^3 (text after Eq. 2.9)";
  rows.push_back(radius);

  rows.push_back(make(CriterionId::local_reynolds, "Eq. (2.7)", "Re_loc", "(a/L)(aU/nu) < 0.01",
                      n.local_reynolds, much_less_than_one, true, "Stokes flow around the particle",
                      "Eq. (2.7)"));

  Criterion re_p =
      make(CriterionId::particle_reynolds, "Table 2.2", "Re_p", "Re_p < 0.01", n.particle_reynolds,
           much_less_than_one, true, "inertial effects on drag", "Eq. (2.8), (2.11)");
  re_p.error = 3.0 / 8.0 * n.particle_reynolds;  // Oseen's correction, Eq. (2.11)
  re_p.error_measure = "E(F_D) ~ 3/8 Re_p";
  re_p.note = fmt::format("W = {:.3g} m/s, {}", n.slip.used, n.slip.source);
  rows.push_back(re_p);

  Criterion unsteady =
      make(CriterionId::unsteady_reynolds, "Eq. (2.13)", "Re_p^2(2rho+1)/9",
           "Re_p^2 (2rho+1)/9 < 0.01", n.unsteady_reynolds, much_less_than_one, true,
           "Basset kernel (unsteady forces, Lovalenti & Brady 1993)", "Eq. (2.12)-(2.13)");
  unsteady.note = "tau_p << nu/W^2: else the history kernel decays faster than t^-1/2";
  rows.push_back(unsteady);
}

void add_table_2_2(std::vector<Criterion>& rows, const Input& in, const CaseNumbers& n) {
  Criterion shear =
      make(CriterionId::shear_reynolds, "Table 2.2", "Re_s", "Re_s < 0.01", n.shear_reynolds,
           much_less_than_one, true, "lift force due to shear", "Eq. (2.14)-(2.17)");
  shear.error = n.shear_lift;
  shear.error_measure = "F_L,Saff/F_D ~ 0.34 sqrt(Re_s)";
  shear.note = "|curl u| ~ U/L; Table 2.2 prints (1/3) Re_s, Eq. (2.17) gives 0.34 sqrt(Re_s)";
  rows.push_back(shear);

  Criterion spin = make(CriterionId::rotation_reynolds, "Table 2.2", "Re_Omega", "Re_Omega < 0.01",
                        n.rotation_reynolds, much_less_than_one, true,
                        "lift due to particle spin (Magnus)", "Eq. (2.18)-(2.20)");
  spin.error = n.spin_lift;
  spin.error_measure = "F_L,Rub/F_D ~ Re_Omega/6";
  spin.note = "particle spin ~ U/L (Maxey 1987)";
  rows.push_back(spin);

  Criterion shape = make(CriterionId::nonsphericity, "Table 2.2", "eps_p", "eps_p < 0.01",
                         in.particle.shape_deviation, much_less_than_one, true, "nonsphericity",
                         "Eq. (2.26)-(2.29)");
  shape.error = in.particle.shape_deviation;
  shape.error_measure = "E(F_D) <= eps_p";
  if (!in.particle.shape_deviation) shape.note = "set [validity] shape_deviation";
  rows.push_back(shape);

  Criterion kn = make(CriterionId::knudsen, "Table 2.2", "Kn", "Kn < 0.01", n.knudsen,
                      much_less_than_one, true, "no-slip breaks down (gases)", "Eq. (2.60)-(2.64)");
  kn.error_measure = "E(F_D) ~ b/(1+3b), b = 1.5 Kn (sigma_m = 0.8)";
  if (!in.fluid.is_gas) {
    mark_not_applicable(kn, "liquid: Brownian motion comes first (thesis 2.2.5)");
  } else if (!n.knudsen) {
    kn.note = "set [validity] mean_free_path (or gas_pressure)";
  } else {
    kn.error = slip_drag_error(*n.inverse_slip);
    // Polished surfaces (σ_m = 0.2) give β⁻¹ = 9 Kn.
    kn.note =
        fmt::format("E up to {:.2g} for polished surfaces (b = 9 Kn)",
                    slip_drag_error(inverse_slip_coefficient(*n.knudsen, polished_accommodation)));
  }
  rows.push_back(kn);

  Criterion drift = make(CriterionId::brownian_drift, "Table 2.2", "delta/delta_f",
                         "delta(T)/delta_f(T) < 0.01", n.brownian_drift, much_less_than_one, true,
                         "Brownian motion vs inertial drift", "Eq. (2.74)-(2.83)");
  drift.error = n.brownian_drift;
  drift.error_measure = "delta(T)/(W T)";
  if (n.rho == 1.0) {
    drift.status = Status::unknown;
    drift.note = "neutrally buoyant: no inertial drift to compare with (text after Eq. 2.83)";
  } else if (!n.brownian_drift) {
    mark_not_applicable(drift, "no flow-driven drift (U = 0 or T infinite)");
  } else {
    drift.note = fmt::format("Sc = {:.3g}, D = {:.3g} m^2/s{}", n.schmidt, n.diffusivity,
                             n.temperature_assumed ? " (293.15 K assumed)" : "");
  }
  rows.push_back(drift);

  Criterion settling =
      make(CriterionId::brownian_settling, "Table 2.2", "Pe_g", "Pe_g > 100", n.settling_peclet,
           much_greater_than_one, false, "Brownian motion vs settling", "Eq. (2.84)");
  settling.error_measure = "delta/delta_g ~ 1/Pe_g";
  if (n.settling_peclet) {
    settling.error = 1.0 / *n.settling_peclet;
  } else {
    mark_not_applicable(settling, "no settling (g = 0 or rho = 1)");
  }
  rows.push_back(settling);
}

void add_table_2_3(std::vector<Criterion>& rows, const Input& in, const CaseNumbers& n) {
  const bool single = in.particle.count && *in.particle.count <= 1.0;

  Criterion alpha = make(CriterionId::solid_fraction, "Table 2.3", "alpha_p", "alpha_p < 0.01/|S|",
                         n.solid_fraction, much_less_than_one / n.settling.magnitude, true,
                         "collective effects in settling", "Eq. (2.33), (2.51)");
  alpha.error_measure = "|S| alpha_p (Eq. 2.33)";
  if (n.solid_fraction) alpha.error = n.settling.magnitude * *n.solid_fraction;
  if (single) {
    mark_not_applicable(alpha, "a single particle");
  } else {
    alpha.note = fmt::format("S = {:.3g}: {}", n.settling.value, n.settling.model);
    if (!n.solid_fraction) alpha.note += "; set [validity] domain_volume";
  }
  rows.push_back(alpha);

  Criterion collisions =
      make(CriterionId::collisions, "Table 2.3", "St_coll", "St_coll < 0.01", n.collision_stokes,
           much_less_than_one, true, "collisions matter", "Eq. (2.52)-(2.59)");
  collisions.error = n.collision_stokes;
  collisions.error_measure = "St_coll = tau_p/tau_coll";
  if (single) {
    mark_not_applicable(collisions, "a single particle");
  } else {
    collisions.note = "settling + flow-driven rates (Eq. 2.55 + 2.58; 2.59 takes the min)";
    if (!n.solid_fraction) collisions.note += "; set [validity] domain_volume";
  }
  rows.push_back(collisions);
}

}  // namespace

std::vector<Criterion> build_criteria(const Input& in, const CaseNumbers& n) {
  std::vector<Criterion> rows;
  add_mre_conditions(rows, n);
  add_table_2_2(rows, in, n);
  add_table_2_3(rows, in, n);
  return rows;
}

}  // namespace riley::validity
