// MeshFlow: P1 interpolation of nodal fields in space and linear interpolation in time
// (thesis Eq. 4.97, §4.5.2), the host search with hints, and points outside the mesh.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "coupling/mesh_flow.hpp"
#include "tracking_support.hpp"

namespace riley::coupling {
namespace {

using testing::cube_mesh;

// u = e^{−t} M x (linear in space): the P1 interpolant of its nodal values is exact, and so are
// ∇u = e^{−t} M and Du/Dt = −e^{−t} M x + e^{−2t} M² x; time interpolation is not.
class DecayingLinearFlow final : public flows::FlowField {
 public:
  DecayingLinearFlow() { m_ << 0.2, -1.0, 0.1, 1.0, -0.3, 0.0, 0.05, 0.2, 0.1; }
  std::string name() const override { return "decaying_linear"; }
  flows::FlowScales scales() const override { return {1, 1, 1}; }
  flows::FlowSample sample(const Vec3& x, double t) const override {
    const double e = std::exp(-t);
    flows::FlowSample s;
    s.velocity = e * m_ * x;
    s.gradient = e * m_;
    s.time_derivative = -s.velocity;
    s.material_derivative = s.time_derivative + s.gradient * s.velocity;
    return s;
  }
  const Mat3& matrix() const { return m_; }

 private:
  Mat3 m_;
};

TEST(MeshFlow, ReproducesLinearFieldsExactly) {
  const mesh::Mesh mesh = cube_mesh(5, -1, 1);
  const DecayingLinearFlow analytic;
  MeshFlow flow(mesh);
  flow.set_steady(sample_flow_state(analytic, mesh, 0.3, false));
  std::mt19937 random(3);
  std::uniform_real_distribution<double> coordinate(-0.99, 0.99);
  for (int k = 0; k < 200; ++k) {
    const Vec3 x(coordinate(random), coordinate(random), coordinate(random));
    const flows::FlowSample exact = analytic.sample(x, 0.3);
    const flows::FlowSample s = flow.sample(x, 123.0);  // steady: any time
    // Exact up to round-off of O(1) values: 1e-13.
    EXPECT_LT((s.velocity - exact.velocity).norm(), 1e-13);
    EXPECT_LT((s.gradient - exact.gradient).norm(), 1e-13);
    EXPECT_LT((s.material_derivative - exact.material_derivative).norm(), 1e-13);
    EXPECT_EQ(s.time_derivative.norm(), 0.0);
  }
}

TEST(MeshFlow, InterpolatesLinearlyInTime) {
  const mesh::Mesh mesh = cube_mesh(4, -1, 1);
  const DecayingLinearFlow analytic;
  const NodalFlowState a = sample_flow_state(analytic, mesh, 0.5, false);
  const NodalFlowState b = sample_flow_state(analytic, mesh, 0.7, false);
  MeshFlow flow(mesh);
  flow.set_interval(a, b);
  const Vec3 x(0.3, -0.2, 0.45);
  for (double t : {0.5, 0.55, 0.6, 0.7}) {
    const double later = (t - 0.5) / 0.2;
    const Vec3 expected =
        ((1 - later) * std::exp(-0.5) + later * std::exp(-0.7)) * (analytic.matrix() * x);
    const flows::FlowSample s = flow.sample(x, t);
    EXPECT_LT((s.velocity - expected).norm(), 1e-14) << t;
    // ∂u/∂t is the difference quotient of the two states, the same at every t of the interval.
    const Vec3 rate = (std::exp(-0.7) - std::exp(-0.5)) / 0.2 * (analytic.matrix() * x);
    EXPECT_LT((s.time_derivative - rate).norm(), 1e-13) << t;
  }
  // The next interval: the later state becomes the earlier one.
  flow.advance(sample_flow_state(analytic, mesh, 0.9, false));
  EXPECT_DOUBLE_EQ(flow.earlier_time(), 0.7);
  EXPECT_DOUBLE_EQ(flow.later_time(), 0.9);
  EXPECT_LT((flow.sample(x, 0.7).velocity - std::exp(-0.7) * analytic.matrix() * x).norm(), 1e-14);
}

TEST(MeshFlow, HostsAreFoundFromAnyHintAndOutsidePointsAreMarked) {
  const mesh::Mesh mesh = cube_mesh(6, 0, 1);
  const DecayingLinearFlow analytic;
  MeshFlow flow(mesh);
  flow.set_steady(sample_flow_state(analytic, mesh, 0.0, false));
  constexpr std::size_t n = 5;
  double x[n] = {0.5, 0.1, 0.9, 1.2, 0.5};
  double y[n] = {0.5, 0.2, 0.8, 0.5, 0.5};
  double z[n] = {0.5, 0.3, 0.7, 0.5, 0.5};
  std::int32_t host[n] = {-1, 0, mesh.element_count() - 1, 3, 0};
  std::uint8_t status[n] = {flows::point_tracked, flows::point_tracked, flows::point_tracked,
                            flows::point_tracked, 7 /* not tracked */};
  flows::FlowBlock block;
  flow.sample_block_hosted(n, x, y, z, 0.0, {true, false}, block, {host, status});
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(status[i], flows::point_tracked);
    ASSERT_GE(host[i], 0);
    const auto lambda = flow.locator().barycentric(host[i], Vec3(x[i], y[i], z[i]));
    for (int k = 0; k < 4; ++k) EXPECT_GE(lambda[k], -1e-12);
    const Vec3 u = analytic.matrix() * Vec3(x[i], y[i], z[i]);
    EXPECT_NEAR(block.u[0][i], u.x(), 1e-13);
  }
  // Outside (x = 1.2): marked, its host kept, values extrapolated from that host (the field is
  // linear, so the extrapolation is exact).
  EXPECT_EQ(status[3], flows::point_outside);
  EXPECT_EQ(host[3], 3);
  EXPECT_NEAR(block.u[1][3], (analytic.matrix() * Vec3(1.2, 0.5, 0.5)).y(), 1e-12);
  // Not tracked: zeros, status and host untouched.
  EXPECT_EQ(status[4], 7);
  EXPECT_EQ(host[4], 0);
  EXPECT_EQ(block.u[0][4], 0.0);
  // Without hosts a point outside the mesh gets NaN, never a plausible value.
  EXPECT_TRUE(std::isnan(flow.sample(Vec3(-0.5, 0.5, 0.5), 0.0).velocity.x()));
}

TEST(MeshFlow, RejectsStatesOfAnotherMesh) {
  const mesh::Mesh mesh = cube_mesh(3, 0, 1);
  const mesh::Mesh other = cube_mesh(4, 0, 1);
  const DecayingLinearFlow analytic;
  MeshFlow flow(mesh);
  EXPECT_THROW(flow.set_steady(sample_flow_state(analytic, other, 0.0, false)),
               std::invalid_argument);
  EXPECT_THROW(flow.sample(Vec3(0.5, 0.5, 0.5), 0.0), std::logic_error);  // no state yet
}

}  // namespace
}  // namespace riley::coupling
