// Unit tests of the fluid solver's building blocks: τ definitions, Bossak coefficients,
// quadrature, the sparsity pattern, the assembly partition, the expression evaluator, rheology and
// the element kernel's Galerkin blocks against hand-computed P1 matrices.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "core/error.hpp"
#include "fem/bossak.hpp"
#include "fem/element_partition.hpp"
#include "fem/expression.hpp"
#include "fem/navier_stokes_kernel.hpp"
#include "fem/quadrature.hpp"
#include "fem/rheology.hpp"
#include "fem/sparse_matrix.hpp"
#include "fem/stabilization.hpp"
#include "mesh/box_mesh.hpp"
#include "mesh/simplex_geometry.hpp"
#include "reference_kernel.hpp"

namespace fem = riley::fem;
using riley::Mat3;

TEST(Stabilization, TauLimitsMatchEquations440And441) {
  const double h = 0.1, nu = 1e-3;
  // Diffusive limit (a = 0): τ₁ = h²/(c₁ν), τ₂ = ν (exact algebra, rounding only).
  EXPECT_NEAR(fem::tau1(nu, 0.0, h), h * h / (4.0 * nu), 1e-12);
  EXPECT_NEAR(fem::tau2(fem::tau1(nu, 0.0, h), h), nu, 1e-15);
  // Convective limit (ν = 0): τ₁ = h/(c₂|a|), τ₂ = c₂|a|h/c₁.
  EXPECT_NEAR(fem::tau1(0.0, 3.0, h), h / (2.0 * 3.0), 1e-15);
  EXPECT_NEAR(fem::tau2(fem::tau1(0.0, 3.0, h), h), 2.0 * 3.0 * h / 4.0, 1e-15);
  // Both: the root of the sum of squares of the inverses.
  const double expected = 1.0 / std::hypot(4.0 * nu / (h * h), 2.0 * 3.0 / h);
  EXPECT_NEAR(fem::tau1(nu, 3.0, h), expected, 1e-15);
  // Dynamic: harmonic combination with Δt (Eq. 4.39).
  EXPECT_NEAR(fem::tau1_dynamic(2.0, 1.0), 2.0 / 3.0, 1e-15);
}

// y' = λ y with the Bossak scheme (M = 1, C = −λ): y^{n+1} = g^n / (m − λ). The first step is
// backward Euler, as in the fluid solver. Observed order between Δt and Δt/2 must be ≈ 2.
namespace {
double bossak_error(double lambda, double end, int steps, bool bossak_everywhere) {
  const double dt = end / steps;
  double y = 1.0, ydot = lambda;  // exact initial derivative
  for (int n = 0; n < steps; ++n) {
    const fem::BossakParameters p = (n == 0 && !bossak_everywhere)
                                        ? fem::BossakParameters::backward_euler()
                                        : fem::BossakParameters{};
    const fem::BossakCoefficients c(p, dt);
    const double g = c.history(y, ydot);
    const double next = g / (c.mass_factor - lambda);
    ydot = c.new_acceleration(next, y, ydot);
    y = next;
  }
  return std::abs(y - std::exp(lambda * end));
}
}  // namespace

TEST(Bossak, SecondOrderWithBackwardEulerStart) {
  for (const bool bossak_everywhere : {false, true}) {
    const double e1 = bossak_error(-2.0, 1.0, 40, bossak_everywhere);
    const double e2 = bossak_error(-2.0, 1.0, 80, bossak_everywhere);
    const double e3 = bossak_error(-2.0, 1.0, 160, bossak_everywhere);
    const double order1 = std::log2(e1 / e2), order2 = std::log2(e2 / e3);
    // A second-order scheme: the observed order tends to 2 (measured 1.99–2.01).
    EXPECT_NEAR(order1, 2.0, 0.1) << bossak_everywhere;
    EXPECT_NEAR(order2, 2.0, 0.05) << bossak_everywhere;
  }
}

TEST(Bossak, CoefficientsOfTheDerivedResidual) {
  const fem::BossakCoefficients c(fem::BossakParameters{}, 0.1);
  // m = (1 − α)/(γΔt) = 1.3/0.08, c = (1 − α)(1 − γ)/γ − α = 1.3·0.25 + 0.3.
  EXPECT_NEAR(c.mass_factor, 1.3 / 0.08, 1e-12);
  EXPECT_NEAR(c.acceleration_factor, 1.3 * 0.25 + 0.3, 1e-14);
  EXPECT_NEAR(fem::BossakParameters::second_order(-0.3).gamma, 0.8, 1e-15);
}

namespace {
// ∫ over the reference simplex of Π λ_i^{k_i} = d! Π k_i! / (d + Σ k_i)!, relative to |K|.
double monomial_mean(const std::vector<int>& powers) {
  const int d = static_cast<int>(powers.size()) - 1;
  double num = std::tgamma(d + 1.0);
  int total = 0;
  for (const int k : powers) {
    num *= std::tgamma(k + 1.0);
    total += k;
  }
  return num / std::tgamma(d + total + 1.0);
}
template <int Dim, typename Rule>
double apply(const Rule& rule, const std::vector<int>& powers) {
  double sum = 0.0;
  for (const auto& p : rule) {
    double v = p.weight;
    for (int i = 0; i <= Dim; ++i) v *= std::pow(p.barycentric[i], powers[i]);
    sum += v;
  }
  return sum;
}
}  // namespace

TEST(Quadrature, RulesIntegrateMonomialsExactlyUpToTheirDegree) {
  // All barycentric monomials of total degree ≤ the rule's degree, to rounding (1e-14).
  for (int degree = 0; degree <= 5; ++degree) {
    for (int a = 0; a <= degree; ++a) {
      for (int b = 0; a + b <= degree; ++b) {
        const std::vector<int> tri = {a, b, degree - a - b};
        EXPECT_NEAR(apply<2>(fem::degree5_rule<2>(), tri), monomial_mean(tri), 1e-14);
        if (degree <= 2) {
          EXPECT_NEAR(apply<2>(fem::degree2_rule<2>(), tri), monomial_mean(tri), 1e-14);
        }
        for (int c = 0; a + b + c <= degree; ++c) {
          const std::vector<int> tet = {a, b, c, degree - a - b - c};
          EXPECT_NEAR(apply<3>(fem::degree5_rule<3>(), tet), monomial_mean(tet), 1e-14)
              << a << b << c;
          if (degree <= 2) {
            EXPECT_NEAR(apply<3>(fem::degree2_rule<3>(), tet), monomial_mean(tet), 1e-14);
          }
        }
      }
    }
  }
}

TEST(SparsePattern, BlockEntriesMatchColumnsAndElementLookups) {
  const auto mesh = riley::mesh::make_box_mesh(
      {{3, 2, 2}, {0, 0, 0}, {1, 1, 1}, riley::mesh::BoxSplit::kuhn_six});
  const fem::BlockPattern pattern(mesh.node_neighbours, 4);
  EXPECT_EQ(pattern.row_count(), 4 * mesh.node_count());
  EXPECT_EQ(pattern.nonzero_count(), 16 * mesh.node_neighbours.items.size());
  // entry() points at the right column, for every node pair of the graph.
  for (fem::Index r = 0; r < mesh.node_count(); ++r) {
    const auto row = mesh.node_neighbours.row(r);
    for (std::size_t k = 0; k < row.size(); ++k) {
      for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 4; ++j) {
          const std::size_t e = pattern.entry(r, static_cast<fem::Index>(k), i, j);
          ASSERT_EQ(pattern.columns()[e], row[k] * 4 + j);
          ASSERT_GE(e, static_cast<std::size_t>(pattern.row_offsets()[r * 4 + i]));
          ASSERT_LT(e, static_cast<std::size_t>(pattern.row_offsets()[r * 4 + i + 1]));
        }
      }
    }
  }
  // Adding an element matrix of ones puts, in each entry, the number of elements sharing it.
  const fem::ElementPositions positions(pattern, mesh.elements, 4);
  fem::BlockCsrMatrix matrix(pattern);
  std::vector<double> ones(16 * 16, 1.0);
  for (fem::Index e = 0; e < mesh.element_count(); ++e) {
    matrix.add_element(mesh.element_nodes(e), positions.of(e), ones.data());
  }
  // Row sums: Σ_e∋r (nodes × block) = 16 × (elements around node r).
  std::vector<double> x(pattern.row_count(), 1.0), y(pattern.row_count());
  matrix.multiply(x, y);
  for (fem::Index r = 0; r < mesh.node_count(); ++r) {
    EXPECT_DOUBLE_EQ(y[r * 4], 16.0 * static_cast<double>(mesh.node_elements.row(r).size()));
  }
}

TEST(Expression, EvaluatesArithmeticFunctionsAndVariables) {
  const auto e = fem::Expression::parse("4*0.3*y*(0.41-y)/0.41^2");
  EXPECT_NEAR(e.evaluate(0, 0.205, 0, 0), 0.3, 1e-15);
  EXPECT_FALSE(e.depends_on_time());
  const auto f = fem::Expression::parse("-2^2 + sin(pi*t)*exp(-x) + atan2(y, z) + max(1, 2)");
  EXPECT_TRUE(f.depends_on_time());
  EXPECT_NEAR(f.evaluate(1.0, 1.0, 1.0, 0.5), -4.0 + std::exp(-1.0) + std::atan2(1.0, 1.0) + 2.0,
              1e-15);
  EXPECT_NEAR(fem::Expression::parse("2^3^2").evaluate(0, 0, 0, 0), 512.0, 0.0);
  EXPECT_NEAR(fem::Expression::parse("1e-3*-x").evaluate(2, 0, 0, 0), -2e-3, 1e-18);
}

TEST(Expression, ErrorsPointAtTheCharacter) {
  auto message = [](const char* text) {
    try {
      fem::Expression::parse(text, "case.toml:3:9");
    } catch (const riley::core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("2*w").find("unknown name 'w'"), std::string::npos) << message("2*w");
  EXPECT_NE(message("2*w").find("case.toml:3:9"), std::string::npos);
  EXPECT_NE(message("sin(x").find("expected ')'"), std::string::npos) << message("sin(x");
  EXPECT_NE(message("1 +").find("character 4"), std::string::npos) << message("1 +");
  EXPECT_NE(message("pow(x)").find("2 arguments"), std::string::npos) << message("pow(x)");
  EXPECT_NE(message("x y").find("unexpected 'y'"), std::string::npos) << message("x y");
}

TEST(Rheology, RegularizedPowerLawAndHerschelBulkley) {
  fem::Rheology r;
  r.model = fem::RheologyModel::power_law;
  r.density = 1000.0;
  r.consistency = 0.5;
  r.flow_index = 0.6;
  r.regularization_rate = 1e-2;
  EXPECT_NEAR(r.kinematic_viscosity(10.0), 0.5 * std::pow(10.0, -0.4) / 1000.0, 1e-15);
  // Below γ̇₀ the viscosity is its value at γ̇₀ (continuity, Eq. 4.106).
  EXPECT_DOUBLE_EQ(r.kinematic_viscosity(1e-5), r.kinematic_viscosity(1e-2));
  r.model = fem::RheologyModel::herschel_bulkley;
  r.yield_stress = 2.0;
  EXPECT_NEAR(r.kinematic_viscosity(10.0), (0.5 * std::pow(10.0, -0.4) + 0.2) / 1000.0, 1e-15);
  // γ̇ = √(2 S:S): simple shear u = (γ y, 0, 0) has γ̇ = γ.
  Mat3 g = Mat3::Zero();
  g(0, 1) = 3.0;
  EXPECT_NEAR(fem::shear_rate(g), 3.0, 1e-15);
}

namespace {
// A tetrahedron and its geometry.
fem::ElementGeometry<3> sample_tetrahedron() {
  const std::array<riley::Vec3, 4> x = {riley::Vec3(0.1, 0.0, 0.0), riley::Vec3(1.0, 0.2, 0.1),
                                        riley::Vec3(0.3, 0.9, 0.0), riley::Vec3(0.2, 0.3, 0.8)};
  const auto grads = riley::mesh::barycentric_gradients<3>(x);
  fem::ElementGeometry<3> g;
  for (int a = 0; a < 4; ++a) g.gradients.col(a) = grads[a];
  g.volume = riley::mesh::signed_tetrahedron_volume(x[0], x[1], x[2], x[3]);
  g.size = riley::mesh::longest_edge<3>(x);
  return g;
}
}  // namespace

TEST(Kernel, MassDifferenceIsTheConsistentP1MassMatrix) {
  // OSS has no mass term in its stabilization: A(m) − A(0) = m M, M_ab = |K|(1 + δ_ab)/20.
  const auto g = sample_tetrahedron();
  fem::ElementFields<3> f;
  f.viscosity = 0.01;
  f.convection.setRandom();
  fem::KernelSettings k;
  k.stabilization = fem::Stabilization::oss;
  fem::ElementSystem<3> with_mass, without_mass;
  k.mass_factor = 7.0;
  fem::navier_stokes_element<3>(g, f, k, with_mass);
  k.mass_factor = 0.0;
  fem::navier_stokes_element<3>(g, f, k, without_mass);
  for (int a = 0; a < 4; ++a) {
    for (int b = 0; b < 4; ++b) {
      for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 4; ++j) {
          const double expected =
              (i == j && i < 3) ? 7.0 * g.volume * (a == b ? 2.0 : 1.0) / 20.0 : 0.0;
          EXPECT_NEAR(
              with_mass.matrix(a * 4 + i, b * 4 + j) - without_mass.matrix(a * 4 + i, b * 4 + j),
              expected, 1e-13);
        }
      }
    }
  }
}

TEST(Kernel, StokesBlocksMatchHandComputedP1Matrices) {
  // a = 0, steady: velocity block ν|K|[∇N^a·∇N^b δ_ij + ∂_iN^b ∂_jN^a] + τ₂|K| ∂_iN^a ∂_jN^b
  // with τ₂ = ν; pressure columns −∫N^b ∂_iN^a = −|K|/4 ∂_iN^a; continuity rows the transpose
  // with the opposite sign; pressure block τ₁|K| ∇N^a·∇N^b, τ₁ = h²/(4ν).
  const auto g = sample_tetrahedron();
  fem::ElementFields<3> f;
  const double nu = 0.3;
  f.viscosity = nu;
  fem::ElementSystem<3> s;
  fem::navier_stokes_element<3>(g, f, fem::KernelSettings{}, s);
  const double V = g.volume;
  const double t1 = g.size * g.size / (4.0 * nu);
  const auto& G = g.gradients;
  for (int a = 0; a < 4; ++a) {
    for (int b = 0; b < 4; ++b) {
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
          const double vv = nu * V * ((i == j ? G.col(a).dot(G.col(b)) : 0.0) + G(i, b) * G(j, a)) +
                            nu * V * G(i, a) * G(j, b);
          EXPECT_NEAR(s.matrix(a * 4 + i, b * 4 + j), vv, 1e-12);
        }
        EXPECT_NEAR(s.matrix(a * 4 + i, b * 4 + 3), -V / 4.0 * G(i, a), 1e-13);
        EXPECT_NEAR(s.matrix(a * 4 + 3, b * 4 + i), V / 4.0 * G(i, b), 1e-13);
      }
      EXPECT_NEAR(s.matrix(a * 4 + 3, b * 4 + 3), t1 * V * G.col(a).dot(G.col(b)), 1e-12);
    }
  }
}

TEST(Kernel, StabilizationVanishesForAnExactLinearSolution) {
  // u, p linear, a constant, f = a·∇u + ∇p (constant): the strong residual is zero, so the
  // element residual b − A U equals the Galerkin one (computed here with τ → 0 by c₁, c₂ → ∞).
  const auto g = sample_tetrahedron();
  Eigen::Matrix<double, 3, 4> u;
  Eigen::Matrix<double, 1, 4> p;
  const Mat3 grad_u = (Mat3() << 1, 2, 0, -1, 0.5, 3, 0.2, -2, -1.5).finished();  // trace 0
  const riley::Vec3 grad_p(0.3, -0.7, 1.1), a(0.4, -0.2, 0.9);
  // Node coordinates from the gradients are not needed: use the barycentric identity
  // Σ_a x_a ∇N^aᵀ = I to build nodal values of linear fields at the element's nodes.
  const std::array<riley::Vec3, 4> x = {riley::Vec3(0.1, 0.0, 0.0), riley::Vec3(1.0, 0.2, 0.1),
                                        riley::Vec3(0.3, 0.9, 0.0), riley::Vec3(0.2, 0.3, 0.8)};
  for (int k = 0; k < 4; ++k) {
    u.col(k) = grad_u * x[k];
    p(k) = grad_p.dot(x[k]);
  }
  fem::ElementFields<3> f;
  f.viscosity = 0.05;
  for (int k = 0; k < 4; ++k) {
    f.convection.col(k) = a;
    f.body_force.col(k) = grad_u * a + grad_p;
  }
  Eigen::Matrix<double, 16, 1> U;
  for (int k = 0; k < 4; ++k) {
    U.segment<3>(4 * k) = u.col(k);
    U(4 * k + 3) = p(k);
  }
  auto element_residual = [&](const fem::KernelSettings& k) {
    fem::ElementSystem<3> s;
    fem::navier_stokes_element<3>(g, f, k, s);
    Eigen::Matrix<double, 16, 1> r = s.rhs;  // r = b − A U (loop: GCC 12 warns inside Eigen's
    for (int row = 0; row < 16; ++row) {     // AVX-512 GEMV with -march=native)
      for (int col = 0; col < 16; ++col) r(row) -= s.matrix(row, col) * U(col);
    }
    return r;
  };
  auto max_difference = [](const Eigen::Matrix<double, 16, 1>& r1,
                           const Eigen::Matrix<double, 16, 1>& r2) {
    double m = 0.0;  // a loop: GCC 12 warns inside Eigen's AVX-512 reductions
    for (int k = 0; k < 16; ++k) m = std::max(m, std::abs(r1(k) - r2(k)));
    return m;
  };
  fem::KernelSettings stabilized;
  fem::KernelSettings galerkin;
  galerkin.constants = {1e12, 1e12};  // τ₁ ~ 1e-12 h: the τ₁ terms vanish; τ₂ terms ∝ ∇·u = 0
  EXPECT_LT(max_difference(element_residual(stabilized), element_residual(galerkin)), 1e-10);
  stabilized.mass_factor = 3.0;  // a transient step with history g = m u (u steady)
  galerkin.mass_factor = 3.0;
  for (int k = 0; k < 4; ++k) f.history.col(k) = 3.0 * u.col(k);
  EXPECT_LT(max_difference(element_residual(stabilized), element_residual(galerkin)), 1e-10);
  // The implicit drag σ (u − u*) with σ constant and u* linear: f = a·∇u + ∇p + σ (u − u*) is
  // linear, the ASGS residual (with σ u in r_u, σ u* in ρ_u) is zero again: the stabilized and
  // the Galerkin element residuals agree.
  stabilized.mass_factor = galerkin.mass_factor = 0.0;
  f.history.setZero();
  stabilized.implicit_drag = galerkin.implicit_drag = true;
  const double sigma = 5.0;
  const Mat3 reference_gradient = (Mat3() << 0.5, -1, 2, 0, 1, -0.4, 1.2, 0.3, 0).finished();
  for (int k = 0; k < 4; ++k) {
    f.reaction(k) = sigma;
    f.drag_reference.col(k) = reference_gradient * x[k] + riley::Vec3(0.2, -0.1, 0.3);
    f.body_force.col(k) = grad_u * a + grad_p + sigma * (u.col(k) - f.drag_reference.col(k));
  }
  EXPECT_LT(max_difference(element_residual(stabilized), element_residual(galerkin)), 1e-10);
  // Sensitivity: with the same f but no reaction term, the residual σ (u − u*) is seen by the
  // τ terms, and the two differ.
  stabilized.implicit_drag = galerkin.implicit_drag = false;
  EXPECT_GT(max_difference(element_residual(stabilized), element_residual(galerkin)), 1e-3);
  // The whole pressure gradient (set II) at a constant α_f = 0.6: f = a·∇u + ∇p/α_f makes the
  // residual with π = 1/α_f zero; with π = 1 (set I's form) it would not be.
  for (int k = 0; k < 4; ++k) {
    f.reaction(k) = 0.0;
    f.fluid_fraction(k) = 0.6;
    f.body_force.col(k) = grad_u * a + grad_p / 0.6;
  }
  stabilized.volume_averaged = galerkin.volume_averaged = true;
  stabilized.whole_pressure_gradient = galerkin.whole_pressure_gradient = true;
  EXPECT_LT(max_difference(element_residual(stabilized), element_residual(galerkin)), 1e-10);
  stabilized.whole_pressure_gradient = galerkin.whole_pressure_gradient = false;
  EXPECT_GT(max_difference(element_residual(stabilized), element_residual(galerkin)), 1e-3);
}

namespace {
template <int Dim>
void compare_with_reference(const fem::KernelSettings& settings, unsigned seed) {
  std::srand(seed);
  fem::ElementGeometry<Dim> g;
  std::array<riley::Vec3, Dim + 1> x;
  for (int a = 0; a <= Dim; ++a) x[a] = riley::Vec3::Zero();
  x[1][0] = 1.0;
  x[2][1] = 1.0;
  if constexpr (Dim == 3) x[3][2] = 1.0;
  for (int a = 0; a <= Dim; ++a) {
    for (int i = 0; i < Dim; ++i) x[a][i] += 0.2 * (std::rand() / double(RAND_MAX) - 0.5);
  }
  const auto grads = riley::mesh::barycentric_gradients<Dim>(x);
  for (int a = 0; a <= Dim; ++a) g.gradients.col(a) = grads[a].template head<Dim>();
  g.volume = Dim == 2 ? riley::mesh::signed_triangle_area(x[0], x[1], x[2])
                      : riley::mesh::signed_tetrahedron_volume(x[0], x[1], x[2], x[Dim]);
  g.size = riley::mesh::longest_edge<Dim>(x);
  fem::ElementFields<Dim> f;
  f.convection.setRandom();
  f.history.setRandom();
  f.body_force.setRandom();
  f.momentum_projection.setRandom();
  f.mass_projection.setRandom();
  f.fluid_fraction =
      0.7 * decltype(f.fluid_fraction)::Ones() + 0.2 * decltype(f.fluid_fraction)::Random();
  f.fluid_fraction_rate = 0.3;
  f.viscosity = 0.02;
  f.viscous_divergence.setRandom();
  // The particles' drag: σ of τ₁ of the size of the other terms of 1/τ₁, u* random.
  f.reaction = 4.0 * decltype(f.reaction)::Ones() + 3.0 * decltype(f.reaction)::Random();
  f.drag_reference.setRandom();
  std::vector<double> subscale(fem::degree2_rule<Dim>().size() * Dim);
  for (auto& s : subscale) s = std::rand() / double(RAND_MAX) - 0.5;
  f.old_subscale = subscale;
  fem::ElementSystem<Dim> fast, reference;
  fem::navier_stokes_element<Dim>(g, f, settings, fast);
  reference.matrix.setZero();
  reference.rhs.setZero();
  fem::testing::reference_navier_stokes_element<Dim>(g, f, settings, reference);
  double scale = 0.0, difference = 0.0;
  for (int r = 0; r < fast.size; ++r) {
    for (int c = 0; c < fast.size; ++c) {
      scale = std::max(scale, std::abs(reference.matrix(r, c)));
      difference = std::max(difference, std::abs(fast.matrix(r, c) - reference.matrix(r, c)));
    }
    scale = std::max(scale, std::abs(reference.rhs(r)));
    difference = std::max(difference, std::abs(fast.rhs(r) - reference.rhs(r)));
  }
  // Same integrals, different order of summation: agreement to rounding (1e-13 relative).
  EXPECT_LT(difference, 1e-13 * scale) << "Dim " << Dim << " seed " << seed;
}
}  // namespace

TEST(Kernel, MomentFormMatchesTermByTermQuadrature) {
  for (const auto stabilization : {fem::Stabilization::asgs, fem::Stabilization::oss}) {
    for (const bool dynamic : {false, true}) {
      for (const bool averaged : {false, true}) {
        for (const bool two_way : {false, true}) {
          fem::KernelSettings k;
          k.stabilization = stabilization;
          k.dynamic_subscales = dynamic;
          k.volume_averaged = averaged;
          k.implicit_drag = two_way;
          k.whole_pressure_gradient = two_way && averaged;
          k.mass_factor = 12.0;
          k.time_step = 0.05;
          compare_with_reference<2>(k, 11);
          compare_with_reference<3>(k, 12);
          k.mass_factor = 0.0;  // steady
          k.dynamic_subscales = false;
          compare_with_reference<2>(k, 13);
          compare_with_reference<3>(k, 14);
        }
      }
    }
  }
}

TEST(Partition, EveryElementOfEveryOwnedNodeIsVisitedByItsOwner) {
  const auto mesh = riley::mesh::make_box_mesh(
      {{8, 7, 6}, {0, 0, 0}, {1, 1, 1}, riley::mesh::BoxSplit::kuhn_six, 0.2, 5});
  for (const int threads : {1, 2, 3, 7}) {
    const fem::ElementPartition partition(mesh, threads);
    ASSERT_EQ(partition.threads(), threads);
    EXPECT_EQ(partition.node_begin(0), 0);
    EXPECT_EQ(partition.node_begin(threads), mesh.node_count());
    for (int t = 0; t < threads; ++t) {
      const auto mine = partition.elements(t);
      for (fem::Index node = partition.node_begin(t); node < partition.node_begin(t + 1); ++node) {
        for (const auto e : mesh.node_elements.row(node)) {
          ASSERT_TRUE(std::binary_search(mine.begin(), mine.end(), e)) << node << " " << e;
        }
      }
    }
    // Lexicographic box numbering: the border between ranges is one grid plane.
    EXPECT_LE(partition.duplication(), 1.0 + 0.5 * (threads - 1)) << threads;
  }
}
