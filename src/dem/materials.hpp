#pragma once
// Elastic materials of particles and walls and the effective properties of a contacting pair
// (Hertz 1882; Johnson 1985, "Contact Mechanics", §4.2 and §7.2; Mindlin 1949).
//
// For bodies 1 and 2 with Young's moduli E, Poisson ratios ν and radii R (a wall: R = ∞, m = ∞):
//   1/E* = (1 − ν1²)/E1 + (1 − ν2²)/E2              effective Young's modulus
//   1/G* = 2(2 − ν1)(1 + ν1)/E1 + 2(2 − ν2)(1 + ν2)/E2 = (2 − ν1)/G1 + (2 − ν2)/G2
//   1/R* = 1/R1 + 1/R2,   1/m* = 1/m1 + 1/m2
#include <string>
#include <vector>

namespace riley::dem {

struct Material {
  std::string name = "default";
  double young_modulus = 1e8;  // E (Pa)
  double poisson_ratio = 0.3;  // ν (−), 0 ≤ ν < 0.5
};

// What a pair of materials does at a contact besides elasticity.
struct PairProperties {
  double restitution = 0.9;       // e: coefficient of normal restitution, 0 < e ≤ 1
  double friction = 0.3;          // μ: Coulomb sliding friction coefficient
  double rolling_friction = 0.0;  // μ_r: rolling resistance coefficient (0: none)
};

inline double effective_young_modulus(const Material& a, const Material& b) {
  return 1.0 / ((1.0 - a.poisson_ratio * a.poisson_ratio) / a.young_modulus +
                (1.0 - b.poisson_ratio * b.poisson_ratio) / b.young_modulus);
}

inline double effective_shear_modulus(const Material& a, const Material& b) {
  return 1.0 / (2.0 * (2.0 - a.poisson_ratio) * (1.0 + a.poisson_ratio) / a.young_modulus +
                2.0 * (2.0 - b.poisson_ratio) * (1.0 + b.poisson_ratio) / b.young_modulus);
}

// Harmonic combination 1/(1/a + 1/b) of radii or masses; b = 0 stands for an infinite wall.
inline double effective_of_pair(double a, double b) {
  return b > 0 ? a * b / (a + b) : a;
}

// Materials and their pair properties: pair(i, j) = pair(j, i).
class MaterialTable {
 public:
  // Adds a material and returns its index; pairs with it start from `defaults`.
  int add(const Material& material, const PairProperties& defaults = {});
  void set_pair(int i, int j, const PairProperties& properties);

  int size() const { return static_cast<int>(materials_.size()); }
  const Material& material(int i) const { return materials_.at(static_cast<std::size_t>(i)); }
  const PairProperties& pair(int i, int j) const;
  // Index of the material with that name, or −1.
  int find(const std::string& name) const;

 private:
  std::vector<Material> materials_;
  std::vector<PairProperties> pairs_;  // row-major size() × size(), symmetric
};

}  // namespace riley::dem
