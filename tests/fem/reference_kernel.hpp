#pragma once
// The element kernel of fem/navier_stokes_kernel.hpp written the straightforward way: every term
// integrated with the degree-2 quadrature, one term after the other, as in Appendix G. The
// production kernel integrates the same terms from per-element moments; the tests compare the
// two on random data.
#include "fem/navier_stokes_kernel.hpp"

namespace riley::fem::testing {

template <int Dim>
struct PointValues {
  Eigen::Matrix<double, Dim, 1> convection, force_history;
  double fraction;
};

// Fills `out` with the element matrix A_e and right-hand side b_e of one Picard iteration.
template <int Dim>
void reference_navier_stokes_element(const ElementGeometry<Dim>& geometry,
                                     const ElementFields<Dim>& fields,
                                     const KernelSettings& settings, ElementSystem<Dim>& out) {
  constexpr int n = Dim + 1;
  constexpr int B = Dim + 1;
  constexpr int P = Dim;  // pressure component
  out.matrix.setZero();
  out.rhs.setZero();
  const auto& grad = geometry.gradients;
  const double h = geometry.size;
  const double nu = fields.viscosity;
  const double m = settings.mass_factor;
  const bool asgs = settings.stabilization == Stabilization::asgs;
  const double m_stab = asgs ? m : 0.0;
  const Eigen::Matrix<double, Dim, 1> grad_alpha = grad * fields.fluid_fraction.transpose();
  const double dalpha_dt = fields.fluid_fraction_rate;

  // Element-constant Galerkin viscous blocks: ν ∫ ∇N^a·∇N^b δ_ij + ν ∫ ∂_iN^b ∂_jN^a
  // (= 2ν(∇ˢu, ∇v) for u = N^b e_j, v = N^a e_i), and the grad-div term of §4.8.
  const double vol = geometry.volume;
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      const double lap = nu * vol * grad.col(a).dot(grad.col(b));
      for (int i = 0; i < Dim; ++i) {
        out.matrix(a * B + i, b * B + i) += lap;
        for (int j = 0; j < Dim; ++j) {
          double v = nu * vol * grad(i, b) * grad(j, a);
          if (settings.volume_averaged) v -= (2.0 / 3.0) * nu * vol * grad(i, a) * grad(j, b);
          out.matrix(a * B + i, b * B + j) += v;
        }
      }
    }
  }

  const auto rule = degree2_rule<Dim>();
  for (std::size_t q = 0; q < rule.size(); ++q) {
    const auto& point = rule[q];
    const double w = point.weight * vol;
    Eigen::Matrix<double, n, 1> N;
    for (int a = 0; a < n; ++a) N(a) = point.barycentric[a];
    PointValues<Dim> pv;
    pv.convection = fields.convection * N;
    pv.force_history = fields.body_force * N + fields.history * N;
    const double sigma = fields.reaction.dot(N.transpose());
    // The implicit drag σ (u − u*): its σ u* is a force of the ASGS residual.
    const double drag = settings.implicit_drag ? sigma : 0.0;
    const Eigen::Matrix<double, Dim, 1> drag_reference = fields.drag_reference * N;
    if (asgs) pv.force_history += drag * drag_reference;
    pv.fraction = fields.fluid_fraction.dot(N.transpose());
    const double speed = pv.convection.norm();
    const double t1 = tau1(nu, speed, h, settings.constants, sigma);
    const double t2 = tau2(t1, h, settings.constants);
    const double t1s = settings.dynamic_subscales ? tau1_dynamic(t1, settings.time_step) : t1;

    // ρ_u and ρ_p: what the stabilization residual is measured against.
    Eigen::Matrix<double, Dim, 1> rho_u;
    double rho_p;
    if (asgs) {
      rho_u = pv.force_history + fields.viscous_divergence;
      rho_p = -dalpha_dt;
    } else {
      rho_u = fields.momentum_projection * N;
      // Π⊥(r_p + ∂α_f/∂t) = r_p − (π_mass − ∂α_f/∂t).
      rho_p = fields.mass_projection.dot(N.transpose()) - dalpha_dt;
    }
    Eigen::Matrix<double, Dim, 1> old_subscale = Eigen::Matrix<double, Dim, 1>::Zero();
    if (settings.dynamic_subscales && !fields.old_subscale.empty()) {
      for (int i = 0; i < Dim; ++i) old_subscale(i) = fields.old_subscale[q * Dim + i];
      rho_u += old_subscale / settings.time_step;
    }

    // a·∇N^a at this point.
    const Eigen::Matrix<double, 1, n> conv = pv.convection.transpose() * grad;

    // Galerkin: mass, convection, pressure gradient, continuity; right-hand side.
    for (int a = 0; a < n; ++a) {
      for (int b = 0; b < n; ++b) {
        const double mass_conv = w * N(a) * (m * N(b) + conv(b));
        for (int i = 0; i < Dim; ++i) {
          out.matrix(a * B + i, b * B + i) += mass_conv;
          out.matrix(a * B + i, b * B + P) -= w * N(b) * grad(i, a);
          out.matrix(a * B + P, b * B + i) +=
              w * N(a) * (pv.fraction * grad(i, b) + N(b) * grad_alpha(i));
        }
      }
      for (int i = 0; i < Dim; ++i) {
        out.rhs(a * B + i) += w * N(a) * (fields.body_force * N + fields.history * N)(i);
      }
      out.rhs(a * B + P) -= w * N(a) * dalpha_dt;
    }

    // The whole pressure gradient (set II): ((1/α_f − 1) ∇p, v), and π = 1/α_f on ∇p in r_u.
    const double pressure_factor = settings.whole_pressure_gradient ? 1.0 / pv.fraction : 1.0;
    for (int a = 0; a < n; ++a) {
      for (int b = 0; b < n; ++b) {
        for (int i = 0; i < Dim; ++i) {
          out.matrix(a * B + i, b * B + P) += w * (pressure_factor - 1.0) * N(a) * grad(i, b);
        }
      }
    }

    // Galerkin implicit drag (σ (u − u*), v).
    for (int a = 0; a < n; ++a) {
      for (int b = 0; b < n; ++b) {
        for (int i = 0; i < Dim; ++i) out.matrix(a * B + i, b * B + i) += w * drag * N(a) * N(b);
      }
      for (int i = 0; i < Dim; ++i) out.rhs(a * B + i) += w * drag * N(a) * drag_reference(i);
    }

    // Stabilization, τ₁ terms: (r_u(U) − ρ_u) against τ₁,(t) (a·∇v + α_f ∇q).
    const double wt1 = w * t1s;
    for (int a = 0; a < n; ++a) {
      for (int b = 0; b < n; ++b) {
        // Coefficient of u_j^b in (r_u)_j (σ: the implicit drag, ASGS).
        const double op_b = (m_stab + (asgs ? drag : 0.0)) * N(b) + conv(b);
        const double vv = wt1 * conv(a) * op_b;
        const double pp = wt1 * pv.fraction * pressure_factor * grad.col(a).dot(grad.col(b));
        for (int i = 0; i < Dim; ++i) {
          out.matrix(a * B + i, b * B + i) += vv;
          out.matrix(a * B + i, b * B + P) += wt1 * conv(a) * pressure_factor * grad(i, b);
          out.matrix(a * B + P, b * B + i) += wt1 * pv.fraction * grad(i, a) * op_b;
        }
        out.matrix(a * B + P, b * B + P) += pp;
      }
      for (int i = 0; i < Dim; ++i) out.rhs(a * B + i) += wt1 * conv(a) * rho_u(i);
      out.rhs(a * B + P) += wt1 * pv.fraction * grad.col(a).dot(rho_u);
    }

    // Stabilization, τ₂ terms: (r_p(U) − ρ_p) against τ₂ ∇·v.
    const double wt2 = w * t2;
    for (int a = 0; a < n; ++a) {
      for (int b = 0; b < n; ++b) {
        for (int i = 0; i < Dim; ++i) {
          for (int j = 0; j < Dim; ++j) {
            out.matrix(a * B + i, b * B + j) +=
                wt2 * grad(i, a) * (pv.fraction * grad(j, b) + N(b) * grad_alpha(j));
          }
        }
      }
      for (int i = 0; i < Dim; ++i) out.rhs(a * B + i) += wt2 * grad(i, a) * rho_p;
    }

    // Dynamic ASGS: the Galerkin term (∂ũ/∂t, v), implicit (see the header comment).
    if (settings.dynamic_subscales && asgs) {
      const double kappa = t1s / settings.time_step;
      const double wk = w * kappa;
      for (int a = 0; a < n; ++a) {
        for (int b = 0; b < n; ++b) {
          const double vv = wk * N(a) * ((m + drag) * N(b) + conv(b));
          for (int i = 0; i < Dim; ++i) {
            out.matrix(a * B + i, b * B + i) -= vv;
            out.matrix(a * B + i, b * B + P) -= wk * N(a) * pressure_factor * grad(i, b);
          }
        }
        for (int i = 0; i < Dim; ++i) {
          // R_u of the subscale: f + g + ∇·(2ν∇ˢu) − r_u(U), as in ρ_u above.
          out.rhs(a * B + i) += -wk * N(a) * (pv.force_history(i) + fields.viscous_divergence(i)) +
                                w * t1s / (t1 * settings.time_step) * N(a) * old_subscale(i);
        }
      }
    }
  }
}

}  // namespace riley::fem::testing
