#include "particles/particle_store.hpp"

namespace riley::particles {

void ParticleStore::resize(std::size_t n, bool rotation, bool external_forces,
                           bool record_drag) {
  for (std::vector<double>* v :
       {&x,      &y,  &z,  &vx, &vy,     &vz,     &radius, &density, &vx_old, &vy_old,
        &vz_old, &fx, &fy, &fz, &fx_old, &fy_old, &fz_old, &ix,      &iy,     &iz}) {
    v->assign(n, 0.0);
  }
  for (std::vector<double>* v : {&wx, &wy, &wz, &ox_old, &oy_old, &oz_old}) {
    v->assign(rotation ? n : 0, 0.0);
  }
  for (std::vector<double>* v : {&ext_fx, &ext_fy, &ext_fz, &ext_tx, &ext_ty, &ext_tz, &ext_tx_old,
                                 &ext_ty_old, &ext_tz_old}) {
    v->assign(external_forces ? n : 0, 0.0);
  }
  for (std::vector<double>* v : {&drag_x, &drag_y, &drag_z, &drag_rate}) v->assign(record_drag ? n : 0, 0.0);
  id.assign(n, 0);
  status.assign(n, static_cast<std::uint8_t>(ParticleStatus::active));
  host.assign(n, -1);
}

}  // namespace riley::particles
