#pragma once
// The particle outputs of the runs in an analytic flow ([simulation] type = "particles" and
// "dem"), in the output directory:
//   trajectories.csv   t,id,x,y,z,vx,vy,vz (SI), with wx,wy,wz (rad/s) in dem runs
//   statistics.csv     t,count,mean_x,mean_y,mean_z,mean_vx,mean_vy,mean_vz,rms_speed,
//                      kinetic_energy,mean_slip,max_slip,max_reynolds_particle
//   particles.pvd      index of particles/particles_<step>.vtp (sim/outputs/particle_vtp.hpp)
// Each series at its interval in steps, at the steps of [output] times, at the first and at the
// last step (done or interrupted). Every file stays complete (CSV rows appended at once; VTP
// and PVD written atomically).
#include <filesystem>

#include "io/csv_writer.hpp"
#include "sim/outputs/output_schedule.hpp"
#include "sim/outputs/particle_vtp.hpp"
#include "sim/stages/particle_stages.hpp"

namespace riley::sim {

struct ParticleOutputSettings {
  long trajectories_every = 10;  // steps between rows of trajectories.csv (0: only `times`)
  long vtp_every = 100;          // steps between particle VTP files (0: only `times`)
  long statistics_every = 10;    // steps between rows of statistics.csv (0: only `times`)
  std::vector<long> steps;       // extra output steps, from [output] times (sorted)
};

// The columns of trajectories.csv.
enum class TrajectoryColumns { motion, motion_and_spin };

class ParticleOutputs final : public Stage {
 public:
  ParticleOutputs(const std::filesystem::path& directory, const ParticleOutputSettings& settings,
                  TrajectoryColumns columns, const ParticleStage& particles);
  std::string_view phase() const override { return "outputs"; }
  void start(const StepState& state) override;
  void step(const StepState& state) override;

 private:
  void write(long step, bool last);
  void write_trajectories();
  void write_statistics();

  const ParticleStage& particles_;
  TrajectoryColumns columns_;
  OutputSchedule trajectories_due_, statistics_due_, vtp_due_;
  io::CsvSeries trajectories_;
  io::CsvSeries statistics_;
  ParticleVtpSeries vtp_;
};

}  // namespace riley::sim
