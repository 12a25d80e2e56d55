#include "validity/verdicts.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "validity/conventions.hpp"

namespace riley::validity {
namespace {

// The conditions a force's model relies on, and which of them fail.
class Conditions {
 public:
  explicit Conditions(const std::vector<Criterion>& criteria) : criteria_(criteria) {}

  void require(CriterionId id) {
    const Criterion& c = find(id);
    if (c.status == Status::fails) {
      failed_.push_back(fmt::format("{} ({})", c.condition, c.source));
      failed_ids_.push_back(id);
    }
    if (c.status == Status::unknown) unknown_ = true;
  }
  bool fails(CriterionId id) const {
    return std::find(failed_ids_.begin(), failed_ids_.end(), id) != failed_ids_.end();
  }
  void require(bool holds, std::string condition) {
    if (!holds) failed_.push_back(std::move(condition));
  }
  Status status() const {
    if (!failed_.empty()) return Status::fails;
    return unknown_ ? Status::unknown : Status::holds;
  }
  const std::vector<std::string>& failed() const { return failed_; }

 private:
  const Criterion& find(CriterionId id) const {
    for (const Criterion& c : criteria_) {
      if (c.id == id) return c;
    }
    throw std::logic_error("validity: missing criterion row");
  }

  const std::vector<Criterion>& criteria_;
  std::vector<std::string> failed_;
  std::vector<CriterionId> failed_ids_;
  bool unknown_ = false;
};

ForceVerdict decide(ForceVerdict v, const Conditions& conditions, std::string outside_hint) {
  if (outside_hint.empty() && conditions.fails(CriterionId::radius_ratio)) {
    outside_hint = "too large for a point particle (a/L)";
  }
  if (v.force != Force::drag) {  // drag is always retained: the reference of §2.3.1
    v.importance = v.size < negligible_force_ratio ? Importance::negligible : Importance::needed;
  }
  v.validity = conditions.status();
  v.failed = conditions.failed();
  if (v.importance == Importance::negligible) {
    v.verdict = Verdict::negligible;
    if (v.enabled) v.advice = "can be switched off";
  } else if (v.validity == Status::fails) {
    v.verdict = Verdict::outside_validity;
    v.advice = v.enabled ? outside_hint
                         : (outside_hint.empty() ? "disabled but not negligible"
                                                 : "disabled but not negligible; " + outside_hint);
  } else {
    v.verdict = Verdict::needed;
    if (!v.enabled) v.advice = "disabled: switch it on";
  }
  return v;
}

ForceVerdict start(Force force, bool enabled, std::string model, double size, double size_vs_drag,
                   std::string source) {
  ForceVerdict v;
  v.force = force;
  v.enabled = enabled;
  v.model = enabled ? std::move(model) : "none";
  v.size = size;
  v.size_vs_drag = size_vs_drag;
  v.source = std::move(source);
  return v;
}

}  // namespace

std::vector<ForceVerdict> build_verdicts(const Input& in, const CaseNumbers& n,
                                         const std::vector<Criterion>& criteria) {
  const ForceSizes& s = n.sizes;
  const ForceSelection& f = in.forces;
  const double dominant = s.largest();
  const double drag_share = s.drag / dominant;  // F_D/F_dominant
  // Size relative to drag from a size relative to the reference force.
  auto vs_drag = [&](double size) {
    return s.drag > 0 ? size / s.drag : std::numeric_limits<double>::infinity();
  };
  const std::string table = fmt::format("Table 2.4, {}", s.source);
  std::vector<ForceVerdict> verdicts;

  {  // F_D
    ForceVerdict v = start(Force::drag, true, f.drag_name, drag_share, 1.0, table);
    Conditions c(criteria);
    c.require(CriterionId::radius_ratio);
    c.require(CriterionId::knudsen);
    if (!f.drag_models_shape) c.require(CriterionId::nonsphericity);
    c.require(CriterionId::solid_fraction);
    if (f.drag == DragModel::stokes) {
      c.require(CriterionId::local_reynolds);
      c.require(CriterionId::particle_reynolds);
    } else {
      const double re_d = 2.0 * n.particle_reynolds;
      c.require(re_d < f.drag_max_reynolds_diameter,
                fmt::format("Re_d = {:.3g} < {:.3g} ({} range)", re_d, f.drag_max_reynolds_diameter,
                            f.drag_name));
    }
    // What the failing conditions call for, most common first.
    std::string hint;
    if (c.fails(CriterionId::particle_reynolds)) {
      hint = "use a finite-Re drag law";
    } else if (c.fails(CriterionId::knudsen)) {
      hint = "needs a slip (Cunningham) correction";
    } else if (c.fails(CriterionId::solid_fraction)) {
      hint = "neighbours change the drag";
    }
    verdicts.push_back(decide(v, c, hint));
  }
  {  // F_U relies only on a/L ≪ 1 (thesis text after Eq. 2.9)
    ForceVerdict v = start(Force::undisturbed_flow, f.undisturbed_flow, "mre",
                           s.undisturbed_flow / dominant, vs_drag(s.undisturbed_flow), table);
    Conditions c(criteria);
    c.require(CriterionId::radius_ratio);
    verdicts.push_back(decide(v, c, ""));
  }
  {  // F_A in the Auton et al. (1988) form stays accurate at finite Re (thesis §2.1)
    ForceVerdict v = start(Force::added_mass, f.added_mass, "auton", s.added_mass / dominant,
                           vs_drag(s.added_mass), table);
    Conditions c(criteria);
    c.require(CriterionId::radius_ratio);
    verdicts.push_back(decide(v, c, ""));
  }
  {  // F_H: the Basset kernel needs Stokes flow and Eq. (2.13)
    ForceVerdict v =
        start(Force::history, f.history, f.history_name, s.history / dominant, vs_drag(s.history),
              table);
    Conditions c(criteria);
    c.require(CriterionId::radius_ratio);
    c.require(CriterionId::local_reynolds);
    c.require(CriterionId::unsteady_reynolds);
    const bool finite_re =
        c.fails(CriterionId::unsteady_reynolds) || c.fails(CriterionId::local_reynolds);
    verdicts.push_back(decide(v, c, finite_re ? "needs a finite-Re kernel" : ""));
  }
  {  // Shear lift, Eq. (2.17)
    ForceVerdict v =
        start(Force::shear_lift, f.shear_lift != ShearLiftModel::none, f.shear_lift_name,
              n.shear_lift * drag_share, n.shear_lift, "Eq. (2.17)");
    Conditions c(criteria);
    std::string hint;
    if (f.shear_lift == ShearLiftModel::saffman) {
      // Saffman (1965): Re_p ≪ 1, Re_s ≪ 1 and Re_p ≪ √Re_s (thesis text after Eq. 2.14).
      c.require(CriterionId::particle_reynolds);
      c.require(CriterionId::shear_reynolds);
      const double ratio = n.particle_reynolds > 0
                               ? std::sqrt(n.shear_reynolds) / n.particle_reynolds
                               : std::numeric_limits<double>::infinity();
      c.require(ratio > much_greater_than_one,
                fmt::format("sqrt(Re_s)/Re_p = {:.3g} > 100 (Eq. 2.14)", ratio));
      hint = "use a finite-Re lift law";
    } else if (f.shear_lift == ShearLiftModel::correlation) {
      c.require(CriterionId::radius_ratio);
    }
    verdicts.push_back(decide(v, c, hint));
  }
  {  // Spin lift, Eq. (2.20)
    ForceVerdict v = start(Force::spin_lift, f.spin_lift != SpinLiftModel::none, f.spin_lift_name,
                           n.spin_lift * drag_share, n.spin_lift, "Eq. (2.20)");
    Conditions c(criteria);
    std::string hint;
    if (f.spin_lift == SpinLiftModel::rubinow_keller) {
      c.require(CriterionId::particle_reynolds);  // zeroth order in Re_p (Eq. 2.18)
      hint = "use a finite-Re spin lift";
    } else if (f.spin_lift == SpinLiftModel::correlation) {
      c.require(CriterionId::radius_ratio);
    }
    verdicts.push_back(decide(v, c, hint));
  }
  {  // Faxén corrections, Table 2.5
    const double size = n.faxen.velocity_measure ? n.faxen.value : n.faxen.value * drag_share;
    ForceVerdict v = start(Force::faxen, f.faxen, "faxen", size,
                           n.faxen.velocity_measure ? size : n.faxen.value, n.faxen.source);
    Conditions c(criteria);
    c.require(CriterionId::radius_ratio);
    verdicts.push_back(decide(v, c, ""));
  }
  return verdicts;
}

}  // namespace riley::validity
