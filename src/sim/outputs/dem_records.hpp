#pragma once
// The DEM records of a run with [dem] (thesis App. A.4), for every run type that has particles:
// "dem" and the fluid-carried "frozen_flow" and "coupled". In the output directory:
//   dem.csv      t,contacts,wall_contacts,kinetic_energy,elastic_energy,impacts,wall_impacts,
//                neighbour_builds, every dem.output.summary particle steps (and the last)
//   fluxes.csv   t,surface,crossings_positive,crossings_negative,net (same steps)
//   impacts.h5   impacts of the analytic particles (layout: src/dem/dem_output.hpp), at the end
//   fluxes.h5    crossings of the flux surfaces (same)
//   wear_<wall>.vtu  impact wear of the triangulated [[dem.walls]] with wear = true (Eq. A.3)
// The flux surfaces see every particle step; retired particles (exited, deposited) stay where
// they stopped and cross nothing more.
#include <filesystem>
#include <vector>

#include "io/csv_writer.hpp"
#include "sim/cases/dem_case.hpp"
#include "sim/outputs/output_schedule.hpp"
#include "sim/stages/particle_stages.hpp"

namespace riley::sim {

class DemRecords final : public Stage {
 public:
  // `extra_steps`: particle steps of [output] times (dem runs).
  DemRecords(const std::filesystem::path& directory, DemCase& dem, ParticleStage& particles,
             std::vector<long> extra_steps = {});
  std::string_view phase() const override { return "outputs"; }
  void start(const StepState& state) override;
  void step(const StepState& state) override;
  void finish(const StepState& state) override;

  // Σ over the particle steps of the contacts (for the contacts/s of the summary).
  double contact_steps() const { return contact_steps_; }

 private:
  void write_summary_row();

  std::filesystem::path directory_;
  DemCase& dem_;
  const ParticleStage& particles_;
  OutputSchedule due_;
  io::CsvSeries summary_, fluxes_;
  double contact_steps_ = 0;
  long last_row_step_ = -1;
};

}  // namespace riley::sim
