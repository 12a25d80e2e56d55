#include "sim/outputs/particle_vtp.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <vector>

namespace riley::sim {

io::PolyData particle_poly_data(const particles::ParticleStore& s, std::size_t count,
                                ParticleSelection selection) {
  const bool rotation = s.tracks_rotation();
  io::PolyData data;
  std::vector<double> velocity, radius, density, spin;
  std::vector<std::int64_t> id;
  for (std::size_t p = 0; p < count; ++p) {
    if (selection == ParticleSelection::moving && !s.moving(p)) continue;
    data.points.insert(data.points.end(), {s.x[p], s.y[p], s.z[p]});
    velocity.insert(velocity.end(), {s.vx[p], s.vy[p], s.vz[p]});
    if (rotation) spin.insert(spin.end(), {s.wx[p], s.wy[p], s.wz[p]});
    radius.push_back(s.radius[p]);
    density.push_back(s.density[p]);
    id.push_back(s.id[p]);
  }
  data.point_data.push_back({"id", 1, std::move(id)});
  data.point_data.push_back({"velocity", 3, std::move(velocity)});
  data.point_data.push_back({"radius", 1, std::move(radius)});
  data.point_data.push_back({"density", 1, std::move(density)});
  if (rotation) data.point_data.push_back({"angular_velocity", 3, std::move(spin)});
  return data;
}

ParticleVtpSeries::ParticleVtpSeries(const std::filesystem::path& directory)
    : directory_(directory / "particles"), pvd_(directory / "particles.pvd") {
  std::filesystem::create_directories(directory_);
}

void ParticleVtpSeries::write(const particles::ParticleStore& store, std::size_t count,
                              ParticleSelection selection, double t, long step) {
  const std::filesystem::path file = directory_ / fmt::format("particles_{:08d}.vtp", step);
  io::write_vtp(file, particle_poly_data(store, count, selection));
  pvd_.add(t, file);
}

}  // namespace riley::sim
