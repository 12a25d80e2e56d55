// Verification of forward coupling (thesis §4.5): particles tracked through the nodal values of
// an analytic flow on a mesh converge to the particles tracked by the same engine through the
// analytic flow itself. The only difference between the two runs is the flow the particles see:
// the P1 interpolant in space (error O(h²) for u, ∇u and Du/Dt given exactly at the nodes) and
// the linear interpolation in time between fluid states (error O(Δt_f²)). Same integrator, same
// Δt: the time-integration error of the particles cancels.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "ethier_steinman_flow.hpp"
#include "flows/solid_body_rotation.hpp"
#include "history/kernel_table.hpp"
#include "recovery/recovery.hpp"
#include "tracking_support.hpp"

namespace riley::coupling {
namespace {

using testing::cube_mesh;
using testing::largest_distance;
using testing::track;
using testing::track_on_mesh;

particles::MreModel water_like_model(bool history) {
  particles::MreModel model;
  model.fluid.density = 1.0;
  model.fluid.kinematic_viscosity = 0.1;
  model.forces.gravity = Vec3::Zero();
  model.forces.drag = particles::DragLaw::of<particles::StokesDrag>();
  if (history) {
    model.history.method = history::Method::window_tail;
    model.history.window = 0.02;
    model.history.kernel = history::kernel_table("I1", 10);  // Table F.1, m = 10
  } else {
    model.history.method = history::Method::none;
  }
  return model;
}

particles::Release release_of(double radius, double density, std::vector<Vec3> positions) {
  particles::Release r;
  r.positions = std::move(positions);
  r.radius = radius;
  r.density = density;
  return r;
}

// Start points within 0.3 of the centre of [−1, 1]³ (the particles stay well inside).
std::vector<Vec3> start_points() {
  return {Vec3(0.1, 0.0, -0.1), Vec3(-0.2, 0.15, 0.05), Vec3(0.25, -0.1, 0.2),
          Vec3(0.0, 0.3, -0.2), Vec3(-0.1, -0.25, 0.1), Vec3(0.05, 0.05, 0.3)};
}

// A lattice of n³ start points in [−0.3, 0.3]³.
std::vector<Vec3> lattice_points(int n) {
  std::vector<Vec3> points;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < n; ++k) {
        const auto at = [n](int m) { return -0.3 + 0.6 * m / (n - 1); };
        points.emplace_back(at(i), at(j), at(k));
      }
    }
  }
  return points;
}

// Root-mean-square distance between corresponding points.
double rms_distance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]).squaredNorm();
  return std::sqrt(sum / static_cast<double>(a.size()));
}

TEST(TrackingVerification, SolidBodyRotationIsExactOnAnyMesh) {
  // u = Ω × x and Du/Dt = Ω × (Ω × x) are linear: their P1 interpolants are exact, so mesh and
  // analytic trajectories agree to round-off (1e-11 after 500 steps of O(1) values).
  flows::SolidBodyRotationParameters p;
  p.angular_velocity = Vec3(0.3, -0.2, 1.0);
  const flows::SolidBodyRotation rotation(p);
  const mesh::Mesh mesh = cube_mesh(4, -1, 1);
  for (const auto& [radius, density] : {std::pair{0.05, 1.0}, std::pair{0.05, 3.0}}) {
    const particles::MreModel model = water_like_model(density > 1.0);
    const particles::Release release = release_of(radius, density, start_points());
    const auto analytic = track(rotation, model, release, 0.002, 1.0);
    std::size_t outside = 0;
    const auto meshed = track_on_mesh(rotation, mesh, model, release, 0.002, 1.0, 0.0, &outside);
    EXPECT_EQ(outside, 0u);
    const double error = largest_distance(analytic.positions, meshed.positions);
    std::printf("solid-body rotation, density %g: |x_mesh - x_analytic| = %.3g\n", density, error);
    EXPECT_LT(error, 1e-11);
  }
}

struct ConvergenceCase {
  const char* name;
  double radius, density;
  bool history;
};

class EthierSteinmanConvergence : public ::testing::TestWithParam<ConvergenceCase> {};

TEST_P(EthierSteinmanConvergence, SecondOrderInMeshSize) {
  const ConvergenceCase c = GetParam();
  const testing::EthierSteinmanFlow flow(0.5);  // decays at ν d² = 1.23/s: unsteady
  const particles::MreModel model = water_like_model(c.history);
  const particles::Release release = release_of(c.radius, c.density, lattice_points(5));
  const double dt = 0.001, end = 0.3;
  // Fluid states every 0.01 s: the time-interpolation error, ~Δt_f²/8 |∂²u/∂t²| ≈ 2e-5 |u|, stays
  // below the spatial error of the finest mesh (h²/8 |∇²u| ≈ 2e-4 |u| at h = 2/24).
  const double fluid_interval = 0.01;
  const auto reference = track(flow, model, release, dt, end);
  std::vector<double> errors;
  for (int cells : {6, 12, 24}) {
    const mesh::Mesh mesh = cube_mesh(cells, -1, 1);
    std::size_t outside = 0;
    const auto meshed =
        track_on_mesh(flow, mesh, model, release, dt, end, fluid_interval, &outside);
    ASSERT_EQ(outside, 0u);
    errors.push_back(rms_distance(reference.positions, meshed.positions));
  }
  const double order_coarse = std::log2(errors[0] / errors[1]);
  const double order_fine = std::log2(errors[1] / errors[2]);
  std::printf("%s: errors %.3g %.3g %.3g, orders %.2f %.2f\n", c.name, errors[0], errors[1],
              errors[2], order_coarse, order_fine);
  RecordProperty("error_finest", std::to_string(errors[2]));
  RecordProperty("order_finest", std::to_string(order_fine));
  // P1 interpolation of smooth fields: order 2. The RMS over 125 particles averages out the
  // sign changes of the trajectory errors of single particles (the largest error of six
  // particles gave orders 1.7–2.9 between levels); the coarsest pair (h = 1/3) is
  // pre-asymptotic (measured 2.4), the finest pair gave 1.94–1.98 (jitter 0.2).
  EXPECT_GT(order_fine, 1.8);
  EXPECT_LT(order_fine, 2.3);
}

INSTANTIATE_TEST_SUITE_P(Particles, EthierSteinmanConvergence,
                         ::testing::Values(ConvergenceCase{"tracer", 0.05, 1.0, false},
                                           ConvergenceCase{"inertial", 0.05, 4.0, false},
                                           ConvergenceCase{"inertial_with_history", 0.05, 4.0,
                                                           true}),
                         [](const auto& test_info) { return std::string(test_info.param.name); });

TEST(TrackingVerification, TimeInterpolationIsSecondOrderInTheFluidStep) {
  // u = e^{−t} M x is exact in space on P1; only the time interpolation between fluid states
  // errs: O(Δt_f²) in u, and (∂u/∂t taken as the difference quotient) O(Δt_f) in ∂u/∂t at a
  // given time but O(Δt_f²) on average over an interval — the trajectory error is O(Δt_f²).
  const testing::EthierSteinmanFlow flow(2.0);  // fast decay: ν d² = 4.9/s
  const particles::MreModel model = water_like_model(false);
  const particles::Release release = release_of(0.05, 4.0, start_points());
  const double dt = 0.0005, end = 0.2;
  // The spatial error is the same in every run (same mesh): a coarse mesh suffices.
  const mesh::Mesh mesh = cube_mesh(8, -1, 1);
  // Reference: the same mesh with fluid states every two particle steps (its time-interpolation
  // error, (0.001/0.01)² = 1 % of that of the finest interval below, shifts the order by < 0.03).
  const auto reference = track_on_mesh(flow, mesh, model, release, dt, end, 2 * dt);
  std::vector<double> errors;
  for (double interval : {0.04, 0.02, 0.01}) {
    const auto coarse = track_on_mesh(flow, mesh, model, release, dt, end, interval);
    errors.push_back(largest_distance(reference.positions, coarse.positions));
  }
  const double order = std::log2(errors[1] / errors[2]);
  std::printf("time interpolation: errors %.3g %.3g %.3g, orders %.2f %.2f\n", errors[0], errors[1],
              errors[2], std::log2(errors[0] / errors[1]), order);
  RecordProperty("order", std::to_string(order));
  EXPECT_GT(order, 1.8);
  EXPECT_LT(order, 2.3);
}

TEST(TrackingVerification, RecoveredDerivativesConvergeWithPpr) {
  // The fluid solver gives only u at the nodes: ∇u and Du/Dt = u·∇u (steady field, ν = 0) are
  // recovered by PPR (thesis §4.4; ≈ second order for u·∇u on irregular meshes, Fig. 4.6).
  const testing::EthierSteinmanFlow flow(0.0);
  const particles::MreModel model = water_like_model(false);
  const particles::Release release = release_of(0.05, 4.0, start_points());
  const double dt = 0.001, end = 0.3;
  const auto reference = track(flow, model, release, dt, end);
  std::vector<double> errors;
  for (int cells : {6, 12, 24}) {
    const mesh::Mesh mesh = cube_mesh(cells, -1, 1);
    const NodalFlowState exact = sample_flow_state(flow, mesh, 0.0, false);
    auto ppr = recovery::make_recovery(recovery::Method::ppr, mesh);
    MeshFlow meshed_flow(mesh);
    meshed_flow.set_steady(recover_flow_state(*ppr, exact.velocity, 0.0, false));
    particles::MreIntegrator integrator(meshed_flow, model, dt);
    integrator.add_release(release);
    integrator.run(end, [](const particles::MreIntegrator&) { return true; });
    errors.push_back(
        largest_distance(reference.positions, testing::state_of(integrator).positions));
  }
  const double order = std::log2(errors[1] / errors[2]);
  std::printf("PPR-recovered derivatives: errors %.3g %.3g %.3g, orders %.2f %.2f\n", errors[0],
              errors[1], errors[2], std::log2(errors[0] / errors[1]), order);
  RecordProperty("order", std::to_string(order));
  EXPECT_GT(order, 1.6);
}

}  // namespace
}  // namespace riley::coupling
