#include "sim/outputs/bed_records.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/sphere.hpp"
#include "fem/fluid_output.hpp"

namespace riley::sim {

ColumnSection column_section(const mesh::Mesh& mesh, const std::string& inlet) {
  const mesh::NamedGroup* group = mesh.find_boundary(inlet);
  if (group == nullptr || group->members.empty()) {
    throw core::InputError("", fmt::format("the mesh has no boundary \"{}\"", inlet));
  }
  ColumnSection s;
  Vec3 normal = Vec3::Zero();
  for (mesh::Index f : group->members) {
    const auto nodes = mesh.face_nodes(f);
    Vec3 centroid = Vec3::Zero();
    for (mesh::Index n : nodes) centroid += mesh.node(n);
    centroid /= static_cast<double>(nodes.size());
    const double area = mesh.boundary_face_areas[static_cast<std::size_t>(f)];
    s.faces.push_back(f);
    s.centroids.push_back(centroid);
    s.areas.push_back(area);
    s.area += area;
    normal += area * mesh.face_normal(f);
  }
  s.axis = -normal.normalized();  // inward
  // A plane inlet: every face's normal is the mean's, every centroid on one plane.
  double level_min = std::numeric_limits<double>::infinity(), level_max = -level_min;
  for (std::size_t k = 0; k < s.faces.size(); ++k) {
    if (mesh.face_normal(s.faces[k]).dot(-s.axis) < 1 - 1e-9) {
      throw core::InputError(
          "", fmt::format("the boundary \"{}\" is not plane (its face normals differ): bed.csv "
                           "measures a column from a plane inlet",
                           inlet));
    }
    const double level = s.centroids[k].dot(s.axis);
    level_min = std::min(level_min, level);
    level_max = std::max(level_max, level);
  }
  if (level_max - level_min > 1e-9 * std::sqrt(s.area)) {
    throw core::InputError("", fmt::format("the boundary \"{}\" is not plane", inlet));
  }
  s.level = level_min;
  s.end = -std::numeric_limits<double>::infinity();
  for (mesh::Index n = 0; n < mesh.node_count(); ++n) s.end = std::max(s.end, mesh.node(n).dot(s.axis));
  return s;
}

namespace {

// The area mean of the pressure over the cross-section moved to `level` along the axis; points
// outside the mesh are left out (NaN if none is inside).
double section_pressure(const fem::FluidSolver& solver, const mesh::PointLocator& locator,
                        const ColumnSection& s, double level) {
  double sum = 0, area = 0;
  for (std::size_t k = 0; k < s.centroids.size(); ++k) {
    const Vec3 point = s.centroids[k] + (level - s.level) * s.axis;
    const mesh::PointLocation at = locator.locate(point);
    if (!at.found()) continue;
    sum += s.areas[k] * fem::sample_at(solver, at).pressure;
    area += s.areas[k];
  }
  return area > 0 ? sum / area : std::nan("");
}

}  // namespace

BedState measure_bed(const fem::FluidSolver& solver, const mesh::PointLocator& locator,
                     const ColumnSection& s, const particles::MreIntegrator& integrator,
                     double margin) {
  const mesh::Mesh& mesh = solver.mesh();
  BedState bed;
  // U = −(1/A) ∫ α_f u·n dA, the volume flux of the fluid (u is its interstitial velocity),
  // by the trapezoidal rule on each face (exact for α_f ≡ 1).
  const std::span<const double> alpha = solver.fluid_fraction();
  double flux = 0;
  for (std::size_t k = 0; k < s.faces.size(); ++k) {
    const auto nodes = mesh.face_nodes(s.faces[k]);
    double un = 0;
    for (mesh::Index n : nodes) un += alpha[static_cast<std::size_t>(n)] * solver.velocity(n).dot(s.axis);
    flux += s.areas[k] * un / static_cast<double>(nodes.size());
  }
  bed.superficial_velocity = flux / s.area;
  const particles::ParticleStore& p = integrator.particles();
  double bottom = std::numeric_limits<double>::infinity(), top = -bottom, volume = 0;
  for (std::size_t i = 0; i < integrator.active_count(); ++i) {
    if (!p.moving(i)) continue;  // exited or deposited
    const double z = Vec3(p.x[i], p.y[i], p.z[i]).dot(s.axis);
    bottom = std::min(bottom, z - p.radius[i]);
    top = std::max(top, z + p.radius[i]);
    volume += core::sphere_volume(p.radius[i]);
  }
  if (volume == 0) {
    bed.bed_height = 0;
    bed.pressure_drop = 0;
    bed.porosity = 1;
    return bed;
  }
  bed.bed_height = top - bottom;
  bed.porosity = 1 - volume / (s.area * bed.bed_height);
  // The planes R beyond the spheres, kept a hair inside the mesh's extent along the axis
  // (section_pressure skips the points of a plane outside the mesh).
  const double hair = 1e-6 * std::sqrt(s.area);
  bed.pressure_drop =
      section_pressure(solver, locator, s, std::max(bottom - margin, s.level + hair)) -
      section_pressure(solver, locator, s, std::min(top + margin, s.end - hair));
  return bed;
}

BedRecords::BedRecords(const std::filesystem::path& directory, const fem::FluidSolver& solver,
                       ColumnSection section, const ParticleStage& particles, long every,
                       double margin)
    : solver_(solver),
      locator_(solver.mesh()),
      section_(std::move(section)),
      particles_(particles),
      every_(every),
      margin_(margin),
      csv_(directory / "bed.csv", "t,superficial_velocity,pressure_drop,bed_height,porosity") {}

void BedRecords::start(const StepState& state) { write_row(state.time); }

void BedRecords::step(const StepState& state) {
  if (state.last || state.step % every_ == 0) write_row(state.time);
}

void BedRecords::write_row(double t) {
  last_ = measure_bed(solver_, locator_, section_, particles_.integrator(), margin_);
  csv_.field(t);
  csv_.field(last_.superficial_velocity);
  csv_.field(last_.pressure_drop);
  csv_.field(last_.bed_height);
  csv_.field(last_.porosity);
  csv_.end_row();
  csv_.commit();
}

}  // namespace riley::sim
