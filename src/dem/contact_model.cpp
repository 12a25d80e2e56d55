#include "dem/contact_model.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/error.hpp"

namespace riley::dem {

namespace {

double sphere_volume(double a) {
  return 4.0 / 3.0 * std::numbers::pi * a * a * a;
}

std::uint64_t wall_key(std::size_t wall, SurfaceFeature feature, int id) {
  return (static_cast<std::uint64_t>(wall + 1) << 34) |
         (static_cast<std::uint64_t>(feature) << 32) | static_cast<std::uint32_t>(id);
}
std::size_t wall_of_key(std::uint64_t key) {
  return static_cast<std::size_t>(key >> 34) - 1;
}

// max(0, radius[0..n)) in 8 independent lanes (a single running max is one dependent
// compare per particle, serial in prepare_step).
double largest_radius(const double* radius, std::size_t n) {
  double lane[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    for (int k = 0; k < 8; ++k)
      lane[k] = std::max(lane[k], radius[i + static_cast<std::size_t>(k)]);
  }
  for (; i < n; ++i) lane[0] = std::max(lane[0], radius[i]);
  return *std::max_element(lane, lane + 8);
}

// A particle's force and torque summed over its contacts, as scalars: an Eigen Vec3 accumulator
// goes through the stack in 2 + 1 pieces and stalls store forwarding once per contact.
struct ForceTorqueSum {
  double fx = 0, fy = 0, fz = 0, tx = 0, ty = 0, tz = 0;
  void add(double f0, double f1, double f2, double t0, double t1, double t2) {
    fx += f0;
    fy += f1;
    fz += f2;
    tx += t0;
    ty += t1;
    tz += t2;
  }
  void add(const Vec3& force, const Vec3& torque) {
    add(force.x(), force.y(), force.z(), torque.x(), torque.y(), torque.z());
  }
  Vec3 force() const { return {fx, fy, fz}; }
  Vec3 torque() const { return {tx, ty, tz}; }
};

}  // namespace

// An event found by a thread during the loops, handled serially at the end of the step.
struct ContactEvent {
  std::size_t particle;  // store index
  std::int64_t partner;  // particle id or wall_partner_id
  double normal_velocity;
  double tangential_velocity;
  Vec3 contact_point;
  int wall = -1;      // wall index for wear
  int triangle = -1;  // wear: triangle and barycentric coordinates of the contact point
  std::array<double, 3> barycentric{};
};

// A thread's share of a step: the particles [begin, end), whose forces and torques it adds
// directly into the output arrays, and its spill buffer for the partners j ≥ end of its pairs
// (6 per particle of [end, spill_end): fx fy fz tx ty tz), added to the owners' sums after the
// loops. Partners j > i lie within a few lattice layers, so the spill is small and nothing is
// zeroed or reduced per particle and thread.
struct ContactModel::ThreadScratch {
  std::size_t begin = 0, end = 0, spill_end = 0;
  double* out[6] = {};  // fx fy fz tx ty tz of particles [0, count)
  std::vector<double> spill;
  void add(std::size_t j, double fx, double fy, double fz, double tx, double ty, double tz) {
    if (j < end) {
      out[0][j] += fx;
      out[1][j] += fy;
      out[2][j] += fz;
      out[3][j] += tx;
      out[4][j] += ty;
      out[5][j] += tz;
    } else {
      double* f = spill.data() + 6 * (j - end);
      f[0] += fx;
      f[1] += fy;
      f[2] += fz;
      f[3] += tx;
      f[4] += ty;
      f[5] += tz;
    }
  }
  void add(std::size_t j, const Vec3& force, const Vec3& torque) {
    add(j, force.x(), force.y(), force.z(), torque.x(), torque.y(), torque.z());
  }
  std::vector<ContactEvent> events;
  std::vector<Vec3> wall_forces;
  double energy = 0;
  std::size_t contacts = 0, wall_contacts = 0;
};

struct ContactModel::WallContact {
  std::uint64_t key;
  Vec3 normal;  // from the particle to the wall (world)
  double overlap;
  Vec3 contact_point;  // world
  int triangle;
  SurfaceFeature feature;
  int feature_id;
  std::array<double, 3> barycentric;
};

ContactModel::ContactModel(MaterialTable materials, const ContactModelSettings& settings)
    : materials_(std::move(materials)), settings_(settings) {
  if (materials_.size() == 0) materials_.add(Material{});
  const int n = materials_.size();
  coefficients_.resize(static_cast<std::size_t>(n * n));
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      coefficients_[static_cast<std::size_t>(i * n + j)] = pair_coefficients(
          settings_.contact, materials_.material(i), materials_.material(j), materials_.pair(i, j));
    }
  }
}

ContactModel::~ContactModel() = default;

int ContactModel::add_wall(Wall wall) {
  if (wall.material < 0 || wall.material >= materials_.size()) {
    throw std::invalid_argument("ContactModel::add_wall: unknown material");
  }
  walls_.push_back(std::move(wall));
  wear_.emplace_back();
  if (walls_.back().kind == WallKind::triangles && walls_.back().record_wear) {
    wear_.back().assign(walls_.back().surface->vertex_count(), 0.0);
  }
  return static_cast<int>(walls_.size() - 1);
}

void ContactModel::set_particle_materials(std::vector<int> materials) {
  for (int m : materials) {
    if (m < 0 || m >= materials_.size()) {
      throw std::invalid_argument("ContactModel::set_particle_materials: unknown material");
    }
  }
  particle_material_ = std::move(materials);
}

void ContactModel::set_analytic_particles(std::vector<std::uint8_t> flags) {
  recorder_.set_analytic(std::move(flags));
}

const PairCoefficients& ContactModel::coefficients(int a, int b) const {
  return coefficients_[static_cast<std::size_t>(a * materials_.size() + b)];
}

Vec3 ContactModel::wall_force(int wall) const {
  return wall_forces_.at(static_cast<std::size_t>(wall));
}

const std::vector<double>& ContactModel::wear(int wall) const {
  return wear_.at(static_cast<std::size_t>(wall));
}

int ContactModel::find_wall_contacts(std::size_t w, const Vec3& x, double a, WallContact* out,
                                     int capacity) const {
  const Wall& wall = walls_[w];
  const Placement& place = placements_[w];
  int found = 0;
  switch (wall.kind) {
    case WallKind::plane: {
      const Vec3& p = frames_[w].point;
      const Vec3& n = frames_[w].direction;
      const double d = (x - p).dot(n);
      if (d < a && d > -a) {
        out[found++] = {wall_key(w, SurfaceFeature::face, 0),
                        -n,
                        a - d,
                        Vec3(x - d * n),
                        -1,
                        SurfaceFeature::face,
                        0,
                        {}};
      }
      break;
    }
    case WallKind::cylinder: {
      const Vec3& p = frames_[w].point;
      const Vec3& e = frames_[w].direction;
      const double s = (x - p).dot(e);
      if (s < wall.axial_min || s > wall.axial_max) break;
      const Vec3 radial = x - p - s * e;
      const double r = radial.norm();
      if (!(r > 1e-12 * wall.radius)) break;  // on the axis: no direction
      const Vec3 er = radial / r;
      const double overlap = wall.inside ? a + r - wall.radius : wall.radius + a - r;
      if (overlap > 0 && overlap < 2 * a) {
        out[found++] = {wall_key(w, SurfaceFeature::face, 0),
                        wall.inside ? er : Vec3(-er),
                        overlap,
                        Vec3(p + s * e + wall.radius * er),
                        -1,
                        SurfaceFeature::face,
                        0,
                        {}};
      }
      break;
    }
    case WallKind::triangles: {
      const TriangleSurface& surface = *wall.surface;
      const Vec3 body = place.to_body(x);
      const auto range = surface.triangles_near(body);
      WallContact local[32];
      int n = 0;
      for (const std::int32_t* t = range.begin; t != range.end; ++t) {
        const auto& tri = surface.triangle(static_cast<std::size_t>(*t));
        const auto& v = surface.vertices();
        const ClosestPoint cp = closest_point_on_triangle(body, v[tri[0]], v[tri[1]], v[tri[2]]);
        const Vec3 gap = cp.point - body;
        const double d2 = gap.squaredNorm();
        if (d2 >= a * a) continue;
        const int id = surface.feature_id(static_cast<std::size_t>(*t), cp.feature, cp.local);
        bool duplicate = false;
        for (int k = 0; k < n; ++k) {
          if (local[k].feature == cp.feature && local[k].feature_id == id) duplicate = true;
        }
        if (duplicate || n == 32) continue;
        const double d = std::sqrt(d2);
        if (!(d > 1e-12 * a)) continue;  // centre on the surface: no direction
        local[n++] = {wall_key(w, cp.feature, id),
                      gap / d,
                      a - d,
                      cp.point,
                      *t,
                      cp.feature,
                      id,
                      cp.barycentric};
      }
      // The active-feature rule: an edge touched through a touched face, a vertex through a
      // touched face or edge, is the same contact seen twice.
      auto face_has_vertex = [&](int t, int vertex) {
        const auto& tri = surface.triangle(static_cast<std::size_t>(t));
        return tri[0] == vertex || tri[1] == vertex || tri[2] == vertex;
      };
      for (int k = 0; k < n; ++k) {
        const WallContact& c = local[k];
        bool shadowed = false;
        for (int m = 0; m < n && !shadowed; ++m) {
          const WallContact& o = local[m];
          if (m == k) continue;
          if (c.feature == SurfaceFeature::edge && o.feature == SurfaceFeature::face) {
            const auto& e = surface.edge(static_cast<std::size_t>(c.feature_id));
            shadowed = face_has_vertex(o.feature_id, e[0]) && face_has_vertex(o.feature_id, e[1]);
          } else if (c.feature == SurfaceFeature::vertex && o.feature == SurfaceFeature::face) {
            shadowed = face_has_vertex(o.feature_id, c.feature_id);
          } else if (c.feature == SurfaceFeature::vertex && o.feature == SurfaceFeature::edge) {
            const auto& e = surface.edge(static_cast<std::size_t>(o.feature_id));
            shadowed = e[0] == c.feature_id || e[1] == c.feature_id;
          }
        }
        if (shadowed || found == capacity) continue;
        WallContact world = c;
        world.normal = place.direction_to_world(c.normal);
        world.contact_point = place.to_world(c.contact_point);
        out[found++] = world;
      }
      break;
    }
  }
  return found;
}

void ContactModel::place_walls(double t) {
  placements_.clear();
  frames_.clear();
  for (const Wall& w : walls_) {
    placements_.emplace_back(w.motion, t);
    frames_.push_back(wall_frame(w, placements_.back()));
  }
}

// The Verlet list and the wall list, rebuilt together: when some particle moved more than
// skin/2, or some wall may have moved more than skin/2 (wall_neighbour_list.hpp).
void ContactModel::update_lists(const particles::ParticleStore& s, std::size_t count, double t) {
  const bool wall_list = settings_.wall_search == WallSearch::neighbour_list && !walls_.empty();
  const bool walls_moved = wall_list && wall_list_.walls_moved(walls_, t);
  bool rebuild = walls_moved;
  if (settings_.particle_contacts) {
    rebuild = list_.needs_rebuild(s, count) || rebuild;
    if (rebuild) list_.build(s, count, skin_);
  } else if (wall_list) {
    rebuild = wall_list_moves_.moved_farther_than(s, count, 0.5 * skin_) || rebuild;
    if (rebuild) wall_list_moves_.reset(s, count);
  }
  if (!wall_list || !rebuild) return;
  wall_list_.build(s, count, walls_, placements_, frames_, skin_, t);
  // A particle out of every wall's reach touches none: forget its wall contacts.
#pragma omp for schedule(static)
  for (std::size_t i = 0; i < count; ++i) {
    if (!wall_list_.has_walls(i)) std::fill_n(wall_keys_.data() + kWallSlots * i, kWallSlots, 0);
  }
}

void ContactModel::prepare_step(const particles::ParticleStore& s, std::size_t count, double t) {
  dt_ = computes_ == 0 ? 0.0 : t - previous_time_;
  previous_time_ = t;
  ++computes_;
  place_walls(t);
  const double a_max = largest_radius(s.radius.data(), s.size());
  skin_ = settings_.skin > 0 ? settings_.skin : 0.2 * a_max;
  // The candidate grid of a triangulated wall must reach a_max + skin for the wall list.
  const double reach = a_max + skin_;
  for (Wall& w : walls_) {
    if (w.kind == WallKind::triangles &&
        (!w.surface->has_grid() || w.surface->grid_reach() < reach)) {
      w.surface->build_grid(1.05 * reach);
    }
  }
  if (count != count_) {
    // Released particles: grow the wall slots (the store is allocated once, indices are stable).
    wall_keys_.resize(kWallSlots * count, 0);
    wall_histories_.resize(kWallSlots * count, ContactHistory{});
    count_ = count;
  }
  if (s.ext_tx.empty()) torque_sink_.resize(3 * count);
  const auto threads = static_cast<std::size_t>(omp_get_num_threads());
  while (scratch_.size() < threads) scratch_.push_back(std::make_unique<ThreadScratch>());
  recorder_.begin_step();
}

void ContactModel::particle_pairs(particles::ParticleStore& s, ThreadScratch& w, double dt,
                                  double t) {
  (void)t;
  const bool spin = s.tracks_rotation();
  const int nm = materials_.size();
  const double added = settings_.added_mass_density;
  for (std::size_t i = w.begin; i < w.end; ++i) {
    const std::size_t begin = list_.row_begin(i), end = list_.row_end(i);
    if (begin == end) continue;
    const Vec3 xi(s.x[i], s.y[i], s.z[i]);
    const Vec3 vi(s.vx[i], s.vy[i], s.vz[i]);
    const Vec3 wi = spin ? Vec3(s.wx[i], s.wy[i], s.wz[i]) : Vec3::Zero();
    const double ai = s.radius[i];
    const double mi = (s.density[i] + added) * sphere_volume(ai);
    const int mat_i = particle_material(i);
    ForceTorqueSum sum_i;
    for (std::size_t k = begin; k < end; ++k) {
      const auto j = static_cast<std::size_t>(list_.partner(k));
      const Vec3 gap(s.x[j] - xi.x(), s.y[j] - xi.y(), s.z[j] - xi.z());
      const double aj = s.radius[j];
      const double reach = ai + aj;
      const double d2 = gap.squaredNorm();
      if (d2 >= reach * reach) {
        if (list_.touching(k)) {  // (the history of a pair not touching is zero)
          list_.touching(k) = 0;
          list_.history(k) = ContactHistory{};
        }
        continue;
      }
      const bool touching = list_.touching(k) != 0;
      ContactHistory& history = list_.history(k);
      const double d = std::sqrt(d2);
      const Vec3 n = gap / d;
      const Vec3 vj(s.vx[j], s.vy[j], s.vz[j]);
      const Vec3 wj = spin ? Vec3(s.wx[j], s.wy[j], s.wz[j]) : Vec3::Zero();
      const double mj = (s.density[j] + added) * sphere_volume(aj);
      ContactKinematics kin;
      kin.normal = n;
      kin.overlap = reach - d;
      kin.relative_velocity = vi - vj + (ai * wi + aj * wj).cross(n);
      kin.relative_spin = wi - wj;
      kin.effective_radius = ai * aj / reach;
      kin.effective_mass = mi * mj / (mi + mj);
      const PairCoefficients& c =
          coefficients_[static_cast<std::size_t>(mat_i * nm + particle_material(j))];
      if (!touching && (recorder_.is_analytic(i) || recorder_.is_analytic(j))) {
        const double un = kin.relative_velocity.dot(n);
        const double ut = (kin.relative_velocity - un * n).norm();
        const Vec3 point = xi + (ai - 0.5 * kin.overlap) * n;
        if (recorder_.is_analytic(i)) {
          w.events.push_back({i, s.id[j], un, ut, point, -1, -1, {}});
        }
        if (recorder_.is_analytic(j)) {
          w.events.push_back({j, s.id[i], un, ut, point, -1, -1, {}});
        }
      }
      const ContactResult r = evaluate_contact(c, kin, history, !touching, dt);
      list_.touching(k) = 1;
      // Torques a n × F_t ± M_r, component by component (see ForceTorqueSum).
      const Vec3& ft = r.tangential_force;
      const double cx = n.y() * ft.z() - n.z() * ft.y(), cy = n.z() * ft.x() - n.x() * ft.z(),
                   cz = n.x() * ft.y() - n.y() * ft.x();
      const Vec3& mr = r.rolling_torque;
      sum_i.add(r.force.x(), r.force.y(), r.force.z(), ai * cx + mr.x(), ai * cy + mr.y(),
                ai * cz + mr.z());
      w.add(j, -r.force.x(), -r.force.y(), -r.force.z(), aj * cx - mr.x(), aj * cy - mr.y(),
            aj * cz - mr.z());
      w.energy += r.elastic_energy;
      ++w.contacts;
    }
    w.add(i, sum_i.force(), sum_i.torque());
  }
}

void ContactModel::particle_walls(particles::ParticleStore& s, ThreadScratch& w, double dt,
                                  double t) {
  (void)t;
  if (walls_.empty()) return;
  constexpr int kFound = 16;
  if (settings_.wall_search == WallSearch::every_wall) {
    for (std::size_t i = w.begin; i < w.end; ++i) {
      const Vec3 xi(s.x[i], s.y[i], s.z[i]);
      WallContact found[kFound];
      int n = 0;
      for (std::size_t wall = 0; wall < walls_.size() && n < kFound; ++wall) {
        n += find_wall_contacts(wall, xi, s.radius[i], found + n, kFound - n);
      }
      wall_contacts_of(s, w, dt, i, found, n);
    }
    return;
  }
  const std::size_t last_row = wall_list_.first_row_from(w.end);
  for (std::size_t r = wall_list_.first_row_from(w.begin); r < last_row; ++r) {
    const std::size_t i = wall_list_.row_particle(r);
    const Vec3 xi(s.x[i], s.y[i], s.z[i]);
    WallContact found[kFound];
    int n = 0;
    for (const std::int32_t* wall = wall_list_.walls_begin(r);
         wall != wall_list_.walls_end(r) && n < kFound; ++wall) {
      n += find_wall_contacts(static_cast<std::size_t>(*wall), xi, s.radius[i], found + n,
                              kFound - n);
    }
    wall_contacts_of(s, w, dt, i, found, n);
  }
}

// The forces of the wall contacts `found` of particle i, and their histories.
void ContactModel::wall_contacts_of(particles::ParticleStore& s, ThreadScratch& w, double dt,
                                    std::size_t i, const WallContact* found, int n) {
  std::uint64_t* keys = wall_keys_.data() + kWallSlots * i;
  ContactHistory* histories = wall_histories_.data() + kWallSlots * i;
  if (n == 0) {
    std::fill_n(keys, kWallSlots, 0);
    return;
  }
  const bool spin = s.tracks_rotation();
  const int nm = materials_.size();
  const double added = settings_.added_mass_density;
  const double ai = s.radius[i];
  const Vec3 vi(s.vx[i], s.vy[i], s.vz[i]);
  const Vec3 wi = spin ? Vec3(s.wx[i], s.wy[i], s.wz[i]) : Vec3::Zero();
  const double mi = (s.density[i] + added) * sphere_volume(ai);
  const int mat_i = particle_material(i);
  std::uint64_t new_keys[kWallSlots] = {};
  ContactHistory new_histories[kWallSlots];
  bool old_used[kWallSlots] = {};
  ForceTorqueSum sum_i;
  for (int k = 0; k < n; ++k) {
    const WallContact& c = found[k];
    const std::size_t wall = wall_of_key(c.key);
    // The contact's history: the same feature as before, else a feature of the same wall
    // that is no longer touched (the sphere slid from one triangle onto the next), else new.
    int slot = -1;
    for (int m = 0; m < kWallSlots; ++m) {
      if (keys[m] == c.key) slot = m;
    }
    if (slot < 0) {
      for (int m = 0; m < kWallSlots && slot < 0; ++m) {
        if (keys[m] == 0 || old_used[m] || wall_of_key(keys[m]) != wall) continue;
        bool still_touched = false;
        for (int q = 0; q < n; ++q) still_touched = still_touched || found[q].key == keys[m];
        if (!still_touched) slot = m;
      }
    }
    ContactHistory history;
    if (slot >= 0) {
      history = histories[slot];
      old_used[slot] = true;
    }
    const Placement& place = placements_[wall];
    ContactKinematics kin;
    kin.normal = c.normal;
    kin.overlap = c.overlap;
    kin.relative_velocity = vi + (ai * wi).cross(c.normal) - place.velocity_at(c.contact_point);
    kin.relative_spin = wi - place.angular_velocity();
    kin.effective_radius = ai;
    kin.effective_mass = mi;
    const PairCoefficients& pc =
        coefficients_[static_cast<std::size_t>(mat_i * nm + walls_[wall].material)];
    if (slot < 0) {
      const double un = kin.relative_velocity.dot(c.normal);
      const double ut = (kin.relative_velocity - un * c.normal).norm();
      const bool wear = walls_[wall].record_wear && c.triangle >= 0;
      if (recorder_.is_analytic(i) || wear) {
        w.events.push_back({i, wall_partner_id(static_cast<int>(wall)), un, ut, c.contact_point,
                            wear ? static_cast<int>(wall) : -1, c.triangle, c.barycentric});
      }
    }
    const ContactResult r = evaluate_contact(pc, kin, history, slot < 0, dt);
    sum_i.add(r.force, (ai * c.normal).cross(r.tangential_force) + r.rolling_torque);
    w.wall_forces[wall] -= r.force;
    w.energy += r.elastic_energy;
    ++w.wall_contacts;
    if (k < kWallSlots) {
      new_keys[k] = c.key;
      new_histories[k] = history;
    }
  }
  std::copy_n(new_keys, kWallSlots, keys);
  std::copy_n(new_histories, kWallSlots, histories);
  w.add(i, sum_i.force(), sum_i.torque());
}

void ContactModel::compute(particles::ParticleStore& s, std::size_t count, double t) {
#pragma omp single
  prepare_step(s, count, t);
  update_lists(s, count, t);

  const auto threads = static_cast<std::size_t>(omp_get_num_threads());
  const auto thread = static_cast<std::size_t>(omp_get_thread_num());
  ThreadScratch& w = *scratch_[thread];
  w.begin = count * thread / threads;
  w.end = count * (thread + 1) / threads;
  w.spill_end = w.end;
  if (settings_.particle_contacts) {
    for (std::size_t i = w.begin; i < w.end; ++i) {
      if (list_.row_end(i) > list_.row_begin(i)) {  // rows sorted by partner: the last is largest
        const auto last = static_cast<std::size_t>(list_.partner(list_.row_end(i) - 1));
        w.spill_end = std::max(w.spill_end, last + 1);
      }
    }
  }
  w.spill.assign(6 * (w.spill_end - w.end), 0.0);
  w.out[0] = s.ext_fx.data();
  w.out[1] = s.ext_fy.data();
  w.out[2] = s.ext_fz.data();
  const bool torques = !s.ext_tx.empty();
  for (int k = 0; k < 3; ++k) {  // without torques in the store: into the model's sink
    w.out[3 + k] = torques ? (k == 0   ? s.ext_tx
                              : k == 1 ? s.ext_ty
                                       : s.ext_tz)
                                 .data()
                           : torque_sink_.data() + static_cast<std::size_t>(k) * count;
  }
  for (double* out : w.out) std::fill(out + w.begin, out + w.end, 0.0);
  w.events.clear();
  w.wall_forces.assign(walls_.size(), Vec3::Zero());
  w.energy = 0;
  w.contacts = w.wall_contacts = 0;
  const double dt = dt_;
  if (settings_.particle_contacts) particle_pairs(s, w, dt, t);
  particle_walls(s, w, dt, t);
#pragma omp barrier
  // The other threads' spills into this thread's particles, in thread order (deterministic).
  for (std::size_t th = 0; th < threads; ++th) {
    const ThreadScratch& o = *scratch_[th];
    const std::size_t from = std::max(w.begin, o.end), to = std::min(w.end, o.spill_end);
    for (std::size_t i = from; i < to; ++i) {
      const double* f = o.spill.data() + 6 * (i - o.end);
      for (int k = 0; k < 6; ++k) w.out[k][i] += f[k];
    }
  }
#pragma omp single
  {
    // Serial: the few events of the step, the totals. Thread order: deterministic.
    contacts_ = wall_contacts_ = 0;
    elastic_energy_ = 0;
    wall_forces_.assign(walls_.size(), Vec3::Zero());
    for (std::size_t th = 0; th < threads; ++th) {
      const ThreadScratch& sc = *scratch_[th];
      contacts_ += sc.contacts + sc.wall_contacts;
      wall_contacts_ += sc.wall_contacts;
      elastic_energy_ += sc.energy;
      for (std::size_t k = 0; k < walls_.size(); ++k) wall_forces_[k] += sc.wall_forces[k];
      for (const ContactEvent& e : sc.events) {
        if (e.wall >= 0 && e.triangle >= 0) {
          // Impact wear, thesis Eq. (A.3): ρ_p d_p U_n / A_face to the face's nodes.
          const TriangleSurface& surface = *walls_[static_cast<std::size_t>(e.wall)].surface;
          const auto tri = static_cast<std::size_t>(e.triangle);
          const double amount = s.density[e.particle] * 2 * s.radius[e.particle] *
                                std::max(0.0, e.normal_velocity) / surface.area(tri);
          auto& wear = wear_[static_cast<std::size_t>(e.wall)];
          for (int k = 0; k < 3; ++k) {
            wear[static_cast<std::size_t>(surface.triangle(tri)[k])] +=
                amount * e.barycentric[static_cast<std::size_t>(k)];
          }
          ++wall_impacts_;
        }
        if (recorder_.is_analytic(e.particle)) {
          ImpactRecord r;
          r.time = t;
          r.particle_id = s.id[e.particle];
          r.partner_id = e.partner;
          r.normal_velocity = e.normal_velocity;
          r.tangential_velocity = e.tangential_velocity;
          r.position = Vec3(s.x[e.particle], s.y[e.particle], s.z[e.particle]);
          r.contact_point = e.contact_point;
          recorder_.put(e.particle, r);
        }
      }
    }
    recorder_.end_step();
  }
}

ContactModel::Overlap ContactModel::largest_overlap(const particles::ParticleStore& s,
                                                    std::size_t count, double t,
                                                    double tolerance) const {
  Overlap worst;
  auto consider = [&](double overlap, double radius, std::int64_t p, std::int64_t q) {
    const double rel = overlap / radius;
    if (rel > tolerance) ++worst.count_above;
    if (rel > worst.relative) worst = {rel, overlap, p, q, worst.count_above};
  };
  if (settings_.particle_contacts) {
    NeighbourList list;
    list.build(s, count, 0.0);
    for (std::size_t i = 0; i < count; ++i) {
      for (std::size_t k = list.row_begin(i); k < list.row_end(i); ++k) {
        const auto j = static_cast<std::size_t>(list.partner(k));
        const double d = Vec3(s.x[j] - s.x[i], s.y[j] - s.y[i], s.z[j] - s.z[i]).norm();
        const double overlap = s.radius[i] + s.radius[j] - d;
        if (overlap > 0) consider(overlap, std::min(s.radius[i], s.radius[j]), s.id[i], s.id[j]);
      }
    }
  }
  if (!walls_.empty()) {
    ContactModel& self = const_cast<ContactModel&>(*this);  // placements of time t (serial)
    self.place_walls(t);
    const double a_max = largest_radius(s.radius.data(), count);
    for (Wall& w : self.walls_) {
      if (w.kind == WallKind::triangles &&
          (!w.surface->has_grid() || w.surface->grid_reach() < a_max)) {
        w.surface->build_grid(1.05 * a_max);
      }
    }
    WallContact found[16];
    for (std::size_t i = 0; i < count; ++i) {
      const Vec3 x(s.x[i], s.y[i], s.z[i]);
      for (std::size_t w = 0; w < walls_.size(); ++w) {
        const int n = find_wall_contacts(w, x, s.radius[i], found, 16);
        for (int k = 0; k < n; ++k) {
          consider(found[k].overlap, s.radius[i], s.id[i], wall_partner_id(static_cast<int>(w)));
        }
      }
    }
  }
  return worst;
}

void ContactModel::check_initial_overlaps(const particles::ParticleStore& s, std::size_t count,
                                          double t, double tolerance,
                                          const std::string& where) const {
  const Overlap o = largest_overlap(s, count, t, tolerance);
  if (o.relative <= tolerance) return;
  const std::string partner = o.partner >= 0 ? fmt::format("particle {}", o.partner)
                                             : fmt::format("wall {}", -1 - o.partner);
  throw core::InputError(
      where, fmt::format("{} initial overlap{} above the tolerance of {} × radius; the largest is "
                         "{:.4g} m ({:.3g} × radius) between particle {} and {}: move the "
                         "particles apart (or raise the tolerance)",
                         o.count_above, o.count_above == 1 ? "" : "s", tolerance, o.overlap,
                         o.relative, o.particle, partner));
}

double ContactModel::shortest_contact_duration(const particles::ParticleStore& s, std::size_t count,
                                               double max_speed) const {
  if (count == 0) return std::numeric_limits<double>::infinity();
  // t_c grows with a and ρ (t_c ∝ ρ^{2/5} a E*^{-2/5} v^{-1/5}): the smallest, lightest particle
  // of each material against every material present is the shortest contact.
  const int nm = materials_.size();
  std::vector<double> a_min(static_cast<std::size_t>(nm), 1e300),
      rho_min(static_cast<std::size_t>(nm), 1e300);
  std::vector<bool> present(static_cast<std::size_t>(nm), false);
  for (std::size_t i = 0; i < count; ++i) {
    const auto m = static_cast<std::size_t>(particle_material(i));
    a_min[m] = std::min(a_min[m], s.radius[i]);
    rho_min[m] = std::min(rho_min[m], effective_mass_density(s.density[i]));
    present[m] = true;
  }
  double shortest = std::numeric_limits<double>::infinity();
  auto consider = [&](const PairCoefficients& c, double radius, double mass) {
    const double tc = c.law.visit(
        [&](auto law) { return decltype(law)::contact_duration(c, radius, mass, max_speed); });
    shortest = std::min(shortest, tc);
  };
  for (int i = 0; i < nm; ++i) {
    if (!present[static_cast<std::size_t>(i)]) continue;
    const double a = a_min[static_cast<std::size_t>(i)];
    const double m = rho_min[static_cast<std::size_t>(i)] * sphere_volume(a);
    if (settings_.particle_contacts) {
      for (int j = 0; j < nm; ++j) {
        if (present[static_cast<std::size_t>(j)]) consider(coefficients(i, j), 0.5 * a, 0.5 * m);
      }
    }
    for (const Wall& w : walls_) consider(coefficients(i, w.material), a, m);
  }
  return shortest;
}

void ContactModel::check_time_step(const particles::ParticleStore& s, std::size_t count,
                                   double time_step, double max_speed,
                                   const std::string& where) const {
  const double tc = shortest_contact_duration(s, count, max_speed);
  if (time_step <= tc / 15.0) return;
  throw core::InputError(
      where, fmt::format("the time step {:.4g} s is above the contact limit: the shortest contact "
                         "at the largest impact speed {} m/s lasts {:.4g} s, and thesis §A.2 "
                         "needs at least 15 steps per contact (time step ≤ {:.4g} s)",
                         time_step, max_speed, tc, tc / 15.0));
}

}  // namespace riley::dem
