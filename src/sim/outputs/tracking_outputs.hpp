#pragma once
// The particle outputs of the runs that track particles through a flow on a mesh
// ([simulation] type = "frozen_flow" and "coupled"), all in the output directory:
//   fates.csv          t,injected,inside,lost,exited:<boundary>...,deposited:<boundary>...
//                      every output.counts particle steps, at the start and at the last step
//   particles.csv      one row per particle at the end: id,status,boundary,t,x,y,z,vx,vy,vz,
//                      radius,x0,y0,z0 (crossing point and time for exited/deposited particles,
//                      last position for the others; x0.. the release point); also written when
//                      a step fails
//   particles.pvd      index of particles/particles_<step>.vtp (the moving particles), every
//                      output.vtp particle steps (0: none), at the start and at the last step
// Every file is complete at any time (CSV rows appended at once; the rest written atomically).
#include <filesystem>
#include <optional>
#include <string>

#include "coupling/mesh_boundaries.hpp"
#include "coupling/particle_tracker.hpp"
#include "io/csv_writer.hpp"
#include "sim/outputs/particle_vtp.hpp"
#include "sim/stages/particle_stages.hpp"

namespace riley::sim {

// "N particles injected: I inside, E exited, D deposited, L lost" (the summary lines).
std::string fates_summary(const coupling::FateCounts& counts);

struct TrackingOutputSettings {
  long counts_every = 10;  // particle steps between rows of fates.csv (0: first and last only)
  long vtp_every = 100;    // particle steps between VTP files (0: none)
};

class TrackingOutputs final : public Stage {
 public:
  TrackingOutputs(const std::filesystem::path& directory, const TrackingOutputSettings& settings,
                  TrackedParticles& particles);
  std::string_view phase() const override { return "outputs"; }
  void start(const StepState& state) override;
  void step(const StepState& state) override;
  void finish(const StepState& state) override;
  void fail(const StepState& state) override;

 private:
  void write_counts();
  void write_vtp();
  void write_particles();
  void write_particle_rows(io::CsvSeries& out) const;

  std::filesystem::path directory_;
  TrackingOutputSettings settings_;
  const coupling::ParticleTracker& tracker_;
  io::CsvSeries fates_;
  std::optional<ParticleVtpSeries> vtp_;
  long counts_step_ = -1, vtp_step_ = -1;  // particle step of the last row / file
};

}  // namespace riley::sim
