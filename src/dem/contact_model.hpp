#pragma once
// The DEM contact model of Riley (thesis Eq. A.1): the sum of the contact forces of the
// neighbouring particles (switched by ξ_C) and walls, as an ExternalForces of the particle
// engine (particles/mre_integrator.hpp) or of the velocity-Verlet DEM integrator
// (velocity_verlet.hpp).
//
// Each call of compute(store, count, t):
//   1. rebuilds the Verlet list if needed (neighbour_list.hpp),
//   2. loops over the pairs (OpenMP: thread k of T takes the particles [k n/T, (k+1) n/T) and
//      adds into their forces directly, into a small spill buffer for partners beyond its share;
//      no race, and the result does not depend on timing),
//   3. loops over the particles near walls and their walls (the wall neighbour list,
//      wall_neighbour_list.hpp, rebuilt with the Verlet list; a particle's walls are handled by
//      one thread),
//   4. adds the spills into store.ext_fx..ext_tz,
//   5. records impacts of analytic particles (impacts.hpp) and impact wear on triangulated walls
//      (thesis Eq. A.3: ΔW = ρ_p d_p U_n / A_face, spread to the face's nodes with the
//      triangle's shape functions).
// The tangential histories advance by dt = t − t_previous (0 at the first call).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "dem/contact_law.hpp"
#include "dem/hertz_theory.hpp"
#include "dem/impacts.hpp"
#include "dem/materials.hpp"
#include "dem/neighbour_list.hpp"
#include "dem/wall_neighbour_list.hpp"
#include "dem/walls.hpp"
#include "particles/mre_integrator.hpp"

namespace riley::dem {

// How a step finds the particle–wall contacts.
enum class WallSearch {
  neighbour_list,  // only the walls in each particle's wall neighbour list (the default)
  every_wall,      // every particle against every wall (the reference for the tests)
};

struct ContactModelSettings {
  ContactSettings contact;
  bool particle_contacts = true;  // ξ_C of thesis Eq. (A.1)
  // Verlet skin (m); 0: 0.2 × the largest particle radius (thesis §A.2: "a tolerance tuned to
  // optimize the computational cost").
  double skin = 0;
  // Density added to ρ_p in the contact's effective mass (ρ_f/2 when the particle engine treats
  // the added mass implicitly: the contact then sees the inertia m_p + m_f/2 of Eq. A.2).
  double added_mass_density = 0;
  WallSearch wall_search = WallSearch::neighbour_list;
};

class ContactModel final : public particles::ExternalForces {
 public:
  ContactModel(MaterialTable materials, const ContactModelSettings& settings);
  ~ContactModel() override;

  // Adds a wall; returns its index (partner id −1 − index in impact records).
  int add_wall(Wall wall);
  // Material of each particle (store index); default 0.
  void set_particle_materials(std::vector<int> materials);
  // Analytic particles: flags[i] != 0 marks store index i.
  void set_analytic_particles(std::vector<std::uint8_t> flags);

  bool has_torques() const override { return true; }
  void compute(particles::ParticleStore& particles, std::size_t count, double t) override;

  // ---- what the last compute() found ---------------------------------------------------------
  std::size_t contact_count() const { return contacts_; }  // touching pairs + wall contacts
  std::size_t wall_contact_count() const { return wall_contacts_; }
  double elastic_energy() const { return elastic_energy_; }  // stored in the springs (J)
  Vec3 wall_force(int wall) const;  // force of the particles on the wall (N)
  const NeighbourList& neighbours() const { return list_; }
  const WallNeighbourList& wall_neighbours() const { return wall_list_; }
  long compute_count() const { return computes_; }

  // ---- records --------------------------------------------------------------------------------
  const ImpactRecorder& impacts() const { return recorder_; }
  ImpactRecorder& impacts() { return recorder_; }
  // Accumulated impact wear per vertex of a triangulated wall (empty otherwise).
  const std::vector<double>& wear(int wall) const;
  long wall_impact_count() const { return wall_impacts_; }

  // ---- setup and checks ------------------------------------------------------------------------
  const std::vector<Wall>& walls() const { return walls_; }
  const MaterialTable& materials() const { return materials_; }
  const ContactModelSettings& settings() const { return settings_; }
  const PairCoefficients& coefficients(int material_a, int material_b) const;
  int particle_material(std::size_t i) const {
    return i < particle_material_.size() ? particle_material_[i] : 0;
  }
  double effective_mass_density(double density) const {
    return density + settings_.added_mass_density;
  }

  // Largest overlap (relative to the smaller radius) among particles [0, count) and walls at
  // time t, with what it is between. For the check before a run.
  struct Overlap {
    double relative = 0;  // δ / min(a_i, a_j)
    double overlap = 0;   // δ (m)
    std::int64_t particle = -1;
    std::int64_t partner = -1;  // particle id or wall_partner_id
    std::size_t count_above = 0;
  };
  Overlap largest_overlap(const particles::ParticleStore& s, std::size_t count, double t,
                          double tolerance) const;
  // Throws core::InputError (where = `where`) if some overlap exceeds `tolerance` × radius.
  void check_initial_overlaps(const particles::ParticleStore& s, std::size_t count, double t,
                              double tolerance, const std::string& where) const;

  // Shortest contact duration among the particles [0, count) and walls at the impact speed
  // `max_speed` (Hertz: Eq. in hertz_theory.hpp; linear: independent of the speed).
  double shortest_contact_duration(const particles::ParticleStore& s, std::size_t count,
                                   double max_speed) const;
  // Throws core::InputError if `time_step` > shortest contact / 15 (thesis §A.2), naming both.
  void check_time_step(const particles::ParticleStore& s, std::size_t count, double time_step,
                       double max_speed, const std::string& where) const;

 private:
  struct ThreadScratch;
  struct WallContact;
  int find_wall_contacts(std::size_t wall_index, const Vec3& x, double radius, WallContact* out,
                         int capacity) const;
  void place_walls(double t);
  void prepare_step(const particles::ParticleStore& s, std::size_t count, double t);
  void update_lists(const particles::ParticleStore& s, std::size_t count, double t);
  void wall_contacts_of(particles::ParticleStore& s, ThreadScratch& scratch, double dt,
                        std::size_t i, const WallContact* found, int n);
  void particle_pairs(particles::ParticleStore& s, ThreadScratch& scratch, double dt, double t);
  void particle_walls(particles::ParticleStore& s, ThreadScratch& scratch, double dt, double t);
  void finish_step(double t);

  MaterialTable materials_;
  ContactModelSettings settings_;
  std::vector<PairCoefficients> coefficients_;  // materials × materials
  std::vector<Wall> walls_;
  std::vector<Placement> placements_;  // of each wall at the current step
  std::vector<WallFrame> frames_;      // planes' and cylinders' world point and direction
  std::vector<int> particle_material_;
  std::vector<std::vector<double>> wear_;

  NeighbourList list_;
  WallNeighbourList wall_list_;
  DisplacementTracker wall_list_moves_;  // without particle contacts (no Verlet list)
  double skin_ = 0;
  std::size_t count_ = 0;
  double previous_time_ = 0;
  double dt_ = 0;
  long computes_ = 0;
  std::vector<std::unique_ptr<ThreadScratch>> scratch_;
  std::vector<double> torque_sink_;  // torques when the store keeps none (3 × count)

  // Wall contact states: up to kWallSlots per particle.
  static constexpr int kWallSlots = 8;
  std::vector<std::uint64_t> wall_keys_;  // 0: empty
  std::vector<ContactHistory> wall_histories_;

  ImpactRecorder recorder_;
  std::size_t contacts_ = 0, wall_contacts_ = 0;
  long wall_impacts_ = 0;
  double elastic_energy_ = 0;
  std::vector<Vec3> wall_forces_;
};

}  // namespace riley::dem
