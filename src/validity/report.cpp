#include "validity/report.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "validity/criteria.hpp"
#include "validity/verdicts.hpp"

namespace riley::validity {

std::string_view status_name(Status status) {
  switch (status) {
    case Status::holds:
      return "holds";
    case Status::fails:
      return "fails";
    case Status::unknown:
      return "unknown";
    case Status::not_applicable:
      return "not_applicable";
  }
  return "?";
}

std::string_view criterion_key(CriterionId id) {
  switch (id) {
    case CriterionId::radius_ratio:
      return "radius_ratio";
    case CriterionId::local_reynolds:
      return "local_reynolds";
    case CriterionId::particle_reynolds:
      return "particle_reynolds";
    case CriterionId::unsteady_reynolds:
      return "unsteady_reynolds";
    case CriterionId::shear_reynolds:
      return "shear_reynolds";
    case CriterionId::rotation_reynolds:
      return "rotation_reynolds";
    case CriterionId::nonsphericity:
      return "nonsphericity";
    case CriterionId::knudsen:
      return "knudsen";
    case CriterionId::brownian_drift:
      return "brownian_drift";
    case CriterionId::brownian_settling:
      return "brownian_settling";
    case CriterionId::solid_fraction:
      return "solid_fraction";
    case CriterionId::collisions:
      return "collisions";
  }
  return "?";
}

std::string_view importance_name(Importance importance) {
  return importance == Importance::needed ? "needed" : "negligible";
}

std::string_view verdict_name(Verdict verdict) {
  switch (verdict) {
    case Verdict::needed:
      return "needed";
    case Verdict::negligible:
      return "negligible";
    case Verdict::outside_validity:
      return "outside_validity";
  }
  return "?";
}

std::string_view verdict_text(Verdict verdict) {
  return verdict == Verdict::outside_validity ? "outside the model's validity"
                                              : verdict_name(verdict);
}

const Criterion& Report::criterion(CriterionId id) const {
  for (const Criterion& c : criteria) {
    if (c.id == id) return c;
  }
  throw std::logic_error("validity::Report: missing criterion");
}

const ForceVerdict& Report::verdict(Force force) const {
  for (const ForceVerdict& v : verdicts) {
    if (v.force == force) return v;
  }
  throw std::logic_error("validity::Report: missing force verdict");
}

namespace {

std::vector<DimensionlessNumber> list_numbers(const Input& in, const CaseNumbers& n) {
  std::vector<DimensionlessNumber> list{
      {"rho", "relative density", n.rho, "rho_p/rho_f", "Eq. (2.3)"},
      {"Re", "flow Reynolds number", n.flow_reynolds, "U L/nu", "Eq. (2.3)"},
      {"St", "Stokes number", n.stokes, "tau_p/T, tau_p = (2rho+1)a^2/(9nu)", "Eq. (2.3)-(2.4)"},
      {"St_Omega", "rotational Stokes number", n.rotational_stokes, "rho a^2/(15 nu T)",
       "Eq. (2.23)"},
      {"Fr", "Froude number", std::optional<double>(), "U/sqrt(g L)", "Eq. (2.3)"},
      {"a/L", "radius over flow length", n.radius_ratio, "a/L", "Eq. (2.9)"},
      {"Re_loc", "flow Reynolds number at the particle scale", n.local_reynolds, "(a/L)(a U/nu)",
       "Eq. (2.7)"},
      {"Re_p", "particle Reynolds number (radius)", n.particle_reynolds, "a W/nu", "Eq. (2.5)"},
      {"Re_s", "shear Reynolds number", n.shear_reynolds, "a^2 |curl u|/nu, |curl u| ~ U/L",
       "Eq. (2.15)"},
      {"Re_Omega", "rotational Reynolds number", n.rotation_reynolds,
       "a^2 Omega_p/nu, Omega_p ~ U/L", "Eq. (2.19)"},
      {"Kn", "Knudsen number", n.knudsen, "lambda/a", "Eq. (2.60)"},
      {"Sc", "Schmidt number", n.schmidt, "nu/D, D = k theta/(6 pi mu a)", "Eq. (2.69), (2.83)"},
      {"Pe_g", "settling Peclet number", n.settling_peclet, "W_g a/D", "Eq. (2.84)"},
      {"alpha_p", "solid volume fraction", n.solid_fraction, "N (4/3) pi a^3/V", "Eq. (2.32)"},
      {"St_coll", "collisional Stokes number", n.collision_stokes, "tau_p/tau_coll",
       "Eq. (2.52)-(2.59)"},
  };
  if (in.gravity > 0) list[4].value = n.froude;
  return list;
}

std::string explain_regime(const CaseNumbers& n) {
  const double gap = std::fabs(n.rho - 1.0);
  switch (n.sizes.regime) {
    case Regime::ballistic:
      return fmt::format("St = {:.3g} >= 1: too slow for the smallest flow scales (Eq. 2.97)",
                         n.stokes);
    case Regime::nearly_neutrally_buoyant:
      return fmt::format("St = {:.3g} < 1, |rho-1| = {:.3g} < 1: F_U > F_D (Eq. 2.91, 2.102)",
                         n.stokes, gap);
    case Regime::tracer:
      return fmt::format("St = {:.3g} < 1, |rho-1| = {:.3g} >= 1: drag dominates (Eq. 2.89)",
                         n.stokes, gap);
  }
  return "";
}

Status mre_status(const std::vector<Criterion>& criteria) {
  bool unknown = false;
  for (const Criterion& c : criteria) {
    switch (c.id) {
      case CriterionId::radius_ratio:
      case CriterionId::local_reynolds:
      case CriterionId::particle_reynolds:
      case CriterionId::unsteady_reynolds:
      case CriterionId::knudsen:
      case CriterionId::solid_fraction:
        if (c.status == Status::fails) return Status::fails;
        if (c.status == Status::unknown) unknown = true;
        break;
      default:
        break;
    }
  }
  return unknown ? Status::unknown : Status::holds;
}

std::vector<std::string> collect_notes(const Input& in, const CaseNumbers& n) {
  std::vector<std::string> notes;
  if (std::isinf(in.flow.time) || n.stokes == 0) {
    notes.push_back(
        "T is infinite: Table 2.4 covers flow-driven motion only; a start-up slip "
        "decays over tau_p with F_H/F_D ~ 3/sqrt(2rho+1) (Table 2.4 with T = tau_p)");
  }
  if (!in.slip_velocity && n.slip.settling > n.slip.flow_driven) {
    notes.push_back(
        "settling dominates the slip: Table 2.4 compares the flow-driven parts of "
        "the forces (the steady drag balancing the submerged weight is not counted)");
  }
  return notes;
}

}  // namespace

Report assess(const Input& input) {
  validate(input);
  Report r;
  r.input = input;
  r.numbers_used = compute_case_numbers(input);
  const CaseNumbers& n = r.numbers_used;
  r.numbers = list_numbers(input, n);
  r.criteria = build_criteria(input, n);
  r.regime = n.sizes.regime;
  r.regime_reason = explain_regime(n);
  r.verdicts = build_verdicts(input, n, r.criteria);
  r.mre_validity = mre_status(r.criteria);
  r.notes = collect_notes(input, n);
  return r;
}

}  // namespace riley::validity
