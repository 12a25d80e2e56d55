#pragma once
// The particles as a ParaView time series: particles.pvd indexing particles/particles_<step>.vtp
// (binary VTK PolyData, one vertex per particle), the one particle writer of every run type.
// Point data: id, velocity (m/s), radius (m), density (kg/m³), and angular_velocity (rad/s) when
// the particles' rotation is tracked (a torque law or DEM contacts).
#include <filesystem>

#include "io/vtk_xml.hpp"
#include "particles/particle_store.hpp"

namespace riley::sim {

// Which particles a file holds.
enum class ParticleSelection {
  released,  // every released particle (retired ones where they stopped)
  moving,    // only those still integrated (a flow on a mesh: not exited, deposited or lost)
};

// The particles [0, count) of `store` chosen by `selection`.
io::PolyData particle_poly_data(const particles::ParticleStore& store, std::size_t count,
                                ParticleSelection selection);

class ParticleVtpSeries {
 public:
  // Creates DIR/particles/; the index is DIR/particles.pvd.
  explicit ParticleVtpSeries(const std::filesystem::path& directory);
  // particles/particles_<step>.vtp (step zero-padded to 8 digits) at time t, added to the index.
  void write(const particles::ParticleStore& store, std::size_t count, ParticleSelection selection,
             double t, long step);

 private:
  std::filesystem::path directory_;
  io::PvdSeries pvd_;
};

}  // namespace riley::sim
