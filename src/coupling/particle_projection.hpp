#pragma once
// Backward coupling, thesis §4.8.4: the particles' volume and the force they exert on the fluid,
// projected onto the nodes of the fluid mesh as P1 fields
//
//   α_p,h(x) = Σ_a α_p^a N^a(x),    s_h(x) = Σ_a s^a N^a(x),
//
// with, for every particle i, nodal weights w_ia ≥ 0 normalized so that Σ_a w_ia m_a = 1, where
// m_a = ∫ N^a dΩ = |Ω_a| / (d + 1) (the lumped nodal volume, |Ω_a| the volume of the elements
// around node a):
//
//   α_p^a = Σ_i V_p^i w_ia,    s^a = Σ_i F^i w_ia,    K^a = Σ_i K^i w_ia,
//
// K^i the particle's drag per unit slip, |F_D| = K^i |u − v| (kg/s): K^a is the drag coefficient
// per unit volume of the fluid's stabilization (fem::FluidSolver::set_drag_coefficient).
//
// Then ∫ α_p,h dΩ = Σ_a α_p^a m_a = Σ_i V_p^i exactly (Eq. 4.153), and ∫ s_h dΩ = Σ_i F^i: the
// fluid receives exactly the force the particles exert on it (Newton's third law on average).
// The two methods differ in the weights:
//
//   linear  the host element's shape functions, w_ia = N^a(x_i) / m_a (Eq. 4.147, where
//           4 / |Ω_b| = 1 / m_b in 3D; conservation: Eq. 4.148). Cheap and local; the fields jump
//           when a particle crosses into an element of another size, and a particle larger than
//           its element puts its whole volume on that element's nodes (α_p can exceed 1).
//   filter  the normalized polynomial filter of radius R (Eqs. 4.149–4.154, with the time filter
//           of Eq. 4.151: the current state): w_ia = g(|x_a − x_i|) / Σ_b g(|x_b − x_i|) m_b over
//           the nodes within R, with the bump g(r) = (R² − r²)² (r² + 2R²) for r < R (NOTES.md;
//           its constant cancels in the normalization). R is set in the case, independently of
//           the element size; the fields converge as h → 0 at fixed R.
//
// Walls and open boundaries: only nodes of the mesh receive weight and the weights are
// normalized over them, so a particle near a wall or an outlet keeps its whole volume and force
// in the domain (nothing is lost at a boundary). The filter also weighs, for a particle within
// R of the boundary, the nodes near its mirror images across the boundary planes within R
// (two walls: three images, a corner: seven): the part of its sphere the wall cuts off comes
// back mirrored, so a uniform suspension gives a uniform α_p up to a flat wall (without the
// images: lower at the wall, higher within R of it — and the sideways density difference
// drives a spurious circulation; docs/verification/coupling.md). Nodes are
// found by straight-line distance: across a thin solid part of a non-convex domain a particle
// would also weigh the nodes on the other side — keep R below the thickness of such parts.
// A particle whose filter sphere holds no node (R below the local node spacing) falls back to
// the linear weights of its host element (counted in ProjectionReport::linear_fallbacks).
//
// Particles that are not in the mesh (retired, outside) are not projected. The sums are done in
// a fixed order (per thread, then thread by thread): the result does not depend on timing.
// project() visits the particles sorted (linear: by host element; filter: by place), in an
// order that depends on the particles only; each thread sums a fixed share of that order into
// its own nodal sums, which are then added node by node in thread order. The same particles
// and thread count give the same fields, bit for bit; other thread counts, the same to
// rounding.
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "core/named_choice.hpp"
#include "coupling/boundary_planes.hpp"
#include "mesh/mesh.hpp"

namespace riley::coupling {

enum class ProjectionMethod { linear, filter };
inline constexpr core::NamedChoices<ProjectionMethod, 2> projection_methods{"projection",
                                                                            {"linear", "filter"}};

struct ProjectionSettings {
  ProjectionMethod method = ProjectionMethod::linear;
  double filter_radius = 0;  // R (m), filter only
  // Filter: a particle within R of the boundary also weighs the nodes near its mirror images
  // across the boundary planes within R (coupling/boundary_planes.hpp). Off: the weights of the
  // nodes within R of the particle alone, normalized (the total is kept either way).
  bool mirror_at_boundaries = true;
};

// The particles to project: structure of arrays, one entry per particle. Particles with
// host < 0 are skipped.
struct ProjectedParticles {
  std::span<const double> x, y, z;     // position (m)
  std::span<const double> volume;      // V_p (m³)
  std::span<const double> fx, fy, fz;  // force on the fluid (N); empty: volume only
  std::span<const mesh::Index> host;   // host element
  std::span<const double> drag_rate;   // K (kg/s), with the force; empty: none
};

struct ProjectionReport {
  std::size_t projected = 0;            // particles projected
  std::size_t linear_fallbacks = 0;     // filter: particles with no node within R
  double total_volume = 0;              // Σ V_p of the projected particles (m³)
  std::array<double, 3> total_force{};  // Σ F (N)
  double total_drag_rate = 0;           // Σ K (kg/s)
};

// Nodal fields of one projection.
struct NodalProjection {
  std::vector<double> solid_fraction;  // α_p^a (1 per node)
  std::vector<double> force_density;   // s^a (N/m³, 3 per node; empty when no force projected)
  std::vector<double> drag_coefficient;  // K^a (kg/(m³ s), 1 per node; with the force; 0
                                         // without drag rates)
};

class ParticleProjection {
 public:
  // The mesh must outlive the projection; core::InputError if the filter radius is not > 0.
  ParticleProjection(const mesh::Mesh& mesh, const ProjectionSettings& settings);
  ~ParticleProjection();
  ParticleProjection(const ParticleProjection&) = delete;
  ParticleProjection& operator=(const ParticleProjection&) = delete;

  const ProjectionSettings& settings() const { return settings_; }
  // m_a = ∫ N^a dΩ (m³ in 3D, m² in 2D).
  std::span<const double> nodal_volumes() const { return nodal_volumes_; }

  // Projects the particles; `out` is resized to the mesh.
  ProjectionReport project(const ProjectedParticles& particles, NodalProjection& out) const;

  // The weights w_ia of one particle at `position` in element `host`, appended to `nodes` and
  // `weights` (cleared first). Σ weights·m = 1.
  void weights(const Vec3& position, mesh::Index host, std::vector<mesh::Index>& nodes,
               std::vector<double>& weights) const;

  std::size_t memory_bytes() const;

 private:
  // A uniform grid over the nodes' bounding box: `cells` per direction of sides `side`, cell
  // index x fastest.
  struct Grid {
    Vec3 lower = Vec3::Zero();
    Vec3 side = Vec3::Ones(), inverse = Vec3::Ones();  // inverse = 1 / side
    std::array<int, 3> cells{1, 1, 1};
    int coordinate(double x, int k) const;  // clamped to [0, cells[k])
    std::size_t cell_of(double x, double y, double z) const;
    std::size_t count() const;
  };
  // The candidate nodes of the filter for one point: rows of cells, each a range of slots
  // (positions in the cell-sorted node arrays) scanned kLanes slots at a time, with g per
  // scanned slot (0 beyond R and past the row's end).
  struct Hits {
    std::vector<std::array<std::size_t, 3>> rows;  // first slot, end slot, offset in g
    std::vector<double> g;
    std::size_t row_count = 0;
    // Per row while they are found: R² − the distance² to the row, the index of its first
    // cell, the first and last cell across the chord.
    std::vector<double> remainder;
    std::vector<std::size_t> row_cell;
    std::vector<int> low, high;
  };
  // What one thread of project() keeps between calls. `sums` is α_p, then s (3) and K when
  // forces are projected, per slot: filter, by blocks of kLanes slots (α_p of the block's
  // slots, then s_x, s_y, s_z, K); linear, 1 or kSums per node (the slot is the node). It
  // is all zero outside project(): each call adds into the slots
  // [first_slot, end_slot) only and the reduction zeroes them again. (A cache line of its own:
  // no false sharing between the threads.)
  struct alignas(64) ThreadScratch {
    std::vector<double> storage;
    double* sums = nullptr;  // in storage, 64-byte aligned
    Hits hits;
    std::array<Hits, 7> image_hits;  // of the mirror images (up to 2³ − 1 at a corner)
    std::size_t first_slot = 0, end_slot = 0;
    ProjectionReport report;
    // The sort: this thread's count of its particles per key, then where the next goes.
    std::vector<std::uint32_t> histogram;
    std::size_t key_total = 0;  // particles with this thread's range of keys
  };
  static constexpr std::size_t kLanes = 8;  // the filter's slots are scanned 8 at a time
  static constexpr std::size_t kSums = 5;   // α_p, s (3), K: the sums per slot

  // The host element's clamped, renormalized shape functions at `position` (local order).
  void shape_values(const Vec3& position, mesh::Index host, std::array<double, 4>& N) const;
  // Filter: the candidate nodes of `position` into `hits`; returns the normalization
  // Σ_b g_b m_b (0: no node within R). `first`/`end` are widened to the slots scanned.
  double filter_hits(const Vec3& position, Hits& hits, std::size_t& first, std::size_t& end) const;
  // Filter: the hits of `position` and of its mirror images across the boundary planes within R
  // (`hits` first, then image_hits[0, images)); returns Σ over all of them of Σ_b g_b m_b.
  double filter_hits_with_images(const Vec3& position, Hits& hits, std::array<Hits, 7>& image_hits,
                                 int& images, std::size_t& first, std::size_t& end) const;
  // The sort key of a particle (see sort_grid_).
  std::uint32_t sort_key(const ProjectedParticles& particles, std::size_t p) const;

  const mesh::Mesh& mesh_;
  ProjectionSettings settings_;
  std::vector<double> nodal_volumes_;
  // The order in which project() visits the particles (a stable counting sort by key, the
  // same for any number of threads): linear, by host element in groups of kElementGroup (the
  // element's data, most of what a particle reads, then streams in the mesh's order, and
  // neighbours share nodes); filter, by cell of `sort_grid_` (~8 nodes per cell: neighbouring
  // particles, one after the other, share nodes in cache).
  static constexpr std::size_t kElementGroup = 4;
  static constexpr std::size_t kPrefetch = 16;  // linear: particles ahead (measured: 8-16)
  Grid sort_grid_;
  std::size_t sort_keys_ = 1;
  // Filter: the nodes binned on `search_grid_` (cells of R/8 along x, R across), sorted by
  // cell: the slots of cell c are [cell_start_[c], cell_start_[c + 1]); per slot the node's
  // coordinates and m (64-byte aligned blocks: a row of cells streams through memory) and its
  // index. There are slot_count_ ≥ nodes + kLanes slots, a multiple of kLanes (the padding:
  // far away, m = 0).
  Grid search_grid_;
  std::unique_ptr<BoundaryPlanes> planes_;  // filter with mirror_at_boundaries
  double search_margin_ = 0;                // added to R when choosing cells (rounding)
  std::size_t slot_count_ = 0;
  std::vector<mesh::Index> cell_start_;
  std::vector<double> slot_storage_;
  // In slot_storage_: blocks of kLanes slots (the first a multiple of kLanes), each x, y, z and
  // m of its slots in turn (kLanes values each).
  const double* slot_data_ = nullptr;
  std::vector<mesh::Index> slot_node_;  // slot -> node
  std::vector<mesh::Index> node_slot_;  // node -> slot
  // Scratch of project(), kept: no allocation per step.
  mutable std::vector<ThreadScratch> scratch_;
  mutable std::vector<std::uint32_t> particle_key_;  // per particle (skipped: host < 0)
  mutable std::vector<std::uint32_t> order_;         // the particles in order
  // The projected particles in that order: x, y, z, V, and F when projected; host.
  mutable std::array<std::vector<double>, 8> sorted_;
  mutable std::vector<mesh::Index> sorted_host_;
};

// The largest ratio of a particle's diameter to its host element's size h_e among `particles`
// (for the warning that a linear projection puts a large particle's volume on a small element).
double largest_diameter_to_element_size(const mesh::Mesh& mesh, std::span<const double> radius,
                                        std::span<const mesh::Index> host);

}  // namespace riley::coupling
