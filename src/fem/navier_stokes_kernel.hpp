#pragma once
// Element matrix and right-hand side of the P1/P1 VMS-stabilized Navier–Stokes equations, one
// Picard iteration (convection velocity a given), thesis §4.3.2 and Appendix G.
//
// Unknowns per node: Dim velocity components then the pressure (kinematic: divided by ρ);
// local dof (a, i) = a·(Dim+1) + i, i = Dim is the pressure. Test functions v = N^a e_i, q = N^a.
//
// Galerkin part (thesis Eq. (4.142) with the viscous term 2ν(∇ˢu, ∇v), see the reading notes):
//   (m u − g, v) + (a·∇u, v) + 2ν(∇ˢu, ∇v) − (p, ∇·v) + (α_f ∇·u + u·∇α_f, q)
//     = (f, v) − (∂α_f/∂t, q)
// where m u − g is the Bossak acceleration (bossak.hpp; m = g = 0 in steady mode). The
// volume-averaged form (thesis §4.8) adds −(2ν/3)(∇·u, ∇·v); α_f ≡ 1 gives back §4.3.
//
// Stabilization, with the positive (stabilizing) signs of thesis Eq. (4.146) — Appendix G prints
// them with the wrong sign (reading notes):
//   + Σ_e ∫ τ₁ (r_u(U) − ρ_u) · (a·∇v + α_f ∇q) + Σ_e ∫ τ₂ (r_p(U) − ρ_p) ∇·v
//   r_u(U) = [m u] + a·∇u + ∇p     (strong momentum operator; 2nd derivatives vanish on P1)
//   r_p(U) = α_f ∇·u + u·∇α_f
//   ASGS (thesis Eqs. (4.53)–(4.55)): [m u] included, ρ_u = f + g (+ ũⁿ/Δt), ρ_p = −∂α_f/∂t
//   OSS  (thesis Eqs. (4.50)–(4.52), (4.144)): the τ terms act on the orthogonal projections
//        Π⊥ = I − Π of the residuals, with Π of the previous iterate (staggered):
//          momentum: Π⊥(r_u − f − g) = a·∇u + ∇p − π_mom, π_mom = Π(a·∇u + ∇p): m u, f and
//            g are P1 fields (f includes the nodal momentum source), Π⊥ of them is 0 (exactly
//            for the consistent Π), so [m u] is dropped and ρ_u = π_mom (+ ũⁿ/Δt);
//          mass: Π⊥(r_p + ∂α_f/∂t) = r_p − (π_mass − ∂α_f/∂t), π_mass = Π(α_f ∇·u + u·∇α_f
//            + ∂α_f/∂t): ∂α_f/∂t is constant per element, not a P1 field, so it stays in the
//            projected residual; ρ_p = π_mass − ∂α_f/∂t.
// The viscous term ∇·(2ν∇ˢu) of the strong residual vanishes inside P1 elements; optionally it
// is reconstructed from the L²-projected viscous stress of the previous iterate (Jansen,
// Collis, Whiting & Shakib 1999) and enters ρ_u (ASGS): this removes the O(τ₁νΔu) pressure
// boundary layer of P1 residual-based stabilization.
// τ₁, τ₂ of Eqs. (4.40)–(4.41) are evaluated at each quadrature point with |a| there.
//
// Dynamic subscales (thesis Eqs. (4.36)–(4.39), (4.48)): τ₁ → τ₁,t = (1/Δt + 1/τ₁)⁻¹ in the
// τ₁ terms, ũⁿ/Δt joins ρ_u, and for ASGS the Galerkin term (∂ũ/∂t, v) is kept. With
// ũⁿ⁺¹ = τ₁,t (R_u + ũⁿ/Δt), R_u = f + g (+ the reconstructed viscous term) − r_u(U) (backward
// Euler for the subscale; the same R_u as in the τ₁ terms and in updated_subscale), it is
//   (∂ũ/∂t, v) = (τ₁,t/Δt) (R_u, v) − (τ₁,t/(τ₁ Δt)) (ũⁿ, v),
// treated implicitly (derived here; for OSS it vanishes because ũ ⊥ the FE space).
//
// Semi-implicit drag exchange (two-way coupling, `implicit_drag`): the particles' force
// s ≈ −K (u − v̄) enters f explicitly, computed with the velocity u* the particles saw (the
// `drag_reference`); the change of that force over the step is linearized, a reaction term
//   (σ (u − u*), v),   σ = K/(α_f ρ_f) (the `reaction` of τ₁),
// so that f − σ (u − u*) ≈ g − K (u − v̄)/(α_f ρ_f) at the new velocity. For ASGS it is part of
// the strong operator as well, r_u(U) += σ u and ρ_u += σ u* (Codina 2001's reaction term; also
// in R_u of the dynamic subscales and updated_subscale). For OSS it enters the Galerkin part
// only: σ u is not a P1 field, and Π⊥ of σ (u − u*) is of the size of the projection error of
// a term that vanishes in a steady state; τ₁ has σ all the same.
//
// The whole pressure gradient (`whole_pressure_gradient`, "set II" of two-way coupling): the
// fluid feels −∇p instead of −α_f ∇p (it receives the particles' stress force back instead), so
// Eq. (4.131) divided by α_f ρ_f has (1/α_f) ∇p. It is written −(p, ∇·v) + ((1/α_f − 1) ∇p, v):
// the boundary terms (and the outflow's natural condition) stay those of −(p, ∇·v), the second
// term vanishes where α_f = 1; the strong residual's ∇p becomes (1/α_f) ∇p, α_f interpolated at
// the quadrature point (ASGS and OSS, the OSS projection and updated_subscale alike).
#include <Eigen/Core>

#include <span>

#include "fem/quadrature.hpp"
#include "fem/stabilization.hpp"

namespace riley::fem {

enum class Stabilization { asgs, oss };

template <int Dim>
struct ElementGeometry {
  Eigen::Matrix<double, Dim, Dim + 1> gradients;  // column a = ∇N^a
  double volume = 0.0;                            // |K|
  double size = 0.0;                              // h
};

// Nodal data on one element (columns = local nodes).
template <int Dim>
struct ElementFields {
  using NodalVectors = Eigen::Matrix<double, Dim, Dim + 1>;
  using NodalScalars = Eigen::Matrix<double, 1, Dim + 1>;
  NodalVectors convection = NodalVectors::Zero();           // a: the previous Picard iterate
  NodalVectors history = NodalVectors::Zero();              // g^n of the Bossak scheme (0: steady)
  NodalVectors body_force = NodalVectors::Zero();           // f at t^{n+1} (m/s²)
  NodalScalars fluid_fraction = NodalScalars::Ones();       // α_f
  double fluid_fraction_rate = 0.0;                         // ∂α_f/∂t on the element (1/s)
  NodalScalars reaction = NodalScalars::Zero();             // σ of τ₁ (stabilization.hpp) (1/s)
  NodalVectors drag_reference = NodalVectors::Zero();       // u* of the implicit drag (m/s)
  NodalVectors momentum_projection = NodalVectors::Zero();  // π_mom (OSS)
  NodalScalars mass_projection = NodalScalars::Zero();      // π_mass, with ∂α_f/∂t (OSS)
  double viscosity = 0.0;  // ν (effective, element constant) (m²/s)
  // ∇·(2ν∇ˢu) reconstructed from the projected viscous stress (constant on the element), the
  // viscous term P1 residuals lack; zero when the reconstruction is off.
  Eigen::Matrix<double, Dim, 1> viscous_divergence = Eigen::Matrix<double, Dim, 1>::Zero();
  // Dynamic subscales: ũⁿ at the quadrature points of degree2_rule (Dim values each), or empty.
  std::span<const double> old_subscale;
};

struct KernelSettings {
  Stabilization stabilization = Stabilization::asgs;
  bool dynamic_subscales = false;
  bool volume_averaged = false;  // adds −(2ν/3)(∇·u, ∇·v) (thesis Eq. 4.142)
  double mass_factor = 0.0;      // m (0: steady)
  double time_step = 0.0;        // Δt (dynamic subscales)
  bool implicit_drag = false;    // adds (σ (u − u*), v) (semi-implicit drag exchange)
  bool whole_pressure_gradient = false;  // (1/α_f) ∇p in the momentum equation (set II)
  StabilizationConstants constants{};
};

template <int Dim>
struct ElementSystem {
  static constexpr int nodes = Dim + 1;
  static constexpr int block = Dim + 1;
  static constexpr int size = nodes * block;
  Eigen::Matrix<double, size, size, Eigen::RowMajor> matrix;
  Eigen::Matrix<double, size, 1> rhs;
};

// Fills `out` with the element matrix A_e and right-hand side b_e of one Picard iteration.
//
// Implementation: on a P1 element the gradients are constant and every integrand is a
// polynomial in the barycentric coordinates times the point values of τ₁, τ₂ (which depend on
// |a| at the point). The quadrature loop therefore only accumulates a few element moments
// (Σ_q w τ a_q·∇N^a, Σ_q w τ α_q, ...); the (Dim+1)² blocks are then products of these with
// the gradients. Mass-type integrals use the exact P1 mass matrix |K|(1 + δ_ab)/((d+1)(d+2)).
// tests/fem/reference_kernel.hpp integrates every term separately; the tests compare the two.
//
// TwoWay = false compiles the kernel without the two-way terms (the implicit drag, the whole
// pressure gradient): a fluid run without particles pays nothing for them.
template <int Dim, bool TwoWay>
void navier_stokes_element_of(const ElementGeometry<Dim>& geometry,
                              const ElementFields<Dim>& fields, const KernelSettings& settings,
                              ElementSystem<Dim>& out) {
  constexpr int n = Dim + 1;
  constexpr int B = Dim + 1;
  constexpr int P = Dim;  // pressure component
  using Nodal = Eigen::Matrix<double, 1, n>;
  using Vec = Eigen::Matrix<double, Dim, 1>;
  const auto& G = geometry.gradients;
  const double h = geometry.size;
  const double nu = fields.viscosity;
  const double m = settings.mass_factor;
  const double V = geometry.volume;
  const bool asgs = settings.stabilization == Stabilization::asgs;
  const bool dynamic = settings.dynamic_subscales;
  const double m_stab = asgs ? m : 0.0;
  const Vec grad_alpha = G * fields.fluid_fraction.transpose();
  const double dalpha_dt = fields.fluid_fraction_rate;
  const double mass_scale = V / (n * (n + 1));  // M_ab = mass_scale (1 + δ_ab)
  const double mean_scale = V / n;              // ∫ N^a

  // ---- quadrature moments --------------------------------------------------------------
  Eigen::Matrix<double, n, n> galerkin_conv = Eigen::Matrix<double, n, n>::Zero();  // ∫N^a a·∇N^b
  Eigen::Matrix<double, n, n> stab_vv = Eigen::Matrix<double, n, n>::Zero();  // τ₁ terms, v-v
  Eigen::Matrix<double, n, n> dyn_vv = Eigen::Matrix<double, n, n>::Zero();  // dynamic (∂ũ/∂t, v)
  Eigen::Matrix<double, n, n> drag_vv = Eigen::Matrix<double, n, n>::Zero();  // ∫ σ N^a N^b
  Nodal tau_conv = Nodal::Zero();  // Σ w τ₁ π a·∇N^a (π: the pressure factor, 1 or 1/α_f)
  Nodal tau_alpha_op = Nodal::Zero();  // Σ w τ₁ α (m_stab N^b + a·∇N^b)
  Nodal tau2_shape = Nodal::Zero();    // Σ w τ₂ N^b
  Nodal kappa_shape = Nodal::Zero();   // Σ w κ π N^a (dynamic)
  Nodal extra_pressure = Nodal::Zero();  // Σ w (π − 1) N^a (Galerkin, whole pressure gradient)
  double tau_alpha = 0.0;              // Σ w τ₁ α π
  double tau2_alpha = 0.0;             // Σ w τ₂ α
  Eigen::Matrix<double, Dim, n> rhs_tau_conv = Eigen::Matrix<double, Dim, n>::Zero();
  Vec rhs_tau_alpha = Vec::Zero();  // Σ w τ₁ α ρ_u
  double rhs_tau2 = 0.0;            // Σ w τ₂ ρ_p
  Eigen::Matrix<double, Dim, n> rhs_dynamic = Eigen::Matrix<double, Dim, n>::Zero();

  const auto rule = degree2_rule<Dim>();
  for (std::size_t q = 0; q < rule.size(); ++q) {
    Eigen::Matrix<double, n, 1> N;
    for (int a = 0; a < n; ++a) N(a) = rule[q].barycentric[a];
    const double w = rule[q].weight * V;
    const Vec a_q = fields.convection * N;
    const double alpha_q = fields.fluid_fraction.dot(N.transpose());
    const double sigma_q = fields.reaction.dot(N.transpose());
    const double t1 = tau1(nu, a_q.norm(), h, settings.constants, sigma_q);
    const double t2 = tau2(t1, h, settings.constants);
    const double t1s = dynamic ? tau1_dynamic(t1, settings.time_step) : t1;
    const Nodal conv = a_q.transpose() * G;  // a·∇N^a at the point
    // π, the factor of ∇p in the momentum equation: 1, or 1/α_f with the whole gradient.
    const double pressure_factor =
        TwoWay && settings.whole_pressure_gradient ? 1.0 / alpha_q : 1.0;
    // The implicit drag's σ in the operator and σ u* among the forces (ASGS residual).
    const double drag_q = TwoWay && settings.implicit_drag ? sigma_q : 0.0;
    const double drag_stab = asgs ? drag_q : 0.0;
    Vec force_history = fields.body_force * N + fields.history * N;
    if (TwoWay && drag_stab != 0.0) force_history += drag_stab * (fields.drag_reference * N);

    Vec rho_u;
    double rho_p;
    if (asgs) {
      rho_u = force_history + fields.viscous_divergence;
      rho_p = -dalpha_dt;
    } else {
      rho_u = fields.momentum_projection * N;
      rho_p = fields.mass_projection.dot(N.transpose()) - dalpha_dt;
    }
    Vec old_subscale = Vec::Zero();
    if (dynamic && !fields.old_subscale.empty()) {
      for (int i = 0; i < Dim; ++i) old_subscale(i) = fields.old_subscale[q * Dim + i];
      rho_u += old_subscale / settings.time_step;
    }

    const Nodal op = (m_stab + drag_stab) * N.transpose() + conv;  // coefficient of u^b in r_u
    galerkin_conv.noalias() += w * N * conv;
    if (TwoWay && drag_q != 0.0) drag_vv.noalias() += (w * drag_q) * N * N.transpose();
    stab_vv.noalias() += (w * t1s) * conv.transpose() * op;
    tau_conv += (w * t1s * pressure_factor) * conv;
    if (TwoWay && settings.whole_pressure_gradient) {
      extra_pressure += (w * (pressure_factor - 1.0)) * N.transpose();
    }
    tau_alpha_op += (w * t1s * alpha_q) * op;
    tau_alpha += w * t1s * alpha_q * pressure_factor;
    tau2_shape += (w * t2) * N.transpose();
    tau2_alpha += w * t2 * alpha_q;
    rhs_tau_conv.noalias() += (w * t1s) * rho_u * conv;
    rhs_tau_alpha += (w * t1s * alpha_q) * rho_u;
    rhs_tau2 += w * t2 * rho_p;
    if (dynamic && asgs) {
      const double wk = w * t1s / settings.time_step;
      dyn_vv.noalias() += wk * N * ((m + drag_stab) * N.transpose() + conv);
      kappa_shape += (wk * pressure_factor) * N.transpose();
      // −κ (f + g + ∇·(2ν∇ˢu)): the same R_u as the stored subscale (updated_subscale).
      rhs_dynamic.noalias() += (-wk * (force_history + fields.viscous_divergence) +
                                (w * t1s / (t1 * settings.time_step)) * old_subscale) *
                               N.transpose();
    }
  }

  // ---- element matrix ------------------------------------------------------------------
  // Galerkin continuity weights ∫ N^a α_f = Σ_c M_ac α_c.
  Nodal alpha_mean;
  const double alpha_sum = fields.fluid_fraction.sum();
  for (int a = 0; a < n; ++a) alpha_mean(a) = mass_scale * (alpha_sum + fields.fluid_fraction(a));

  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      const double mass = mass_scale * (a == b ? 2.0 : 1.0);
      const double gab = G.col(a).dot(G.col(b));
      // Same-component velocity coupling: mass, convection, viscosity (∇N^a·∇N^b part),
      // τ₁ streamline term, dynamic-subscale term.
      const double diagonal = m * mass + galerkin_conv(a, b) + (TwoWay ? drag_vv(a, b) : 0.0) +
                              nu * V * gab + stab_vv(a, b) - dyn_vv(a, b);
      for (int i = 0; i < Dim; ++i) {
        double* row = &out.matrix(a * B + i, b * B);
        for (int j = 0; j < Dim; ++j) {
          // 2ν(∇ˢu, ∇v): ν ∂_iN^b ∂_jN^a; τ₂ (α ∂_jN^b + N^b ∂_jα) ∂_iN^a; §4.8 grad-div.
          double v = nu * V * G(i, b) * G(j, a) +
                     G(i, a) * (tau2_alpha * G(j, b) + tau2_shape(b) * grad_alpha(j));
          if (settings.volume_averaged) v -= (2.0 / 3.0) * nu * V * G(i, a) * G(j, b);
          row[j] = v + (i == j ? diagonal : 0.0);
        }
        // Pressure: −∫N^b ∂_iN^a + ∫(π − 1) N^a ∂_iN^b + τ₁ π (a·∇N^a) ∂_iN^b − dynamic
        // κ π N^a ∂_iN^b.
        row[P] = -mean_scale * G(i, a) +
                 ((TwoWay ? extra_pressure(a) : 0.0) + tau_conv(a) - kappa_shape(a)) * G(i, b);
      }
      double* prow = &out.matrix(a * B + P, b * B);
      for (int j = 0; j < Dim; ++j) {
        // Continuity ∫N^a(α ∂_jN^b + N^b ∂_jα) and τ₁ α ∂_jN^a (m_stab N^b + a·∇N^b).
        prow[j] = alpha_mean(a) * G(j, b) + mass * grad_alpha(j) + G(j, a) * tau_alpha_op(b);
      }
      prow[P] = tau_alpha * gab;
    }
  }

  // ---- right-hand side -----------------------------------------------------------------
  const Eigen::Matrix<double, Dim, n> fg = fields.body_force + fields.history;
  const Vec fg_sum = fg.rowwise().sum();
  for (int a = 0; a < n; ++a) {
    // Σ_c M_ac (f + g)_c + ∫ σ N^a u* (implicit drag).
    Vec galerkin = mass_scale * (fg_sum + fg.col(a));
    if (TwoWay && settings.implicit_drag) galerkin += fields.drag_reference * drag_vv.col(a);
    for (int i = 0; i < Dim; ++i) {
      out.rhs(a * B + i) =
          galerkin(i) + rhs_tau_conv(i, a) + G(i, a) * rhs_tau2 + rhs_dynamic(i, a);
    }
    out.rhs(a * B + P) = -mean_scale * dalpha_dt + G.col(a).dot(rhs_tau_alpha);
  }
}

// A_e and b_e (navier_stokes_element_of), with the two-way terms only when they are asked for.
template <int Dim>
void navier_stokes_element(const ElementGeometry<Dim>& geometry, const ElementFields<Dim>& fields,
                           const KernelSettings& settings, ElementSystem<Dim>& out) {
  if (settings.implicit_drag || settings.whole_pressure_gradient) {
    navier_stokes_element_of<Dim, true>(geometry, fields, settings, out);
  } else {
    navier_stokes_element_of<Dim, false>(geometry, fields, settings, out);
  }
}

// The subscale ũⁿ⁺¹ at quadrature point q after a converged step (dynamic subscales):
//   ASGS: ũ = τ₁,t (f + g − r_u(U) + ũⁿ/Δt),   OSS: ũ = τ₁,t (π_mom − r_u(U) + ũⁿ/Δt),
// with r_u(U) = [m u] + a·∇u + π∇p (+ σ u, and σ u* among the forces, with the implicit drag),
// U given as nodal velocities and pressures.
template <int Dim>
Eigen::Matrix<double, Dim, 1> updated_subscale(const ElementGeometry<Dim>& geometry,
                                               const ElementFields<Dim>& fields,
                                               const KernelSettings& settings,
                                               const Eigen::Matrix<double, Dim, Dim + 1>& velocity,
                                               const Eigen::Matrix<double, 1, Dim + 1>& pressure,
                                               std::size_t q) {
  constexpr int n = Dim + 1;
  const auto& point = degree2_rule<Dim>()[q];
  Eigen::Matrix<double, n, 1> N;
  for (int a = 0; a < n; ++a) N(a) = point.barycentric[a];
  const Eigen::Matrix<double, Dim, 1> a_q = fields.convection * N;
  const double sigma_q = fields.reaction.dot(N.transpose());
  const double t1 = tau1(fields.viscosity, a_q.norm(), geometry.size, settings.constants, sigma_q);
  const double t1s = tau1_dynamic(t1, settings.time_step);
  const Eigen::Matrix<double, Dim, Dim> grad_u = velocity * geometry.gradients.transpose();
  const Eigen::Matrix<double, Dim, 1> grad_p = geometry.gradients * pressure.transpose();
  const double pressure_factor =
      settings.whole_pressure_gradient ? 1.0 / fields.fluid_fraction.dot(N.transpose()) : 1.0;
  Eigen::Matrix<double, Dim, 1> r_u = grad_u * a_q + pressure_factor * grad_p;
  Eigen::Matrix<double, Dim, 1> rho_u;
  if (settings.stabilization == Stabilization::asgs) {
    const double drag = settings.implicit_drag ? sigma_q : 0.0;
    r_u += (settings.mass_factor + drag) * (velocity * N);
    rho_u = fields.body_force * N + fields.history * N + fields.viscous_divergence +
            drag * (fields.drag_reference * N);
  } else {
    rho_u = fields.momentum_projection * N;
  }
  Eigen::Matrix<double, Dim, 1> old = Eigen::Matrix<double, Dim, 1>::Zero();
  if (!fields.old_subscale.empty()) {
    for (int i = 0; i < Dim; ++i) old(i) = fields.old_subscale[q * Dim + i];
  }
  return t1s * (rho_u - r_u + old / settings.time_step);
}

}  // namespace riley::fem
