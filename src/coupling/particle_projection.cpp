#include "coupling/particle_projection.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace riley::coupling {

namespace {

// `size` doubles in `storage`, from its first 64-byte boundary (storage is grown, with zeros,
// as needed).
double* aligned(std::vector<double>& storage, std::size_t size) {
  constexpr std::size_t line = 64 / sizeof(double);
  if (storage.size() < size + line) storage.resize(size + line, 0.0);
  const auto address = reinterpret_cast<std::uintptr_t>(storage.data());
  return storage.data() + (64 - address % 64) % 64 / sizeof(double);
}

// The bump of the filter, g(r) = (R² − r²)² (r² + 2R²) for r < R, from r² (NOTES.md).
// In q = r²/R², (1 − q)²(q + 2) = g / R⁶: the constant cancels in the normalization, and the
// values stay O(1) for any R (R⁶ overflows for R > 1e51 m).
inline double bump(double r2, double inverse_R2) {
  const double q = r2 * inverse_R2;
  const double d = 1.0 - q;
  return d * d * (q + 2.0);
}

}  // namespace

// ---- Grid ------------------------------------------------------------------------------------

int ParticleProjection::Grid::coordinate(double x, int k) const {
  // (Without branches; NaN gives 0.)
  const double c = std::floor((x - lower[k]) * inverse[k]);
  return static_cast<int>(std::min(static_cast<double>(cells[k] - 1), std::max(0.0, c)));
}

std::size_t ParticleProjection::Grid::cell_of(double x, double y, double z) const {
  return (static_cast<std::size_t>(coordinate(z, 2)) * static_cast<std::size_t>(cells[1]) +
          static_cast<std::size_t>(coordinate(y, 1))) *
             static_cast<std::size_t>(cells[0]) +
         static_cast<std::size_t>(coordinate(x, 0));
}

std::size_t ParticleProjection::Grid::count() const {
  return static_cast<std::size_t>(cells[0]) * static_cast<std::size_t>(cells[1]) *
         static_cast<std::size_t>(cells[2]);
}

// ---- construction ------------------------------------------------------------------------------

ParticleProjection::ParticleProjection(const mesh::Mesh& mesh, const ProjectionSettings& settings)
    : mesh_(mesh), settings_(settings) {
  // m_a = |Ω_a| / (d + 1): ∫ N^a over an element is |e| / (d + 1).
  nodal_volumes_ = mesh::nodal_volumes(mesh);
  const double per_node = 1.0 / mesh.nodes_per_element();
  for (double& m : nodal_volumes_) m *= per_node;
  const bool filter = settings.method == ProjectionMethod::filter;
  const double R = settings.filter_radius;
  if (filter && (!(R > 0) || !std::isfinite(R))) {
    throw core::InputError("coupling.filter_radius",
                           fmt::format("the filter radius must be > 0 m (got {})", R));
  }
  const mesh::Index node_count = mesh.node_count();
  if (!filter) {
    sort_keys_ = std::max<std::size_t>(
        1, (static_cast<std::size_t>(mesh.element_count()) + kElementGroup - 1) / kElementGroup);
    return;
  }
  if (node_count == 0) return;

  Vec3 lower = mesh.node(0), upper = mesh.node(0);
  for (mesh::Index n = 1; n < node_count; ++n) {
    lower = lower.cwiseMin(mesh.node(n));
    upper = upper.cwiseMax(mesh.node(n));
  }
  // R beyond the mesh's diagonal spreads every particle over every node: never what a user
  // means (a unit mistake), and cost particles × nodes per projection.
  if (R > (upper - lower).norm()) {
    throw core::InputError(
        "coupling.filter_radius",
        fmt::format("the filter radius {} m is larger than the whole mesh (its bounding box's "
                    "diagonal is {:.4g} m): every particle would be spread over every node",
                    R, (upper - lower).norm()));
  }
  if (settings.mirror_at_boundaries) planes_ = std::make_unique<BoundaryPlanes>(mesh, R);
  const Vec3 extent = (upper - lower).cwiseMax(Vec3::Constant(1e-300));
  const int dims = mesh.dimension;
  // Cells of sides ≥ `side`: the sides grown until there are at most `max_cells`.
  auto make_grid = [&](Vec3 side, double max_cells) {
    auto cells_for = [&](const Vec3& size) {
      double count = 1;
      for (int k = 0; k < dims; ++k) count *= std::floor(extent[k] / size[k]) + 1;
      return count;
    };
    while (cells_for(side) > max_cells) side *= 1.25;
    Grid grid;
    grid.lower = lower;
    grid.side = side;
    grid.inverse = side.cwiseInverse();
    for (int k = 0; k < 3; ++k) {
      grid.cells[k] = k < dims ? static_cast<int>(std::floor(extent[k] / side[k])) + 1 : 1;
    }
    return grid;
  };

  // The particles' order: ~8 nodes per cell.
  {
    const double target = std::max(1.0, node_count / 8.0);
    double measure = 1, largest = 0;
    for (int k = 0; k < dims; ++k) {
      measure *= extent[k];
      largest = std::max(largest, extent[k]);
    }
    double side = std::pow(measure / target, 1.0 / dims);
    if (!(side > 0) || !std::isfinite(side)) side = largest;
    side = std::max(side, largest * 1e-6);
    sort_grid_ = make_grid(Vec3::Constant(side), target);
    sort_keys_ = sort_grid_.count();
  }

  // The filter's node search: cells of R/8 along x (a row of cells across the sphere is a
  // contiguous range of slots, cut to its chord: R/8 wastes little past the chord's ends) and
  // of R along y and z (~9 rows per particle: fewer, longer rows than with smaller cells,
  // measured faster, as were these sides against R/4, R/2 along x and R/2, 3R/4, 3R/2 across);
  // at most ~4 cells per node (a small R on a large mesh makes the cells larger, not more).
  search_grid_ = make_grid(Vec3(R / 8, R, R), 4.0 * node_count + 8.0);
  // The cells are chosen with R widened by this margin, so that the rounding of cell
  // coordinates cannot leave out a node within R; every node of those cells is then tested
  // with r² < R².
  search_margin_ = 1e-9 * R + 1e-13 * (lower.cwiseAbs().maxCoeff() + 3 * extent.maxCoeff() +
                                       search_grid_.side.maxCoeff());
  const std::size_t cell_count = search_grid_.count();
  std::vector<std::uint32_t> node_cell(static_cast<std::size_t>(node_count));
  cell_start_.assign(cell_count + 1, 0);
  for (mesh::Index n = 0; n < node_count; ++n) {
    const Vec3 x = mesh.node(n);
    node_cell[n] = static_cast<std::uint32_t>(search_grid_.cell_of(x.x(), x.y(), x.z()));
    ++cell_start_[node_cell[n] + 1];
  }
  for (std::size_t c = 0; c < cell_count; ++c) cell_start_[c + 1] += cell_start_[c];
  std::vector<mesh::Index> fill(cell_start_.begin(), cell_start_.end() - 1);
  slot_count_ = (static_cast<std::size_t>(node_count) + 2 * kLanes - 1) / kLanes * kLanes;
  slot_node_.resize(static_cast<std::size_t>(node_count));
  node_slot_.resize(static_cast<std::size_t>(node_count));
  double* x = aligned(slot_storage_, 4 * slot_count_);
  auto at = [](std::size_t slot, std::size_t c) {
    return slot / kLanes * 4 * kLanes + c * kLanes + slot % kLanes;
  };
  for (std::size_t slot = 0; slot < slot_count_; ++slot) {
    for (std::size_t c = 0; c < 3; ++c) x[at(slot, c)] = std::numeric_limits<double>::infinity();
    x[at(slot, 3)] = 0.0;
  }
  for (mesh::Index n = 0; n < node_count; ++n) {
    const mesh::Index slot = fill[node_cell[n]]++;
    slot_node_[slot] = n;
    node_slot_[n] = slot;
    x[at(slot, 0)] = mesh.coordinates[3 * n];
    x[at(slot, 1)] = mesh.coordinates[3 * n + 1];
    x[at(slot, 2)] = mesh.coordinates[3 * n + 2];
    x[at(slot, 3)] = nodal_volumes_[n];
  }
  slot_data_ = x;
}

ParticleProjection::~ParticleProjection() = default;

// ---- weights -----------------------------------------------------------------------------------

void ParticleProjection::shape_values(const Vec3& position, mesh::Index host,
                                      std::array<double, 4>& N) const {
  // N^a(x) = δ_a0 + ∇N^a · (x − x_0) on the host element; clamped to [0, 1] and renormalized,
  // so that a particle on the element's surface (within the locator's tolerance) gets no
  // negative weight and Σ_a N^a = 1 holds exactly.
  const int k = mesh_.nodes_per_element();
  const auto e = static_cast<std::size_t>(host);
  const mesh::Index* element = mesh_.elements.data() + static_cast<std::size_t>(k) * e;
  const double* x0 = mesh_.coordinates.data() + 3 * static_cast<std::size_t>(element[0]);
  const double* gradient = mesh_.shape_gradients.data() + 3 * static_cast<std::size_t>(k) * e;
  const double d0 = position.x() - x0[0], d1 = position.y() - x0[1], d2 = position.z() - x0[2];
  double sum = 0;
  N = {};
  for (int a = 0; a < k; ++a) {
    const double* g = gradient + 3 * a;
    const double value = (a == 0 ? 1.0 : 0.0) + (g[0] * d0 + g[1] * d1 + g[2] * d2);
    N[a] = std::clamp(value, 0.0, 1.0);
    sum += N[a];
  }
  for (int a = 0; a < k; ++a) N[a] = sum > 0 ? N[a] / sum : 1.0 / k;
}

double ParticleProjection::filter_hits(const Vec3& position, Hits& hits, std::size_t& first,
                                       std::size_t& end) const {
  const Grid& grid = search_grid_;
  const double R = settings_.filter_radius, R2 = R * R, inverse_R2 = 1.0 / R2;
  const double Rs = R + search_margin_, Rs2 = Rs * Rs;
  const double px = position.x(), py = position.y(), pz = position.z();
  // The distance from p to the slab of cells c along k (the first and last slabs reach out
  // to infinity: they hold the nodes clamped to the grid).
  auto slab_distance = [&](double p, int c, int k) {
    const double low = grid.lower[k] + c * grid.side[k], high = low + grid.side[k];
    double d = 0;
    if (c > 0) d = std::max(d, low - p);
    if (c < grid.cells[k] - 1) d = std::max(d, p - high);
    return d;
  };
  // The rows of cells (along x) near the sphere, each one contiguous range of slots cut to
  // the sphere's chord at the row's nearest point (empty when the row misses the sphere).
  // Which rows meet the sphere is as good as random: the rows are found without branches,
  // in three passes (the distances, then the chords kLanes rows at a time, then the slots).
  const int z0 = grid.coordinate(pz - Rs, 2), z1 = grid.coordinate(pz + Rs, 2);
  const int y0 = grid.coordinate(py - Rs, 1), y1 = grid.coordinate(py + Rs, 1);
  const auto ny = static_cast<std::size_t>(y1 - y0 + 1);
  const std::size_t rows = static_cast<std::size_t>(z1 - z0 + 1) * ny;
  const std::size_t padded = (rows + kLanes - 1) / kLanes * kLanes;
  if (hits.rows.size() < rows) hits.rows.resize(rows);
  if (hits.remainder.size() < padded + ny) {
    hits.remainder.resize(padded + ny);
    hits.row_cell.resize(padded);
    hits.low.resize(padded);
    hits.high.resize(padded);
  }
  double* remainder = hits.remainder.data();
  double* dy2 = remainder + padded;
  for (int cy = y0; cy <= y1; ++cy) {
    const double dy = slab_distance(py, cy, 1);
    dy2[cy - y0] = dy * dy;
  }
  std::size_t row_index = 0;
  for (int cz = z0; cz <= z1; ++cz) {
    const double dz = slab_distance(pz, cz, 2);
    const double rz = Rs2 - dz * dz;
    const std::size_t base = static_cast<std::size_t>(cz) * static_cast<std::size_t>(grid.cells[1]);
    for (std::size_t iy = 0; iy < ny; ++iy, ++row_index) {
      remainder[row_index] = rz - dy2[iy];
      hits.row_cell[row_index] =
          (base + static_cast<std::size_t>(y0) + iy) * static_cast<std::size_t>(grid.cells[0]);
    }
  }
  for (; row_index < padded; ++row_index) remainder[row_index] = 0;
  {
    const double lower = grid.lower[0], inverse = grid.inverse[0];
    const auto last_cell = static_cast<double>(grid.cells[0] - 1);
    int* low = hits.low.data();
    int* high = hits.high.data();
#pragma omp simd
    for (std::size_t j = 0; j < padded; ++j) {
      const double w = std::sqrt(std::max(remainder[j], 0.0));
      const double a = std::floor((px - w - lower) * inverse);
      const double b = std::floor((px + w - lower) * inverse);
      low[j] = static_cast<int>(std::min(last_cell, std::max(0.0, a)));
      high[j] = static_cast<int>(std::min(last_cell, std::max(0.0, b)));
    }
  }
  std::array<std::size_t, 3>* row_data = hits.rows.data();
  hits.row_count = rows;
  std::size_t scanned = 0;
  for (std::size_t j = 0; j < rows; ++j) {
    const std::size_t row = hits.row_cell[j];
    const auto b =
        static_cast<std::size_t>(cell_start_[row + static_cast<std::size_t>(hits.low[j])]);
    const auto last =
        static_cast<std::size_t>(cell_start_[row + static_cast<std::size_t>(hits.high[j]) + 1]);
    const std::size_t e = remainder[j] > 0 ? last : b;
    row_data[j] = {b, e, scanned};
    scanned += (e - b / kLanes * kLanes + kLanes - 1) / kLanes * kLanes;
  }
  if (hits.g.size() < scanned) hits.g.resize(std::max(scanned, 2 * hits.g.size()));
  // g per scanned slot (0 beyond R and past the row's end: the slots there belong to other
  // rows or to the padding) and Σ g m, kLanes slots at a time (the lanes summed apart, then
  // together in a fixed order).
  double sum[kLanes] = {};
  for (std::size_t r = 0; r < hits.row_count; ++r) {
    // Aligned blocks of kLanes slots from the one that holds b (the lanes before b or from e
    // on are not the row's).
    const auto [b, e, offset] = hits.rows[r];
    const std::size_t start = b / kLanes * kLanes;
    const std::size_t lanes = (e - start + kLanes - 1) / kLanes * kLanes;
    first = std::min(first, start);
    end = std::max(end, start + lanes);
    for (std::size_t block = 0; block < lanes; block += kLanes) {
      const std::size_t s = start + block;
      const double* x = slot_data_ + 4 * s;
      const double* y = x + kLanes;
      const double* z = y + kLanes;
      const double* m = z + kLanes;
      double* g = hits.g.data() + offset + block;
      const auto low = static_cast<double>(b) - static_cast<double>(s);
      const auto high = static_cast<double>(e) - static_cast<double>(s);
#pragma omp simd aligned(x, y, z, m : 64)
      for (std::size_t j = 0; j < kLanes; ++j) {
        const double dx = x[j] - px, dy = y[j] - py, dz = z[j] - pz;
        const double r2 = dx * dx + dy * dy + dz * dz;
        const auto lane = static_cast<double>(j);
        // R² − r² > 0 exactly when r² < R².
        const double value = lane >= low && lane < high && R2 - r2 > 0 ? bump(r2, inverse_R2) : 0.0;
        g[j] = value;
        sum[j] += value * m[j];
      }
    }
  }
  static_assert(kLanes == 8);
  return ((sum[0] + sum[1]) + (sum[2] + sum[3])) + ((sum[4] + sum[5]) + (sum[6] + sum[7]));
}

double ParticleProjection::filter_hits_with_images(const Vec3& position, Hits& hits,
                                                   std::array<Hits, 7>& image_hits, int& images,
                                                   std::size_t& first, std::size_t& end) const {
  double normalization = filter_hits(position, hits, first, end);
  images = 0;
  if (!planes_) return normalization;
  std::array<Plane, BoundaryPlanes::max_planes> planes;
  const int near = planes_->planes_near(position, planes);
  // Every combination of reflections across the planes near the particle (1, 3 or 7 images).
  std::array<Vec3, 8> points{position};
  int count = 1;
  for (int k = 0; k < near; ++k) {
    for (int j = 0, existing = count; j < existing; ++j)
      points[count++] = planes[k].reflect(points[j]);
  }
  for (int j = 1; j < count; ++j) {
    normalization += filter_hits(points[j], image_hits[images], first, end);
    ++images;
  }
  return normalization;
}

void ParticleProjection::weights(const Vec3& position, mesh::Index host,
                                 std::vector<mesh::Index>& nodes,
                                 std::vector<double>& weights) const {
  nodes.clear();
  weights.clear();
  if (settings_.method == ProjectionMethod::filter) {
    Hits hits;
    std::array<Hits, 7> image_hits;
    int images = 0;
    std::size_t first = 0, end = 0;
    const double normalization =
        filter_hits_with_images(position, hits, image_hits, images, first, end);
    if (normalization > 0) {
      // (node, g) of the particle and of its images, then summed per node.
      std::vector<std::pair<mesh::Index, double>> found;
      for (int j = -1; j < images; ++j) {
        const Hits& h = j < 0 ? hits : image_hits[static_cast<std::size_t>(j)];
        for (std::size_t r = 0; r < h.row_count; ++r) {
          const auto [b, e, offset] = h.rows[r];
          const std::size_t start = b / kLanes * kLanes;
          for (std::size_t slot = b; slot < e; ++slot) {
            const double g = h.g[offset + slot - start];
            if (g > 0) found.emplace_back(slot_node_[slot], g);
          }
        }
      }
      std::sort(found.begin(), found.end(),
                [](const auto& a, const auto& b) { return a.first < b.first; });
      for (std::size_t i = 0; i < found.size(); ++i) {
        if (i > 0 && found[i].first == found[i - 1].first) {
          weights.back() += found[i].second / normalization;
        } else {
          nodes.push_back(found[i].first);
          weights.push_back(found[i].second / normalization);
        }
      }
      return;
    }
  }
  std::array<double, 4> N;
  shape_values(position, host, N);
  const auto element = mesh_.element_nodes(host);
  for (int a = 0; a < mesh_.nodes_per_element(); ++a) {
    if (N[a] == 0) continue;
    nodes.push_back(element[a]);
    weights.push_back(N[a] / nodal_volumes_[element[a]]);
  }
}

// ---- projection --------------------------------------------------------------------------------

std::uint32_t ParticleProjection::sort_key(const ProjectedParticles& particles,
                                           std::size_t p) const {
  if (settings_.method == ProjectionMethod::filter) {
    return static_cast<std::uint32_t>(
        sort_grid_.cell_of(particles.x[p], particles.y[p], particles.z[p]));
  }
  return static_cast<std::uint32_t>(static_cast<std::size_t>(particles.host[p]) / kElementGroup);
}

ProjectionReport ParticleProjection::project(const ProjectedParticles& particles,
                                             NodalProjection& out) const {
  const std::size_t node_count = static_cast<std::size_t>(mesh_.node_count());
  const std::size_t count = particles.volume.size();
  const bool with_force = !particles.fx.empty();
  const bool with_rate = with_force && !particles.drag_rate.empty();
  const bool filter = settings_.method == ProjectionMethod::filter;
  // Where component c (α_p, then s and K when forces are projected) of a slot (the node for
  // linear, its cell-sorted position for the filter) is summed.
  const std::size_t stride = with_force ? kSums : 1;

  const std::size_t sums_size = filter ? kSums * slot_count_ : kSums * node_count;
  auto at = [&](std::size_t slot, std::size_t c) {
    return filter ? slot / kLanes * kSums * kLanes + c * kLanes + slot % kLanes
                  : slot * stride + c;
  };
  const int threads = count < 2048 ? 1 : omp_get_max_threads();
  if (scratch_.size() < static_cast<std::size_t>(threads)) {
    scratch_.resize(static_cast<std::size_t>(threads));
  }
  const std::size_t fields = with_force ? 8 : 4;
  for (std::size_t c = 0; c < fields; ++c) sorted_[c].resize(count);
  sorted_host_.resize(count);
  particle_key_.resize(count);
  order_.resize(count);
  out.solid_fraction.resize(node_count);
  if (with_force) {
    out.force_density.resize(3 * node_count);
    out.drag_coefficient.resize(node_count);
  } else {
    out.force_density.clear();
    out.drag_coefficient.clear();
  }
  const int k = mesh_.nodes_per_element();
  constexpr std::uint32_t skipped = std::numeric_limits<std::uint32_t>::max();
  const std::size_t keys = sort_keys_;
  int team = 1;
  std::size_t projected = 0;

#pragma omp parallel num_threads(threads)
  {
#pragma omp single
    team = omp_get_num_threads();
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const auto T = static_cast<std::size_t>(team);
    ThreadScratch& scratch = scratch_[t];

    // The stable counting sort, in parallel: each thread counts the keys of its share of the
    // particles; the start of each (key, thread) is the count of all (key', thread') before it
    // in key-then-thread order; each thread then moves its particles there, in order.
    std::vector<std::uint32_t>& histogram = scratch.histogram;
    histogram.assign(keys, 0);
    const std::size_t p0 = count * t / T, p1 = count * (t + 1) / T;
    for (std::size_t p = p0; p < p1; ++p) {
      const std::uint32_t key = particles.host[p] < 0 ? skipped : sort_key(particles, p);
      particle_key_[p] = key;
      if (key != skipped) ++histogram[key];
    }
#pragma omp barrier
    const std::size_t k0 = keys * t / T, k1 = keys * (t + 1) / T;
    std::size_t key_total = 0;
    for (std::size_t u = 0; u < T; ++u) {
      const std::uint32_t* h = scratch_[u].histogram.data();
      for (std::size_t key = k0; key < k1; ++key) key_total += h[key];
    }
    scratch.key_total = key_total;
#pragma omp barrier
    std::size_t next = 0, all = 0;
    for (std::size_t u = 0; u < T; ++u) {
      if (u < t) next += scratch_[u].key_total;
      all += scratch_[u].key_total;
    }
    for (std::size_t key = k0; key < k1; ++key) {
      for (std::size_t u = 0; u < T; ++u) {
        std::uint32_t& h = scratch_[u].histogram[key];
        const std::uint32_t n = h;
        h = static_cast<std::uint32_t>(next);
        next += n;
      }
    }
#pragma omp single
    projected = all;
    // (the barrier of single: every start is set)
    for (std::size_t p = p0; p < p1; ++p) {
      const std::uint32_t key = particle_key_[p];
      if (key != skipped) order_[histogram[key]++] = static_cast<std::uint32_t>(p);
    }
#pragma omp barrier
    // Static chunks of the ordered particles: thread t always sums the same particles in the
    // same order. Gathered first (independent loads), then read in sequence.
    const std::size_t begin_i = projected * t / T, end_i = projected * (t + 1) / T;
    for (std::size_t i = begin_i; i < end_i; ++i) {
      const std::uint32_t p = order_[i];
      sorted_[0][i] = particles.x[p];
      sorted_[1][i] = particles.y[p];
      sorted_[2][i] = particles.z[p];
      sorted_[3][i] = particles.volume[p];
      if (with_force) {
        sorted_[4][i] = particles.fx[p];
        sorted_[5][i] = particles.fy[p];
        sorted_[6][i] = particles.fz[p];
        sorted_[7][i] = with_rate ? particles.drag_rate[p] : 0.0;
      }
      sorted_host_[i] = particles.host[p];
    }

    scratch.sums = aligned(scratch.storage, sums_size);
    double* sums = scratch.sums;
    ProjectionReport report;  // (a local: written for every particle)
    std::size_t first = std::numeric_limits<std::size_t>::max(), end = 0;
    for (std::size_t i = begin_i; i < end_i; ++i) {
      const Vec3 x(sorted_[0][i], sorted_[1][i], sorted_[2][i]);
      const double volume = sorted_[3][i];
      ++report.projected;
      report.total_volume += volume;
      double f[4] = {0, 0, 0, 0};  // F, then K
      if (with_force) {
        f[0] = sorted_[4][i];
        f[1] = sorted_[5][i];
        f[2] = sorted_[6][i];
        f[3] = sorted_[7][i];
        for (int c = 0; c < 3; ++c) report.total_force[c] += f[c];
        report.total_drag_rate += f[3];
      }
      if (filter) {
        int images = 0;
        const double normalization =
            filter_hits_with_images(x, scratch.hits, scratch.image_hits, images, first, end);
        if (normalization > 0) {
          // w_ia = g_a / normalization; the slots scanned beyond R (or past a row) add 0.
          const double a = volume / normalization;
          const double b0 = f[0] / normalization, b1 = f[1] / normalization,
                       b2 = f[2] / normalization, b3 = f[3] / normalization;
          for (int image = -1; image < images; ++image) {
            const Hits& hits =
                image < 0 ? scratch.hits : scratch.image_hits[static_cast<std::size_t>(image)];
            for (std::size_t r = 0; r < hits.row_count; ++r) {
              const auto [b, e, offset] = hits.rows[r];
              const std::size_t start = b / kLanes * kLanes;
              const std::size_t lanes = (e - start + kLanes - 1) / kLanes * kLanes;
              const double* g = hits.g.data() + offset;
              for (std::size_t block = 0; block < lanes; block += kLanes) {
                double* alpha = sums + kSums * (start + block);
                const double* gb = g + block;
#pragma omp simd aligned(alpha : 64)
                for (std::size_t j = 0; j < kLanes; ++j) alpha[j] += a * gb[j];
                if (with_force) {
                  double* s0 = alpha + kLanes;
                  double* s1 = alpha + 2 * kLanes;
                  double* s2 = alpha + 3 * kLanes;
                  double* s3 = alpha + 4 * kLanes;
#pragma omp simd aligned(s0, s1, s2, s3 : 64)
                  for (std::size_t j = 0; j < kLanes; ++j) {
                    s0[j] += b0 * gb[j];
                    s1[j] += b1 * gb[j];
                    s2[j] += b2 * gb[j];
                    s3[j] += b3 * gb[j];
                  }
                }
              }
            }
          }
          continue;
        }
        ++report.linear_fallbacks;
      }
      const mesh::Index host = sorted_host_[i];
      if (!filter) {
        // Prefetched: the elements kPrefetch particles ahead (the data of an element is read
        // once: on a large mesh it is rarely in cache), the nodes of those kPrefetch / 2 ahead.
        constexpr std::size_t D = kPrefetch;
        if (i + D < end_i) {
          const auto e = static_cast<std::size_t>(sorted_host_[i + D]);
          const double* g = mesh_.shape_gradients.data() + 3 * static_cast<std::size_t>(k) * e;
          __builtin_prefetch(g);
          __builtin_prefetch(g + 3 * k - 1);
          __builtin_prefetch(mesh_.elements.data() + static_cast<std::size_t>(k) * e);
        }
        if (i + D / 2 < end_i) {
          const auto e = static_cast<std::size_t>(sorted_host_[i + D / 2]);
          const mesh::Index* nodes = mesh_.elements.data() + static_cast<std::size_t>(k) * e;
          __builtin_prefetch(mesh_.coordinates.data() + 3 * static_cast<std::size_t>(nodes[0]));
          for (int a = 0; a < k; ++a) {
            __builtin_prefetch(nodal_volumes_.data() + nodes[a]);
            __builtin_prefetch(sums + static_cast<std::size_t>(nodes[a]) * stride, 1);
          }
        }
      }
      std::array<double, 4> N;
      shape_values(x, host, N);
      const mesh::Index* element =
          mesh_.elements.data() + static_cast<std::size_t>(k) * static_cast<std::size_t>(host);
      for (int a = 0; a < k; ++a) {
        if (N[a] == 0) continue;
        const mesh::Index node = element[a];
        const double w = N[a] / nodal_volumes_[node];
        const auto slot = static_cast<std::size_t>(filter ? node_slot_[node] : node);
        first = std::min(first, slot);
        end = std::max(end, slot + 1);
        sums[at(slot, 0)] += volume * w;
        if (with_force) {
          for (std::size_t c = 0; c < 4; ++c) sums[at(slot, 1 + c)] += f[c] * w;
        }
      }
    }
    scratch.report = report;
    scratch.first_slot = first < end ? first : 0;
    scratch.end_slot = first < end ? end : 0;
#pragma omp barrier
    // Per slot, thread by thread in order (the same sums for the same thread count); a thread
    // adds only where it added something (elsewhere its sums are 0) and zeroes what it read.
    if (filter) {
      // By blocks of kLanes slots (kSums kLanes values in a row). The slots past the nodes, the
      // padding, only ever receive +0.
      const std::size_t blocks = (node_count + kLanes - 1) / kLanes;
#pragma omp for schedule(static)
      for (std::size_t block = 0; block < blocks; ++block) {
        const std::size_t s0 = block * kLanes;
        double value[kSums * kLanes] = {};
        for (std::size_t u = 0; u < T; ++u) {
          ThreadScratch& other = scratch_[u];
          if (s0 + kLanes <= other.first_slot || s0 >= other.end_slot) continue;
          double* v = other.sums + kSums * s0;
#pragma omp simd
          for (std::size_t j = 0; j < kSums * kLanes; ++j) {
            value[j] += v[j];
            v[j] = 0;
          }
        }
        const std::size_t n1 = std::min(kLanes, node_count - s0);
        for (std::size_t j = 0; j < n1; ++j) {
          const auto node = static_cast<std::size_t>(slot_node_[s0 + j]);
          out.solid_fraction[node] = value[j];
          if (with_force) {
            for (std::size_t c = 0; c < 3; ++c) {
              out.force_density[3 * node + c] = value[(1 + c) * kLanes + j];
            }
            out.drag_coefficient[node] = value[4 * kLanes + j];
          }
        }
      }
    } else {
#pragma omp for schedule(static)
      for (std::size_t node = 0; node < node_count; ++node) {
        double value[kSums] = {};
        for (std::size_t u = 0; u < T; ++u) {
          ThreadScratch& other = scratch_[u];
          if (node < other.first_slot || node >= other.end_slot) continue;
          double* v = other.sums + node * stride;
          for (std::size_t c = 0; c < stride; ++c) {
            value[c] += v[c];
            v[c] = 0;
          }
        }
        out.solid_fraction[node] = value[0];
        if (with_force) {
          for (std::size_t c = 0; c < 3; ++c) out.force_density[3 * node + c] = value[1 + c];
          out.drag_coefficient[node] = value[4];
        }
      }
    }
  }

  ProjectionReport total;
  for (int t = 0; t < team; ++t) {
    const ProjectionReport& r = scratch_[static_cast<std::size_t>(t)].report;
    total.projected += r.projected;
    total.linear_fallbacks += r.linear_fallbacks;
    total.total_volume += r.total_volume;
    for (int c = 0; c < 3; ++c) total.total_force[c] += r.total_force[c];
    total.total_drag_rate += r.total_drag_rate;
  }
  return total;
}

std::size_t ParticleProjection::memory_bytes() const {
  std::size_t bytes = 0;
  for (const ThreadScratch& s : scratch_) {
    bytes += (s.storage.capacity() + s.hits.g.capacity() + s.hits.remainder.capacity()) *
                 sizeof(double) +
             s.hits.rows.capacity() * sizeof(s.hits.rows[0]) +
             s.hits.row_cell.capacity() * sizeof(std::size_t) +
             (s.hits.low.capacity() + s.hits.high.capacity()) * sizeof(int) +
             s.histogram.capacity() * sizeof(std::uint32_t);
  }
  for (const auto& v : sorted_) bytes += v.capacity() * sizeof(double);
  return bytes + (nodal_volumes_.capacity() + slot_storage_.capacity()) * sizeof(double) +
         (cell_start_.capacity() + slot_node_.capacity() + node_slot_.capacity() +
          sorted_host_.capacity()) *
             sizeof(mesh::Index) +
         (particle_key_.capacity() + order_.capacity()) * sizeof(std::uint32_t);
}

double largest_diameter_to_element_size(const mesh::Mesh& mesh, std::span<const double> radius,
                                        std::span<const mesh::Index> host) {
  double largest = 0;
  for (std::size_t p = 0; p < radius.size(); ++p) {
    if (host[p] < 0) continue;
    largest = std::max(largest, 2.0 * radius[p] / mesh.element_sizes[host[p]]);
  }
  return largest;
}

}  // namespace riley::coupling
