#pragma once
// The steady drag laws by name (forces.drag = "schiller_naumann"): the registry, one line per
// law (each law is a file of particles/forces/drag/, which documents how to add one). Every law
// takes the diameter-based Re_d = 2 a |u − v| / ν and gives f(Re_d) = C_D Re_d / 24.
#include "core/model_registry.hpp"
#include "particles/forces/drag/chien.hpp"
#include "particles/forces/drag/drag_law.hpp"
#include "particles/forces/drag/ganser.hpp"
#include "particles/forces/drag/haider_levenspiel.hpp"
#include "particles/forces/drag/schiller_naumann.hpp"
#include "particles/forces/drag/stokes.hpp"

namespace riley::particles {

using DragLaws = core::ModelList<StokesDrag,  // the default
                                 SchillerNaumannDrag, HaiderLevenspielDrag, GanserDrag, ChienDrag>;
using DragLaw = core::ModelId<DragLaws>;

inline DragLaw drag_law_named(std::string_view name, std::string_view where = "") {
  return DragLaw::named(name, "drag law", where);
}
inline const DragLawInfo& drag_law_info(DragLaw law) {
  return law.visit([](auto model) -> const DragLawInfo& { return decltype(model)::info; });
}

struct DragModel {
  DragLaw law;
  ParticleShape shape;
};

// f(Re_d) of the chosen law.
inline double drag_correction(const DragModel& model, double re_d) {
  return model.law.visit([&](auto law) { return decltype(law)::correction(re_d, model.shape); });
}

// f(Re_d) of `law` for an isometric particle of sphericity ψ (d_n = d_v; a sphere by default).
inline double drag_correction(DragLaw law, double re_d, double sphericity = 1.0) {
  return drag_correction(DragModel{law, ParticleShape{sphericity, 1.0}}, re_d);
}

// C_D(Re_d) = 24 f(Re_d) / Re_d (Re_d > 0).
inline double drag_coefficient(const DragModel& model, double re_d) {
  return 24.0 * drag_correction(model, re_d) / re_d;
}

}  // namespace riley::particles
