// Text rendering of the applicability report: one screen, ASCII columns.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>

#include "validity/report.hpp"

namespace riley::validity {
namespace {

// Three significant digits, without an exponent between 1e-3 and 1e6 (1500, not 1.5e+03).
std::string number(double x) {
  if (std::isnan(x)) return "-";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  const double magnitude = std::fabs(x);
  if (magnitude == 0 || magnitude < 1e-3 || magnitude >= 1e6) return fmt::format("{:.3g}", x);
  const int decimals = std::max(0, 2 - static_cast<int>(std::floor(std::log10(magnitude))));
  std::string text = fmt::format("{:.{}f}", x, decimals);
  if (text.find('.') != std::string::npos) {
    text.erase(text.find_last_not_of('0') + 1);
    if (text.back() == '.') text.pop_back();
  }
  return text;
}

std::string number(const std::optional<double>& x) {
  return x ? number(*x) : "-";
}

std::string status_text(Status s) {
  switch (s) {
    case Status::holds:
      return "holds";
    case Status::fails:
      return "FAILS";
    case Status::unknown:
      return "unknown";
    case Status::not_applicable:
      return "n/a";
  }
  return "?";
}

std::string_view force_label(Force f) {
  switch (f) {
    case Force::drag:
      return "drag";
    case Force::undisturbed_flow:
      return "undisturbed flow";
    case Force::added_mass:
      return "added mass";
    case Force::history:
      return "history";
    case Force::shear_lift:
      return "shear lift";
    case Force::spin_lift:
      return "spin lift";
    case Force::faxen:
      return "Faxen terms";
  }
  return "?";
}

std::string_view regime_label(Regime r) {
  switch (r) {
    case Regime::tracer:
      return "tracer particle";
    case Regime::ballistic:
      return "ballistic";
    case Regime::nearly_neutrally_buoyant:
      return "nearly neutrally buoyant";
  }
  return "?";
}

void append_inputs(std::string& out, const Report& r) {
  const Input& in = r.input;
  const CaseNumbers& n = r.numbers_used;
  out += fmt::format("  particles  a = {} m, rho_p = {} kg/m^3{}; tau_p = {} s\n",
                     number(in.particle.radius), number(in.particle.density),
                     in.particle.count ? fmt::format(", N = {}", number(*in.particle.count)) : "",
                     number(n.response_time));
  out += fmt::format("  fluid      rho_f = {} kg/m^3, nu = {} m^2/s ({}); g = {} m/s^2\n",
                     number(in.fluid.density), number(in.fluid.kinematic_viscosity),
                     in.fluid.is_gas ? "gas" : "liquid", number(in.gravity));
  out += fmt::format("  flow       U = {} m/s, L = {} m, T = {} s ({})\n", number(in.flow.velocity),
                     number(in.flow.length), number(in.flow.time),
                     in.flow.source.empty() ? "given" : in.flow.source);
  out += fmt::format("  slip       W = {} m/s ({}); flow-driven {}, settling {} m/s\n",
                     number(n.slip.used), n.slip.source, number(n.slip.flow_driven),
                     number(n.slip.settling));
}

// Words of `text` on lines of at most `width` columns, the first prefixed by `lead`.
void append_wrapped(std::string& out, std::string_view lead, std::string_view text,
                    std::size_t width = 98) {
  std::string line(lead);
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(' ', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view word = text.substr(start, end - start);
    if (line.size() > lead.size() && line.size() + 1 + word.size() > width) {
      out += line + "\n";
      line = std::string(lead.size(), ' ');
    }
    if (line.size() > lead.size()) line += ' ';
    line += word;
    start = end + 1;
  }
  out += line + "\n";
}

void append_numbers(std::string& out, const Report& r) {
  const std::string lead = "numbers   ";
  std::string line = lead;
  for (const DimensionlessNumber& d : r.numbers) {
    if (d.symbol == "Fr" || d.symbol == "St_Omega") continue;  // in the JSON only
    const std::string item = fmt::format("{} {}", d.symbol, number(d.value));
    if (line.size() > lead.size() && line.size() + 2 + item.size() > 98) {
      out += line + "\n";
      line = std::string(lead.size(), ' ');
    }
    if (line.size() > lead.size()) line += "  ";
    line += item;
  }
  out += line + "\n";
}

void append_criteria(std::string& out, const Report& r) {
  out += fmt::format("{:<29}{:>9} {:>8}  {:<8}{:>9}  {}\n", "conditions", "value", "limit",
                     "status", "error", "source");
  for (const Criterion& c : r.criteria) {
    const std::string source =
        c.table.starts_with("Table") ? fmt::format("{}, {}", c.table, c.source) : c.source;
    out += fmt::format("  {:<27}{:>9} {:>8}  {:<8}{:>9}  {}\n", c.condition, number(c.value),
                       number(c.limit), status_text(c.status), number(c.error), source);
  }
}

void append_forces(std::string& out, const Report& r) {
  std::size_t model_width = 6;
  for (const ForceVerdict& v : r.verdicts) {
    model_width = std::max(model_width, (v.enabled ? v.model.size() : 3) + 1);
  }
  out += fmt::format("{:<25}{:<{}}{:>8}{:>9}  verdict (sizes: Table 2.4, {})\n", "forces", "case",
                     model_width, "/F_D", "/F_max", r.numbers_used.sizes.source);
  for (const ForceVerdict& v : r.verdicts) {
    std::string line = fmt::format("  {:<5} {:<17}{:<{}}{:>8}{:>9}  {}", force_symbol(v.force),
                                   force_label(v.force), v.enabled ? v.model : "off", model_width,
                                   number(v.size_vs_drag), number(v.size), verdict_text(v.verdict));
    if (!v.advice.empty()) {
      // The advice on the same line if it fits in 110 columns, else on the next one.
      if (line.size() + 2 + v.advice.size() > 110) {
        line += '\n';
        line.append(44 + model_width, ' ');  // under the verdict column
      } else {
        line += "; ";
      }
      line += v.advice;
    }
    out += line + "\n";
  }
}

// The MRE's own conditions (Eq. 2.7–2.9, 2.13) with Kn and α_p: which fail, or which are unknown.
std::string describe_mre(const Report& r) {
  std::string failing, unknown;
  for (const Criterion& c : r.criteria) {
    switch (c.id) {
      case CriterionId::radius_ratio:
      case CriterionId::local_reynolds:
      case CriterionId::particle_reynolds:
      case CriterionId::unsteady_reynolds:
      case CriterionId::knudsen:
      case CriterionId::solid_fraction:
        if (c.status == Status::fails) failing += (failing.empty() ? "" : ", ") + c.symbol;
        if (c.status == Status::unknown) unknown += (unknown.empty() ? "" : ", ") + c.symbol;
        break;
      default:
        break;
    }
  }
  if (r.mre_validity == Status::fails) return "OUTSIDE its validity (fails: " + failing + ")";
  if (r.mre_validity == Status::unknown) return "no condition fails; unknown: " + unknown;
  return "within its validity (Eq. 2.7-2.9, 2.13, Kn, alpha_p)";
}

}  // namespace

std::string render_text(const Report& r) {
  std::string out = "Applicability of the Maxey-Riley equation (Casas 2019, Chapter 2)";
  if (!r.input.label.empty()) out += ": " + r.input.label;
  out += "\n";
  append_inputs(out, r);
  append_numbers(out, r);
  out += fmt::format("regime    {}: {}\n", regime_label(r.regime), r.regime_reason);
  out += fmt::format("MRE       {}\n", describe_mre(r));
  append_criteria(out, r);
  append_forces(out, r);
  for (const std::string& note : r.notes) append_wrapped(out, "note: ", note);
  return out;
}

}  // namespace riley::validity
