#include "validity/force_scaling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace riley::validity {

std::string_view regime_name(Regime regime) {
  switch (regime) {
    case Regime::tracer:
      return "tracer";
    case Regime::ballistic:
      return "ballistic";
    case Regime::nearly_neutrally_buoyant:
      return "nearly_neutrally_buoyant";
  }
  return "?";
}

Regime choose_regime(double rho, double stokes) {
  if (stokes >= 1.0) return Regime::ballistic;
  if (std::fabs(rho - 1.0) < 1.0) return Regime::nearly_neutrally_buoyant;
  return Regime::tracer;
}

std::string_view force_name(Force force) {
  switch (force) {
    case Force::drag:
      return "drag";
    case Force::undisturbed_flow:
      return "undisturbed_flow";
    case Force::added_mass:
      return "added_mass";
    case Force::history:
      return "history";
    case Force::shear_lift:
      return "shear_lift";
    case Force::spin_lift:
      return "spin_lift";
    case Force::faxen:
      return "faxen";
  }
  return "?";
}

std::string_view force_symbol(Force force) {
  switch (force) {
    case Force::drag:
      return "F_D";
    case Force::undisturbed_flow:
      return "F_U";
    case Force::added_mass:
      return "F_A";
    case Force::history:
      return "F_H";
    case Force::shear_lift:
      return "F_L";
    case Force::spin_lift:
      return "F_LR";
    case Force::faxen:
      return "Faxen";
  }
  return "?";
}

double ForceSizes::largest() const {
  return std::max({undisturbed_flow, added_mass, drag, history});
}

ForceSizes table_2_4(Regime regime, double rho, double st) {
  const double density_gap = std::fabs(rho - 1.0);  // |ρ − 1|
  const double inertia = 2.0 * rho + 1.0;           // 2ρ + 1
  ForceSizes s;
  s.regime = regime;
  switch (regime) {
    case Regime::tracer:  // Eq. (2.91); here |ρ − 1| ≥ 1
      s.reference = Force::drag;
      s.undisturbed_flow = 1.0 / density_gap;
      s.added_mass = st / inertia;
      s.drag = 1.0;
      s.history = 3.0 * std::sqrt(st / inertia);
      s.source = "Eq. (2.91)";
      break;
    case Regime::ballistic:
      if (st <= density_gap) {  // F_U ≤ F_D: Eq. (2.99)
        s.reference = Force::drag;
        s.undisturbed_flow = st / density_gap;
        s.added_mass = st / (2.0 * density_gap);
        s.drag = 1.0;
        s.history = 1.5 * std::sqrt(inertia) * std::sqrt(st) / density_gap;
        s.source = "Eq. (2.99)";
      } else {  // F_U > F_D: normalized by F_U, Eq. (2.101)
        s.reference = Force::undisturbed_flow;
        s.undisturbed_flow = 1.0;
        s.added_mass = 0.5;
        s.drag = density_gap / st;
        s.history = 1.5 * std::sqrt(inertia / st);
        s.source = "Eq. (2.99), (2.101)";
      }
      break;
    case Regime::nearly_neutrally_buoyant:  // Eq. (2.102), exact forms
      s.reference = Force::undisturbed_flow;
      s.undisturbed_flow = 1.0;
      s.added_mass = density_gap * st / inertia;
      s.drag = density_gap;
      s.history = 3.0 * density_gap * std::sqrt(st / inertia);
      s.source = "Eq. (2.102)";
      break;
  }
  return s;
}

double shear_lift_to_drag(double shear_reynolds) {
  return 6.45 / (6.0 * std::numbers::pi) * std::sqrt(shear_reynolds);
}

double spin_lift_to_drag(double rotation_reynolds) {
  return rotation_reynolds / 6.0;
}

FaxenEstimate faxen_importance(double radius, double velocity, double length, double slip,
                               double taylor_microscale) {
  const double faxen_velocity = radius * radius / 6.0 * velocity / (length * length);
  const double drag_error =
      slip > 0 ? faxen_velocity / slip
               : (faxen_velocity > 0 ? std::numeric_limits<double>::infinity() : 0.0);
  if (drag_error < 1.0) return {drag_error, false, "Eq. (2.103)-(2.104), Table 2.5"};
  const double ratio = radius / taylor_microscale;
  return {ratio * ratio / 15.0, true, "Eq. (2.110), Table 2.5"};
}

}  // namespace riley::validity
