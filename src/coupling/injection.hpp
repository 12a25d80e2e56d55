#pragma once
// Injection of particles through a named boundary of the mesh (thesis §4.6: "the particles are
// introduced in the domain through an inlet surface, a flat triangular mesh whose nodes are the
// inception locations", Fig. 4.10, with a gap between the outermost injection points and the
// wall so that no particle starts indented in the wall).
//
// An injection releases particles at times t_0, t_0 + Δt_inj, … < t_end, each time
//   grid    at the points of a square grid of given spacing in the (flat) inlet, centred on the
//           inlet's centroid, that are at least `wall_gap` from the inlet's rim, or
//   random  at rate × Δt_inj points (the fractional part carried to the next injection), uniform
//           over the inlet's area, at least `wall_gap` from its rim.
// Each point is moved into the domain along the inlet's inward normal by the particle's radius,
// so that the sphere starts inside. Radii are constant or drawn per particle from a size
// distribution; the initial velocity is the fluid's (default) or given.
// Each injection time is one particles::Release (one cohort of the integrator).
#include "core/named_choice.hpp"
#include <cstdint>
#include <string>
#include <vector>

#include "coupling/mesh_boundaries.hpp"
#include "mesh/point_locator.hpp"
#include "particles/mre_integrator.hpp"

namespace riley::coupling {

enum class InjectionPattern { grid, random };
enum class SizeDistribution {
  constant,  // every particle `radius`
  uniform,   // uniform in [min_radius, max_radius]
  lognormal  // ln a normal: median `radius`, geometric standard deviation `geometric_std` (> 1)
};

inline constexpr core::NamedChoices<InjectionPattern, 2> injection_patterns{
    "injection pattern", {"grid", "random"}};
inline constexpr core::NamedChoices<SizeDistribution, 3> size_distributions{
    "size distribution", {"constant", "uniform", "lognormal"}};
inline std::string_view to_string(InjectionPattern pattern) {
  return injection_patterns.name(pattern);
}
inline std::string_view to_string(SizeDistribution distribution) {
  return size_distributions.name(distribution);
}

struct SizeSpec {
  SizeDistribution distribution = SizeDistribution::constant;
  double radius = 1e-3;      // constant; lognormal: the median (m)
  double min_radius = 0;     // uniform (m)
  double max_radius = 0;     // uniform (m)
  double geometric_std = 1;  // lognormal (−)
};

struct InjectionSpec {
  std::string boundary;  // a boundary of the mesh (its role must be inlet)
  std::string where;     // for messages (the case-file key)
  InjectionPattern pattern = InjectionPattern::grid;
  double spacing = 0;   // grid: distance between neighbouring points (m)
  double rate = 0;      // random: particles per second (1/s)
  double wall_gap = 0;  // least distance of a point from the inlet's rim (m)
  double start_time = 0;
  double end_time = 0;  // no injection at or after this time (s)
  double interval = 0;  // Δt_inj between injections (s); one injection if ≥ end − start
  SizeSpec size;
  double density = 1000;  // ρ_p (kg/m³)
  bool velocity_of_fluid = true;
  Vec3 velocity = Vec3::Zero();  // m/s, when not the fluid's
  std::uint64_t seed = 1;        // random pattern and size distributions
};

// The releases of one injection. Throws core::InputError (at spec.where) when the boundary is
// not an inlet of `boundaries`, is not flat (grid pattern), or leaves no point at the wall gap.
std::vector<particles::Release> make_injection(const MeshBoundaries& boundaries,
                                               const InjectionSpec& spec);

// Throws core::InputError (at `where`) naming the first release point that is outside the mesh.
void check_release_points(const mesh::PointLocator& locator,
                          const std::vector<particles::Release>& releases,
                          const std::string& where);

}  // namespace riley::coupling
