#pragma once
// bed.csv of a coupled run with [output.bed]: the state of a particle bed in a column (a fixed
// bed for Ergun's law, a fluidized bed at and beyond minimum fluidization), one row at the start,
// every output.forces_every fluid steps and at the last step:
//   t                     s
//   superficial_velocity  U = −(1/A) ∫_inlet α_f u·n dA (m/s), n the outward normal, A the
//                         inlet's area: the fluid's flow rate through the column over its
//                         cross-section (u is the interstitial velocity: keep the bed off the
//                         inlet, on a distributor above it, and U is the inlet's velocity)
//   pressure_drop         p̄(z_bottom − R) − p̄(z_top + R) (Pa): the area-mean pressure over the
//                         inlet's cross-section moved along the axis to the bed's bottom and
//                         top, widened by the filter radius R (0 for the linear projection):
//                         the filter puts the bed's drag on the fluid up to R beyond the
//                         spheres, so the pressure drop it causes is all inside (planes outside
//                         the mesh are clamped to it)
//   bed_height            H = z_top − z_bottom (m), z_bottom = min(z_i − a_i) and z_top =
//                         max(z_i + a_i) over the particles in the column, z along the axis
//   porosity              ε = 1 − Σ V_p / (A H), the bed's mean fluid fraction
// The axis is the inlet's inward normal (the inlet must be plane); the pressure is the solver's
// (without the hydrostatic part unless fluid.body_force holds gravity). Rows are appended whole
// (io::CsvSeries).
#include <filesystem>
#include <string>
#include <vector>

#include "fem/fluid_solver.hpp"
#include "io/csv_writer.hpp"
#include "mesh/mesh.hpp"
#include "mesh/point_locator.hpp"
#include "sim/stage.hpp"
#include "sim/stages/particle_stages.hpp"

namespace riley::sim {

struct BedState {
  double superficial_velocity = 0;  // m/s
  double pressure_drop = 0;         // Pa
  double bed_height = 0;            // m
  double porosity = 1;
};

// The column's cross-section: the faces of a plane inlet boundary (their centroids and areas)
// and its inward normal. Throws core::InputError (without a place: the caller names the key) if
// the boundary is missing or not plane.
struct ColumnSection {
  std::vector<Vec3> centroids;
  std::vector<double> areas;
  std::vector<mesh::Index> faces;
  Vec3 axis = Vec3::UnitZ();  // inward unit normal
  double area = 0;            // m²
  double level = 0;           // the inlet's position along the axis (m)
  double end = 0;             // the mesh's farthest point along the axis (m)
};
ColumnSection column_section(const mesh::Mesh& mesh, const std::string& inlet);

// The bed's state now (the measurement of bed.csv).
BedState measure_bed(const fem::FluidSolver& solver, const mesh::PointLocator& locator,
                     const ColumnSection& section, const particles::MreIntegrator& particles,
                     double margin);

class BedRecords final : public Stage {
 public:
  BedRecords(const std::filesystem::path& directory, const fem::FluidSolver& solver,
             ColumnSection section, const ParticleStage& particles, long every,
             double margin);
  std::string_view phase() const override { return "outputs"; }
  void start(const StepState& state) override;
  void step(const StepState& state) override;
  const BedState& last() const { return last_; }

 private:
  void write_row(double t);

  const fem::FluidSolver& solver_;
  mesh::PointLocator locator_;
  ColumnSection section_;
  const ParticleStage& particles_;
  long every_;
  double margin_;  // R of the filter (m), 0 for the linear projection
  io::CsvSeries csv_;
  BedState last_;
};

}  // namespace riley::sim
