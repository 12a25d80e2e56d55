#include "coupling/injection.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <utility>

#include "core/error.hpp"

namespace riley::coupling {

using mesh::Index;

namespace {

// The faces of the inlet, its rim (edges used by one face only), its area-weighted normal.
struct InletGeometry {
  std::vector<std::array<Vec3, 3>> faces;  // 2D meshes: segments, third vertex = second
  std::vector<double> areas;
  std::vector<Vec3> normals;  // outward
  std::vector<std::pair<Vec3, Vec3>> rim;
  Vec3 centroid = Vec3::Zero();
  Vec3 mean_normal = Vec3::Zero();  // outward, unit
  double area = 0;
  double extent = 0;  // largest distance from the centroid
};

InletGeometry inlet_geometry(const mesh::Mesh& mesh, const mesh::NamedGroup& group) {
  InletGeometry g;
  std::map<std::pair<Index, Index>, int> edge_uses;
  const int per_face = mesh.nodes_per_face();
  for (const Index f : group.members) {
    const auto nodes = mesh.face_nodes(f);
    std::array<Vec3, 3> x{mesh.node(nodes[0]), mesh.node(nodes[1]),
                          mesh.node(nodes[per_face == 3 ? 2 : 1])};
    g.faces.push_back(x);
    g.areas.push_back(mesh.boundary_face_areas[f]);
    g.normals.push_back(mesh.face_normal(f));
    g.area += mesh.boundary_face_areas[f];
    const Vec3 face_centre =
        per_face == 3 ? Vec3((x[0] + x[1] + x[2]) / 3.0) : Vec3((x[0] + x[1]) / 2.0);
    g.centroid += mesh.boundary_face_areas[f] * face_centre;
    g.mean_normal += mesh.boundary_face_areas[f] * mesh.face_normal(f);
    if (per_face == 3) {
      for (int k = 0; k < 3; ++k) {
        const Index a = nodes[k], b = nodes[(k + 1) % 3];
        ++edge_uses[{std::min(a, b), std::max(a, b)}];
      }
    } else {
      ++edge_uses[{nodes[0], nodes[0]}];
      ++edge_uses[{nodes[1], nodes[1]}];
    }
  }
  g.centroid /= g.area;
  g.mean_normal.normalize();
  for (const auto& [edge, uses] : edge_uses) {
    if (uses == 1) g.rim.emplace_back(mesh.node(edge.first), mesh.node(edge.second));
  }
  for (const auto& x : g.faces) {
    for (const Vec3& v : x) g.extent = std::max(g.extent, (v - g.centroid).norm());
  }
  return g;
}

double distance_to_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double length2 = ab.squaredNorm();
  const double s = length2 > 0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (p - (a + s * ab)).norm();
}

double distance_to_rim(const InletGeometry& g, const Vec3& p) {
  double d = std::numeric_limits<double>::infinity();
  for (const auto& [a, b] : g.rim) d = std::min(d, distance_to_segment(p, a, b));
  return d;
}

// Index of the inlet face among `candidates` containing p (p in the inlet's plane), or -1.
int face_containing(const InletGeometry& g, const Vec3& p, int per_face,
                    const std::vector<std::size_t>& candidates) {
  for (const std::size_t f : candidates) {
    const auto& x = g.faces[f];
    if (per_face == 2) {
      const Vec3 ab = x[1] - x[0];
      const double s = (p - x[0]).dot(ab) / ab.squaredNorm();
      if (s >= -1e-12 && s <= 1 + 1e-12) return static_cast<int>(f);
      continue;
    }
    const Vec3 n = (x[1] - x[0]).cross(x[2] - x[0]);
    const double twice_area = n.norm();
    const Vec3 unit = n / twice_area;
    const double l0 = (x[1] - p).cross(x[2] - p).dot(unit) / twice_area;
    const double l1 = (x[2] - p).cross(x[0] - p).dot(unit) / twice_area;
    const double l2 = 1.0 - l0 - l1;
    if (l0 >= -1e-12 && l1 >= -1e-12 && l2 >= -1e-12) return static_cast<int>(f);
  }
  return -1;
}

std::vector<Vec3> grid_points(const InletGeometry& g, const InjectionSpec& spec, int per_face) {
  const Vec3 n = g.mean_normal;
  double flatness = 0;
  for (const auto& x : g.faces) {
    for (const Vec3& v : x) flatness = std::max(flatness, std::abs((v - g.centroid).dot(n)));
  }
  for (const Vec3& face_normal : g.normals) {
    if (face_normal.dot(n) < 1.0 - 1e-8) flatness = std::max(flatness, g.extent);
  }
  if (flatness > 1e-8 * g.extent) {
    throw core::InputError(spec.where,
                           fmt::format("the grid pattern needs a flat inlet; boundary '{}' "
                                       "deviates {:.3g} m from its mean plane (use "
                                       "pattern = \"random\")",
                                       spec.boundary, flatness));
  }
  // An orthonormal basis (e1, e2) of the inlet's plane.
  const Vec3 helper = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 e1 = per_face == 2 ? Vec3(-n.y(), n.x(), 0.0) : n.cross(helper).normalized();
  const Vec3 e2 = per_face == 2 ? Vec3::Zero() : n.cross(e1);
  const int reach = static_cast<int>(std::ceil(g.extent / spec.spacing));
  // Faces binned by the grid cells their bounding box (in the plane's coordinates) overlaps, so
  // that each grid point tests only the faces near it (10^6 points on 10^4 faces).
  const int side = 2 * reach + 1;
  const int rows = per_face == 2 ? 1 : side;
  std::vector<std::vector<std::size_t>> bins(static_cast<std::size_t>(side) *
                                             static_cast<std::size_t>(rows));
  auto cell = [&](double coordinate) {
    return std::clamp(static_cast<int>(std::floor(coordinate / spec.spacing + 0.5)) + reach, 0,
                      side - 1);
  };
  for (std::size_t f = 0; f < g.faces.size(); ++f) {
    double lo1 = std::numeric_limits<double>::infinity(), hi1 = -lo1, lo2 = lo1, hi2 = -lo1;
    for (const Vec3& v : g.faces[f]) {
      const double c1 = (v - g.centroid).dot(e1), c2 = (v - g.centroid).dot(e2);
      lo1 = std::min(lo1, c1), hi1 = std::max(hi1, c1), lo2 = std::min(lo2, c2),
      hi2 = std::max(hi2, c2);
    }
    const double pad = 1e-9 * g.extent;
    for (int j = per_face == 2 ? 0 : cell(lo2 - pad); j <= (per_face == 2 ? 0 : cell(hi2 + pad));
         ++j) {
      for (int i = cell(lo1 - pad); i <= cell(hi1 + pad); ++i) {
        bins[static_cast<std::size_t>(j) * static_cast<std::size_t>(side) +
             static_cast<std::size_t>(i)]
            .push_back(f);
      }
    }
  }
  std::vector<Vec3> points;
  for (int j = per_face == 2 ? 0 : -reach; j <= (per_face == 2 ? 0 : reach); ++j) {
    for (int i = -reach; i <= reach; ++i) {
      const Vec3 p = g.centroid + (i * spec.spacing) * e1 + (j * spec.spacing) * e2;
      const auto& near = bins[static_cast<std::size_t>(per_face == 2 ? 0 : j + reach) *
                                  static_cast<std::size_t>(side) +
                              static_cast<std::size_t>(i + reach)];
      if (face_containing(g, p, per_face, near) < 0) continue;
      if (distance_to_rim(g, p) < spec.wall_gap) continue;
      points.push_back(p);
    }
  }
  return points;
}

// A point uniformly distributed over the inlet's area, at the wall gap; its face's normal.
std::pair<Vec3, Vec3> random_point(const InletGeometry& g, const InjectionSpec& spec, int per_face,
                                   std::discrete_distribution<std::size_t>& pick,
                                   std::mt19937_64& random) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const std::size_t f = pick(random);
    const auto& x = g.faces[f];
    Vec3 p;
    if (per_face == 2) {
      p = x[0] + unit(random) * (x[1] - x[0]);
    } else {
      // Uniform in a triangle: √r₁ (Osada et al. 2002).
      const double r1 = std::sqrt(unit(random)), r2 = unit(random);
      p = (1 - r1) * x[0] + r1 * (1 - r2) * x[1] + r1 * r2 * x[2];
    }
    if (distance_to_rim(g, p) >= spec.wall_gap) return {p, g.normals[f]};
  }
  throw core::InputError(spec.where, fmt::format("no random point of boundary '{}' is at the wall "
                                                 "gap {} m from its rim after 1000 attempts",
                                                 spec.boundary, spec.wall_gap));
}

double draw_radius(const SizeSpec& size, std::mt19937_64& random) {
  switch (size.distribution) {
    case SizeDistribution::constant:
      return size.radius;
    case SizeDistribution::uniform:
      return std::uniform_real_distribution<double>(size.min_radius, size.max_radius)(random);
    case SizeDistribution::lognormal:
      return size.radius * std::exp(std::log(size.geometric_std) *
                                    std::normal_distribution<double>(0.0, 1.0)(random));
  }
  return size.radius;
}

}  // namespace

std::vector<particles::Release> make_injection(const MeshBoundaries& boundaries,
                                               const InjectionSpec& spec) {
  const mesh::Mesh& mesh = boundaries.mesh();
  const int b = boundaries.find(spec.boundary);
  if (b < 0 || boundaries.specs()[static_cast<std::size_t>(b)].role != BoundaryRole::inlet) {
    std::vector<std::string> inlets;
    for (int i : boundaries.with_role(BoundaryRole::inlet))
      inlets.push_back(boundaries.specs()[i].name);
    throw core::InputError(
        spec.where,
        fmt::format("particles are injected through an inlet; '{}' is {} "
                    "(inlets: {})",
                    spec.boundary,
                    b < 0 ? "not a boundary of the mesh"
                          : "a " + std::string(to_string(boundaries.specs()[b].role)),
                    inlets.empty() ? "none" : fmt::format("{}", fmt::join(inlets, ", "))));
  }
  if (spec.pattern == InjectionPattern::grid && !(spec.spacing > 0)) {
    throw core::InputError(spec.where, "the grid pattern needs a positive spacing");
  }
  if (spec.pattern == InjectionPattern::random && !(spec.rate > 0)) {
    throw core::InputError(spec.where,
                           "the random pattern needs a positive rate (particles per second)");
  }
  if (!(spec.end_time > spec.start_time)) {
    throw core::InputError(spec.where, "the injection must end after it starts");
  }
  const InletGeometry g = inlet_geometry(mesh, *mesh.find_boundary(spec.boundary));
  const int per_face = mesh.nodes_per_face();
  std::mt19937_64 random(spec.seed);

  std::vector<Vec3> grid;
  if (spec.pattern == InjectionPattern::grid) {
    grid = grid_points(g, spec, per_face);
    if (grid.empty()) {
      throw core::InputError(spec.where,
                             fmt::format("no grid point of boundary '{}' at spacing {} m is "
                                         "at the wall gap {} m from its rim",
                                         spec.boundary, spec.spacing, spec.wall_gap));
    }
  }
  std::discrete_distribution<std::size_t> pick_face(g.areas.begin(), g.areas.end());
  const double interval = spec.interval > 0 ? spec.interval : spec.end_time - spec.start_time;
  std::vector<particles::Release> releases;
  double carried = 0;  // random: fractional particles carried to the next injection
  for (long k = 0;; ++k) {
    const double t = spec.start_time + static_cast<double>(k) * interval;
    if (t >= spec.end_time - 1e-12 * interval) break;
    particles::Release r;
    r.time = t;
    r.density = spec.density;
    r.velocity_of_fluid = spec.velocity_of_fluid;
    r.velocity = spec.velocity;
    r.radius = spec.size.radius;
    const bool varying = spec.size.distribution != SizeDistribution::constant;
    auto add = [&](const Vec3& p, const Vec3& outward) {
      const double a = varying ? draw_radius(spec.size, random) : spec.size.radius;
      // Into the domain by the radius (at least a hair: points on the face are on its boundary).
      r.positions.push_back(p - std::max(a, 1e-9 * g.extent) * outward);
      if (varying) r.radii.push_back(a);
    };
    if (spec.pattern == InjectionPattern::grid) {
      for (const Vec3& p : grid) add(p, g.mean_normal);
    } else {
      carried += spec.rate * interval;
      const auto count = static_cast<long>(std::floor(carried));
      carried -= static_cast<double>(count);
      for (long i = 0; i < count; ++i) {
        const auto [p, normal] = random_point(g, spec, per_face, pick_face, random);
        add(p, normal);
      }
    }
    if (!r.positions.empty()) releases.push_back(std::move(r));
  }
  return releases;
}

void check_release_points(const mesh::PointLocator& locator,
                          const std::vector<particles::Release>& releases,
                          const std::string& where) {
  for (const particles::Release& r : releases) {
    for (std::size_t i = 0; i < r.positions.size(); ++i) {
      if (!locator.locate(r.positions[i]).found()) {
        const Vec3& p = r.positions[i];
        throw core::InputError(where,
                               fmt::format("particle {} released at t = {} s at ({}, {}, {}) "
                                           "is outside the mesh",
                                           i, r.time, p.x(), p.y(), p.z()));
      }
    }
  }
}

}  // namespace riley::coupling
