#pragma once
// The applicability report of a case (thesis Chapter 2): the dimensionless numbers, whether each
// condition of Tables 2.2–2.3 (and of Eq. 2.7–2.9, 2.13) holds, the regime and the relative sizes
// of the forces (Tables 2.4–2.5), and a verdict per force.
//
//   validity::Report r = validity::assess(input);
//   std::fputs(validity::render_text(r).c_str(), stderr);   // one screen
//   std::string json = validity::render_json(r);              // machine-readable
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "validity/case_numbers.hpp"
#include "validity/force_scaling.hpp"
#include "validity/input.hpp"

namespace riley::validity {

enum class Status { holds, fails, unknown, not_applicable };
std::string_view status_name(Status status);  // "holds", "fails", "unknown", "not_applicable"

struct DimensionlessNumber {
  std::string symbol;           // "Re_p"
  std::string name;             // "particle Reynolds number"
  std::optional<double> value;  // absent when the case does not tell
  std::string definition;       // "a W/nu"
  std::string source;           // "Eq. (2.5)"
};

enum class CriterionId {
  radius_ratio,       // a/L ≪ 1, Eq. (2.9)
  local_reynolds,     // (a/L)(aU/ν) ≪ 1, Eq. (2.7)
  particle_reynolds,  // Re_p ≪ 1, Eq. (2.8), Table 2.2
  unsteady_reynolds,  // Re_p² ≪ 9/(2ρ+1), Eq. (2.13)
  shear_reynolds,     // Re_s ≪ 1, Table 2.2
  rotation_reynolds,  // Re_Ω ≪ 1, Table 2.2
  nonsphericity,      // ε_p ≪ 1, Table 2.2
  knudsen,            // Kn ≪ 1, Table 2.2
  brownian_drift,     // Sc row of Table 2.2: δ(T)/δ_f(T) ≪ 1
  brownian_settling,  // Pe_g ≫ 1, Table 2.2
  solid_fraction,     // α_p ≪ 1/S, Table 2.3
  collisions,         // St_coll ≪ 1, Table 2.3
};
std::string_view criterion_key(CriterionId id);  // "radius_ratio", ...

struct Criterion {
  CriterionId id = CriterionId::radius_ratio;
  std::string table;            // "Table 2.2", or "Eq. (2.7)-(2.9)" for the MRE's own conditions
  std::string condition;        // "Re_p < 0.01"
  std::string symbol;           // left-hand side, "Re_p"
  std::optional<double> value;  // left-hand side
  double limit = 0;             // right-hand side
  bool below = true;            // holds when value < limit (false: value > limit)
  Status status = Status::unknown;
  std::optional<double> error;  // the thesis's error measure for this case
  std::string error_measure;    // "E(F_D) ~ 3/8 Re_p"
  std::string effect;           // "onset of inertial effects on drag"
  std::string source;           // "Eq. (2.8), (2.11)"
  std::string note;             // why unknown or not applicable, or a caveat
};

enum class Importance { needed, negligible };
enum class Verdict { needed, negligible, outside_validity };
std::string_view importance_name(Importance importance);  // "needed", "negligible"
std::string_view verdict_name(Verdict verdict);  // "needed", "negligible", "outside_validity"
std::string_view verdict_text(Verdict verdict);  // "needed", "negligible",
                                                 // "outside the model's validity"

// The verdict on one force: negligible if its estimated size is below 1 % of the dominant force;
// otherwise outside the model's validity if a condition its model relies on fails; needed else.
struct ForceVerdict {
  Force force = Force::drag;
  bool enabled = false;
  std::string model;        // the case's law ("stokes", "basset", "saffman", ...) or "none"
  double size = 0;          // estimated size relative to the dominant force
  double size_vs_drag = 0;  // relative to drag (Table 2.4 normalization; may be +inf)
  Importance importance = Importance::needed;
  Status validity = Status::holds;  // of the conditions behind the model (or the omission)
  std::vector<std::string> failed;  // the conditions that fail, e.g. "Re_p < 0.01 (Eq. 2.8)"
  Verdict verdict = Verdict::needed;
  std::string source;  // where the size comes from
  std::string advice;  // what to do about it, empty when the case is consistent
};

struct Report {
  Input input;
  CaseNumbers numbers_used;  // every intermediate quantity
  std::vector<DimensionlessNumber> numbers;
  std::vector<Criterion> criteria;
  Regime regime = Regime::tracer;
  std::string regime_reason;
  std::vector<ForceVerdict> verdicts;
  Status mre_validity = Status::holds;  // the MRE's own conditions (Eq. 2.7–2.9, 2.13), Kn, α_p
  std::vector<std::string> notes;

  const Criterion& criterion(CriterionId id) const;  // every id is present
  const ForceVerdict& verdict(Force force) const;    // every force is present
};

// Throws core::InputError on invalid input (see validate()).
Report assess(const Input& input);

// One screen of text (about 30 lines of at most 100 columns), UTF-8.
std::string render_text(const Report& report);
// A JSON object; numbers that are unknown or infinite are null.
std::string render_json(const Report& report);
// Several reports (one per particle kind) as {"reports": [...]}.
std::string render_json(const std::vector<Report>& reports);

}  // namespace riley::validity
